// SPDX-License-Identifier: MIT
// IALA mark detection: contrast against the local background, components,
// shape and colour (docs/VISION.md, "Marks").
//
// Why a local background and not fixed HSV ranges: the sea's colour goes
// from dark blue (clear) to grey-white (haze) to gold (low sun), and haze
// blends a mark with the haze colour. The difference d = pixel - background
// keeps the mark's hue direction under that blend (d = f (mark - haze)), so
// colours are sorted on d, and a pixel is a candidate when d is large
// against the noise of its own strip of rows (waves and glitter).
#include <bb/vision/marks.h>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace bb::vision {

namespace {

enum PixelClass : uint8_t { kNone, kPxRed, kPxGreen, kPxYellow, kPxBlack, kPxWhite, kPxClasses };

constexpr int kStripRows = 16, kTileCols = 8192; // kTileCols >= any width: whole rows

// The colour of one candidate pixel from its value and its difference from
// the background.
PixelClass classifyPixel(const uint8_t *px, const uint8_t *bg)
{
	const int r = px[0], g = px[1], b = px[2];
	const int dr = r - bg[0], dg = g - bg[1], db = b - bg[2];
	const int m = (dr + dg + db) / 3;
	const int v = std::max({r, g, b}), mn = std::min({r, g, b});
	// Sun glitter: near white and saturated (white paint stays under 240
	// in the renderer and in daylight exposures); no colour of a mark.
	if (v >= 245 && mn >= 150)
		return kNone;
	// Black paint: dark and grey in itself (against a blue sea its d looks
	// "anti-blue", i.e. yellowish).
	if (v < 80 && v - mn < 30 && m < -6)
		return kPxBlack;
	const int emin = std::min({dr, dg, db});
	const int er = dr - emin, eg = dg - emin, eb = db - emin;
	const int emax = std::max({er, eg, eb});
	if (emax < 0.35f * std::abs(m) + 12)
		return m > 0 ? kPxWhite : kPxBlack;
	if (eb >= er && eb >= eg)
		return kNone; // bluer than the sea: water, sky
	if (er >= eg)
		return eg < 0.45f * er ? kPxRed : kPxYellow;
	return er >= 0.75f * eg ? kPxYellow : kPxGreen;
}

// Contrast of a pixel against its background, 0 .. 574.
int contrastOf(const uint8_t *px, const uint8_t *bg)
{
	const int dr = px[0] - bg[0], dg = px[1] - bg[1], db = px[2] - bg[2];
	// dy ~ (dr + dg + db) / 3 (11/32: shifts, no division; a 3 % larger
	// weight on brightness does not matter against the thresholds).
	const int dy = ((dr + dg + db) * 11) >> 5, ca = dr - dg, cb = ((dr + dg) >> 1) - db;
	return (std::abs(dy) + std::abs(ca) + std::abs(cb)) >> 1;
}

struct Component {
	cv::Rect box;
	int area = 0;
};

// 8-connected components of a sparse mask by flood fill from each
// unlabelled candidate: the cost is one pass over the mask plus the
// candidates (cv::connectedComponentsWithStats labels every pixel and
// took 13 ms on an empty 1280x720 mask here).
void labelComponents(const cv::Mat1b &mask, cv::Mat1i *labels, std::vector<Component> *comps)
{
	labels->create(mask.size());
	labels->setTo(0);
	comps->clear();
	std::vector<cv::Point> stack;
	for (int y = 0; y < mask.rows; y++) {
		const uint8_t *m = mask.ptr<uint8_t>(y);
		for (int x = 0; x < mask.cols; x++) {
			// Candidates are rare: skip empty runs eight bytes at a time.
			uint64_t word;
			while (x + 8 <= mask.cols && (std::memcpy(&word, m + x, 8), word == 0))
				x += 8;
			if (x >= mask.cols)
				break;
			if (!m[x] || (*labels)(y, x))
				continue;
			const int id = (int)comps->size() + 1;
			int x0 = x, x1 = x, y0 = y, y1 = y, area = 0;
			(*labels)(y, x) = id;
			stack.push_back({x, y});
			while (!stack.empty()) {
				const cv::Point q = stack.back();
				stack.pop_back();
				area++;
				x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
				for (int yy = std::max(0, q.y - 1); yy <= std::min(mask.rows - 1, q.y + 1); yy++) {
					const uint8_t *mr = mask.ptr<uint8_t>(yy);
					int *lr = labels->ptr<int>(yy);
					for (int xx = std::max(0, q.x - 1); xx <= std::min(mask.cols - 1, q.x + 1); xx++)
						if (mr[xx] && !lr[xx]) {
							lr[xx] = id;
							stack.push_back({xx, yy});
						}
				}
			}
			comps->push_back({cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1), area});
		}
	}
}

MarkColour bodyColour(const std::array<int, kPxClasses> &n, int total, float min_share)
{
	if (total <= 0)
		return MarkColour::kUnknown;
	const float r = (float)n[kPxRed] / total, g = (float)n[kPxGreen] / total, y = (float)n[kPxYellow] / total,
		    k = (float)n[kPxBlack] / total, w = (float)n[kPxWhite] / total;
	const float two = 0.12f; // each of a two-colour scheme
	if (k >= two && y >= two && k + y >= min_share)
		return MarkColour::kBlackYellow;
	if (k >= two && r >= two && k + r >= min_share)
		return MarkColour::kBlackRed;
	if (r >= two && w >= two && r + w >= min_share)
		return MarkColour::kRedWhite;
	const float best = std::max({r, g, y});
	if (best < min_share)
		return MarkColour::kUnknown; // black or white alone: ships, shore, glitter
	return best == r ? MarkColour::kRed : best == g ? MarkColour::kGreen : MarkColour::kYellow;
}

MarkColour lightColour(double r, double g, double b)
{
	if (r > 1.6 * g && r > 1.6 * b)
		return MarkColour::kRed;
	if (g > 1.15 * r && g > 1.0 * b)
		return MarkColour::kGreen;
	if (r > 1.3 * b && g > 0.65 * r && g > 1.25 * b)
		return MarkColour::kYellow;
	return MarkColour::kWhite;
}

bool paramsValid(const MarkParams &p)
{
	return p.bg_shrink >= 1 && p.bg_shrink <= 64 && p.bg_median_cells >= 1 && p.bg_median_cells % 2 == 1 &&
	       p.bg_median_cells <= 31 && p.min_contrast > 0 && p.noise_factor >= 0 && p.noise_quantile > 0 &&
	       p.noise_quantile < 1 && p.roi_factor > 0 && p.min_pixels >= 1 && p.max_pixels >= p.min_pixels &&
	       p.max_aspect > 0 && p.min_solidity >= 0 && p.min_colour_share > 0 && p.min_colour_share <= 1 &&
	       p.refine_min_px >= 1 && p.refine_factor > 0 && p.light_contrast > 0 && p.max_light_px >= 1 &&
	       p.sigma_floor_px > 0 && p.sigma_per_height >= 0 && p.sigma_low_contrast >= 0 && p.sigma_blur_px >= 0;
}

struct Band {
	cv::Mat rgb;     // view of the searched rows
	cv::Mat bg;      // background, one cell per bg_shrink x bg_shrink pixels
	int shrink = 8;
	int row0 = 0;

	const uint8_t *bgAt(int x, int y) const { return bg.ptr<uint8_t>(y / shrink) + 3 * (x / shrink); }
	const uint8_t *px(int x, int y) const { return rgb.ptr<uint8_t>(y) + 3 * x; }
	int contrast(int x, int y) const { return contrastOf(px(x, y), bgAt(x, y)); }
};

// Rows of the component's body: from its bottom up to the mast, when a
// narrow neck (the mast) with something wider above it (the topmark) is
// seen. Returns the first body row (band coordinates).
int bodyTop(const cv::Mat1i &labels, int label, const cv::Rect &box)
{
	std::vector<int> width(box.height, 0);
	for (int y = 0; y < box.height; y++) {
		const int *l = labels.ptr<int>(box.y + y) + box.x;
		for (int x = 0; x < box.width; x++)
			width[y] += l[x] == label;
	}
	const int maxw = *std::max_element(width.begin(), width.end());
	if (maxw < 3 || box.height < 4)
		return box.y;
	// From the bottom up: the lowest row of the narrowest run, if a row
	// at least twice as wide (+1) sits above it.
	int best = -1;
	for (int y = box.height - 1; y >= 1; y--) {
		if (width[y] > 0.35f * maxw || (best >= 0 && width[y] >= width[best]))
			continue;
		bool wider_above = false;
		for (int z = y - 1; z >= 0 && !wider_above; z--)
			wider_above = width[z] >= 2 * width[y] + 1;
		if (wider_above && (best < 0 || width[y] < width[best]))
			best = y;
	}
	// Only in the upper part: a cone narrows towards its top by itself.
	if (best < 0 || best > box.height * 0.8f)
		return box.y;
	return box.y + best + 1;
}

// A big mark pulls the shrunk background towards its own colour, and its
// weaker band then falls under the threshold. So the background of a big
// component is taken again from a ring just outside its box (the median of
// each channel over the unlabelled pixels of a 2 px frame), and the
// component is grown against it from its own pixels (it never shrinks).
// Returns false when the ring has too few pixels (the box at the band's
// edge, or neighbours all round).
bool refineComponent(const Band &band, cv::Mat1i *labels, int l, int thr, cv::Rect *box, int *area, uint8_t bg[3])
{
	const int g = std::max(2, box->height / 4);
	const cv::Rect outer =
		cv::Rect(box->x - g, box->y - g, box->width + 2 * g, box->height + 2 * g) &
		cv::Rect(0, 0, labels->cols, labels->rows);
	std::vector<uint8_t> ch[3];
	for (int y = outer.y; y < outer.y + outer.height; y++)
		for (int x = outer.x; x < outer.x + outer.width; x++) {
			const bool frame = x < outer.x + 2 || x >= outer.x + outer.width - 2 || y < outer.y + 2 ||
					   y >= outer.y + outer.height - 2;
			if (frame && (*labels)(y, x) == 0)
				for (int c = 0; c < 3; c++)
					ch[c].push_back(band.px(x, y)[c]);
		}
	if (ch[0].size() < 8)
		return false;
	for (int c = 0; c < 3; c++) {
		std::nth_element(ch[c].begin(), ch[c].begin() + ch[c].size() / 2, ch[c].end());
		bg[c] = ch[c][ch[c].size() / 2];
	}
	std::vector<cv::Point> stack;
	for (int y = box->y; y < box->y + box->height; y++)
		for (int x = box->x; x < box->x + box->width; x++)
			if ((*labels)(y, x) == l)
				stack.push_back({x, y});
	int x0 = box->x, x1 = box->x + box->width - 1, y0 = box->y, y1 = box->y + box->height - 1;
	while (!stack.empty()) {
		const cv::Point q = stack.back();
		stack.pop_back();
		for (int y = std::max(outer.y, q.y - 1); y <= std::min(outer.y + outer.height - 1, q.y + 1); y++)
			for (int x = std::max(outer.x, q.x - 1); x <= std::min(outer.x + outer.width - 1, q.x + 1); x++) {
				if ((*labels)(y, x) != 0 || contrastOf(band.px(x, y), bg) < thr)
					continue;
				(*labels)(y, x) = l;
				(*area)++;
				x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
				stack.push_back({x, y});
			}
	}
	*box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
	return true;
}

} // namespace

const char *markColourName(MarkColour c)
{
	switch (c) {
	case MarkColour::kUnknown: return "unknown";
	case MarkColour::kRed: return "red";
	case MarkColour::kGreen: return "green";
	case MarkColour::kYellow: return "yellow";
	case MarkColour::kBlackYellow: return "black-yellow";
	case MarkColour::kBlackRed: return "black-red";
	case MarkColour::kRedWhite: return "red-white";
	case MarkColour::kWhite: return "white";
	}
	return "?";
}

int detectMarks(const uint8_t *rgb, int width_px, int height_px, const MarkSearch &search, const MarkParams &p,
		std::vector<MarkDetection> *out)
{
	if (!rgb || !out || width_px < 16 || height_px < 16 || width_px > 8192 || height_px > 8192 || !paramsValid(p))
		return -EINVAL;
	int r0 = search.row_begin, r1 = search.row_end;
	if (r1 <= r0)
		r0 = 0, r1 = height_px;
	if (r0 < 0 || r1 > height_px || r1 - r0 < 2)
		return -EINVAL;
	for (const MarkRoi &roi : search.rois)
		if (!(roi.gate_px > 0) || !std::isfinite(roi.u_px) || !std::isfinite(roi.v_px) || roi.gate_px > 4096)
			return -EINVAL;
	out->clear();

	Band band;
	band.row0 = r0;
	band.shrink = p.bg_shrink;
	const cv::Mat img(height_px, width_px, CV_8UC3, const_cast<uint8_t *>(rgb));
	band.rgb = img.rowRange(r0, r1);
	const int bh = r1 - r0;
	cv::Mat small;
	cv::resize(band.rgb, small, cv::Size((width_px + p.bg_shrink - 1) / p.bg_shrink, (bh + p.bg_shrink - 1) / p.bg_shrink),
		   0, 0, cv::INTER_AREA);
	if (p.bg_median_cells > 1)
		cv::medianBlur(small, band.bg, p.bg_median_cells);
	else
		band.bg = small;

	// The noise of each tile of 16 rows x kTileCols columns from a sample
	// (every third pixel of every fourth row), then its candidates in one
	// pass. The tiles are whole rows: tiles of 128 columns, meant to keep a
	// glitter path's threshold to itself, let a near mark fill a tile and
	// lose itself (docs/VISION.md).
	cv::Mat1b mask(bh, width_px);
	std::vector<uint8_t> bg_full(3 * (size_t)width_px);
	const int n_strips = (bh + kStripRows - 1) / kStripRows, n_tiles = (width_px + kTileCols - 1) / kTileCols;
	std::vector<float> tile_thr((size_t)n_strips * n_tiles);
	auto thrAt = [&](int x, int y) { return tile_thr[(size_t)(y / kStripRows) * n_tiles + x / kTileCols]; };
	for (int st = 0; st < n_strips; st++) {
		const int y0 = st * kStripRows, y1 = std::min(bh, (st + 1) * kStripRows);
		for (int t = 0; t < n_tiles; t++) {
			int hist[256] = {0}, n = 0;
			for (int y = y0; y < y1; y += 4)
				for (int x = t * kTileCols + y % 3; x < std::min(width_px, (t + 1) * kTileCols); x += 3) {
					hist[std::min(255, band.contrast(x, y))]++;
					n++;
				}
			int acc = 0, q = 255;
			for (int i = 0; i < 256; i++)
				if ((acc += hist[i]) >= p.noise_quantile * n) {
					q = i;
					break;
				}
			tile_thr[(size_t)st * n_tiles + t] = std::max(p.min_contrast, p.noise_factor * (float)q);
		}
		for (int y = y0; y < y1; y++) {
			// The background row spread to full width, so that the pixel
			// loop is plain lanes: OpenCV's universal intrinsics (SSE2,
			// NEON), 16 pixels a step, contrastOf() on the tail.
			const uint8_t *row = band.rgb.ptr<uint8_t>(y);
			if (y == y0 || y % p.bg_shrink == 0) {
				const uint8_t *bgrow = band.bg.ptr<uint8_t>(y / p.bg_shrink);
				for (int x0 = 0, cell = 0; x0 < width_px; x0 += p.bg_shrink, cell++)
					for (int x = x0; x < std::min(width_px, x0 + p.bg_shrink); x++)
						std::memcpy(&bg_full[3 * x], bgrow + 3 * cell, 3);
			}
			uint8_t *m = mask.ptr<uint8_t>(y);
			for (int t = 0; t < n_tiles; t++) {
				const int thr = (int)std::ceil(tile_thr[(size_t)st * n_tiles + t]);
				const int x1 = std::min(width_px, (t + 1) * kTileCols);
				int x = t * kTileCols;
#if CV_SIMD128
				const cv::v_uint16x8 vthr = cv::v_setall_u16((uint16_t)std::min(thr, 65535));
				for (; x + 16 <= x1; x += 16) {
					cv::v_uint8x16 r, g, b, br, bg, bb;
					cv::v_load_deinterleave(row + 3 * x, r, g, b);
					cv::v_load_deinterleave(bg_full.data() + 3 * x, br, bg, bb);
					cv::v_uint16x8 r16[2], g16[2], b16[2], br16[2], bg16[2], bb16[2], hit[2];
					cv::v_expand(r, r16[0], r16[1]);
					cv::v_expand(g, g16[0], g16[1]);
					cv::v_expand(b, b16[0], b16[1]);
					cv::v_expand(br, br16[0], br16[1]);
					cv::v_expand(bg, bg16[0], bg16[1]);
					cv::v_expand(bb, bb16[0], bb16[1]);
					for (int h = 0; h < 2; h++) {
						using cv::v_reinterpret_as_s16;
						const cv::v_int16x8 dr = v_reinterpret_as_s16(r16[h]) - v_reinterpret_as_s16(br16[h]);
						const cv::v_int16x8 dg = v_reinterpret_as_s16(g16[h]) - v_reinterpret_as_s16(bg16[h]);
						const cv::v_int16x8 db = v_reinterpret_as_s16(b16[h]) - v_reinterpret_as_s16(bb16[h]);
						const cv::v_int16x8 sum = dr + dg + db;
						const cv::v_int16x8 dy = ((sum << 3) + (sum << 1) + sum) >> 5;
						const cv::v_int16x8 ca = dr - dg, cb = ((dr + dg) >> 1) - db;
						const cv::v_uint16x8 c = (cv::v_abs(dy) + cv::v_abs(ca) + cv::v_abs(cb)) >> 1;
						hit[h] = c >= vthr;
					}
					cv::v_store(m + x, cv::v_pack(hit[0], hit[1]));
				}
#endif
				for (; x < x1; x++)
					m[x] = contrastOf(row + 3 * x, bg_full.data() + 3 * x) >= thr ? 255 : 0;
			}
		}
	}
	for (const MarkRoi &roi : search.rois) {
		const cv::Rect r = cv::Rect((int)std::floor(roi.u_px - roi.gate_px), (int)std::floor(roi.v_px - r0 - roi.gate_px),
					    (int)std::ceil(2 * roi.gate_px) + 1, (int)std::ceil(2 * roi.gate_px) + 1) &
				   cv::Rect(0, 0, width_px, bh);
		for (int y = r.y; y < r.y + r.height; y++) {
			const float dy = y + r0 - roi.v_px;
			for (int x = r.x; x < r.x + r.width; x++) {
				const float dx = x - roi.u_px;
				if (dx * dx + dy * dy <= roi.gate_px * roi.gate_px &&
				    band.contrast(x, y) >= p.roi_factor * thrAt(x, y))
					mask(y, x) = 255;
			}
		}
	}

	cv::Mat1i labels;
	std::vector<Component> comps;
	labelComponents(mask, &labels, &comps);
	for (int l = 1; l <= (int)comps.size(); l++) {
		cv::Rect box = comps[l - 1].box;
		int area = comps[l - 1].area;
		if (area < p.min_pixels || area > p.max_pixels)
			continue;
		uint8_t ring_bg[3];
		const bool refined = box.height >= p.refine_min_px &&
				     refineComponent(band, &labels, l,
						     (int)std::ceil(p.refine_factor * thrAt(box.x + box.width / 2, box.y + box.height / 2)),
						     &box, &area, ring_bg);
		if (area > p.max_pixels)
			continue;
		// Background brightness and the brightest excess: a light on a
		// dark sea or sky?
		double bg_y = 0, peak_dy = 0, sum_s = 0;
		for (int y = box.y; y < box.y + box.height; y++) {
			const int *lr = labels.ptr<int>(y);
			for (int x = box.x; x < box.x + box.width; x++) {
				if (lr[x] != l)
					continue;
				const uint8_t *q = band.px(x, y), *b = band.bgAt(x, y);
				const double by = (b[0] + b[1] + b[2]) / 3.0;
				bg_y += by;
				peak_dy = std::max(peak_dy, (q[0] + q[1] + q[2]) / 3.0 - by);
				sum_s += band.contrast(x, y);
			}
		}
		bg_y /= area;
		const float thr = thrAt(box.x + box.width / 2, box.y + box.height / 2);
		MarkDetection d;
		if (bg_y <= p.light_max_background && peak_dy >= p.light_contrast) {
			if (area > p.max_light_px)
				continue;
			double w = 0, u = 0, v = 0, cr = 0, cg = 0, cb = 0;
			for (int y = box.y; y < box.y + box.height; y++)
				for (int x = box.x; x < box.x + box.width; x++) {
					if (labels(y, x) != l)
						continue;
					const uint8_t *q = band.px(x, y), *b = band.bgAt(x, y);
					const double e = std::max(0.0, (q[0] + q[1] + q[2]) / 3.0 - (b[0] + b[1] + b[2]) / 3.0);
					w += e;
					u += e * x;
					v += e * y;
					cr += std::max(0, q[0] - b[0]);
					cg += std::max(0, q[1] - b[1]);
					cb += std::max(0, q[2] - b[2]);
				}
			if (w <= 0)
				continue;
			d.u_px = (float)(u / w);
			d.v_px = (float)(v / w) + r0;
			d.light = true;
			d.colour = lightColour(cr, cg, cb);
			d.pixels = area;
			d.box_px = cv::Rect(box.x, box.y + r0, box.width, box.height);
			d.sigma_px = p.sigma_floor_px + p.sigma_blur_px / std::sqrt((float)area);
			d.score = (float)(sum_s / area / thr);
			out->push_back(d);
			continue;
		}
		if (box.width > p.max_aspect * box.height + 1 || area < p.min_solidity * box.area())
			continue;
		const int top = bodyTop(labels, l, box);
		const cv::Rect body(box.x, top, box.width, box.y + box.height - top);
		std::array<int, kPxClasses> classes{};
		double u = 0, v = 0;
		int nb = 0, x0 = body.x + body.width, x1 = body.x - 1;
		for (int y = body.y; y < body.y + body.height; y++)
			for (int x = body.x; x < body.x + body.width; x++) {
				if (labels(y, x) != l)
					continue;
				classes[classifyPixel(band.px(x, y), refined ? ring_bg : band.bgAt(x, y))]++;
				u += x;
				v += y;
				nb++;
				x0 = std::min(x0, x);
				x1 = std::max(x1, x);
			}
		if (nb < p.min_pixels)
			continue;
		d.colour = bodyColour(classes, nb, p.min_colour_share);
		if (d.colour == MarkColour::kUnknown)
			continue;
		d.u_px = (float)(u / nb);
		d.v_px = (float)(v / nb) + r0;
		d.box_px = cv::Rect(x0, body.y + r0, x1 - x0 + 1, body.height);
		d.pixels = nb;
		d.score = (float)(sum_s / area / thr);
		d.sigma_px = p.sigma_floor_px + p.sigma_per_height * body.height + p.sigma_blur_px / std::sqrt((float)nb) +
			     p.sigma_low_contrast * body.height / std::max(1.0f, d.score);
		out->push_back(d);
	}

	// A topmark cut off from its body (the mast too thin to be seen) is a
	// small detection right above a bigger one: not a mark of its own.
	std::vector<bool> drop(out->size(), false);
	for (size_t i = 0; i < out->size(); i++)
		for (size_t j = 0; j < out->size(); j++) {
			const MarkDetection &a = (*out)[i], &b = (*out)[j];
			if (i == j || a.light || b.light || b.pixels >= a.pixels)
				continue;
			const int gap = a.box_px.y - (b.box_px.y + b.box_px.height);
			if (gap >= -1 && gap <= std::max(3, (int)(0.8f * a.box_px.height)) && b.u_px >= a.box_px.x - 1 &&
			    b.u_px <= a.box_px.x + a.box_px.width)
				drop[j] = true;
		}
	size_t k = 0;
	for (size_t i = 0; i < out->size(); i++)
		if (!drop[i])
			(*out)[k++] = (*out)[i];
	out->resize(k);
	std::sort(out->begin(), out->end(), [](const MarkDetection &a, const MarkDetection &b) { return a.score > b.score; });
	return (int)out->size();
}

} // namespace bb::vision
