// SPDX-License-Identifier: MIT
#include "horizon_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace bb::vision::detail {

namespace {

// Profiles at half the vertical resolution: entry i of strip k is the sum of
// (R + 2G + B) over rows y0 + 2i, y0 + 2i + 1 and the strip's columns.
// Row-major over the frame so that each byte is read once, in order.
void stripProfiles(const uint8_t *rgb, int w, int y0, int rows2, int step, int n_strips, std::vector<uint32_t> *prof)
{
	prof->assign((size_t)rows2 * n_strips, 0);
	for (int i = 0; i < rows2; i++) {
		uint32_t *out = prof->data() + (size_t)i * n_strips;
		for (int dy = 0; dy < 2; dy++) {
			const uint8_t *row = rgb + (size_t)(y0 + 2 * i + dy) * w * 3;
			for (int k = 0; k < n_strips; k++) {
				const uint8_t *px = row + (size_t)k * step * 3;
				const int n = std::min(step, w - k * step);
				uint32_t s = 0;
				for (int x = 0; x < n; x++)
					s += px[3 * x] + 2u * px[3 * x + 1] + px[3 * x + 2];
				out[k] += s;
			}
		}
	}
}

// Mean luminance of one full-resolution row of a strip.
double rowMean(const uint8_t *rgb, int w, int y, int x0, int cols)
{
	const uint8_t *px = rgb + ((size_t)y * w + x0) * 3;
	uint32_t s = 0;
	for (int x = 0; x < cols; x++)
		s += px[3 * x] + 2u * px[3 * x + 1] + px[3 * x + 2];
	return s / (4.0 * cols);
}

// Line through (k, y[k]) for k in [a, b], evaluated at k = at.
double lineAt(const double *y, int a, int b, double at)
{
	double sk = 0, sy = 0, skk = 0, sky = 0;
	const int n = b - a + 1;
	for (int k = a; k <= b; k++) {
		sk += k, sy += y[k], skk += (double)k * k, sky += k * y[k];
	}
	const double den = n * skk - sk * sk;
	const double slope = den != 0 ? (n * sky - sk * sy) / den : 0;
	return (sy - slope * sk) / n + slope * at;
}

// The edge row at full resolution near a coarse estimate: the sky's level
// (a line through the rows 5-9 above the estimate, extrapolated) and the
// sea's (a line through the rows 1-4 below it), and in between each row's
// share of sea c = (sky - I) / (sky - sea): the edge lies where the rows'
// sky shares add up to, exact for an antialiased step. The far sea
// brightens steeply towards the horizon (haze over the last kilometres),
// so the sea line is taken as close below as the coarse estimate allows
// (it lies in that ramp, below the true line); what is left of the ramp's
// curvature biases the edge down by a fraction of a pixel (docs/VISION.md).
// NaN when the window leaves the image, the step is below min_step or the
// rows above it are not smooth.
double refineEdge(const uint8_t *rgb, int w, int h, int x0, int cols, double v_coarse, double min_step)
{
	const int vc = (int)std::lround(v_coarse);
	const int a = vc - 9, b = vc + 4;
	if (a < 0 || b >= h)
		return NAN;
	double y[14];
	for (int k = a; k <= b; k++)
		y[k - a] = rowMean(rgb, w, k, x0, cols);
	// Above a horizon is sky: smooth. Rows above the edge that scatter
	// about their line by a fifth of the step are sea texture (a wave's
	// edge below a horizon lost in haze), not sky.
	double scatter = 0;
	for (int k = 0; k <= 4; k++)
		scatter += std::pow(y[k] - lineAt(y, 0, 4, k), 2) / 5;
	const double step_size = std::abs(lineAt(y, 0, 4, 7) - lineAt(y, 10, 13, 7));
	if (std::sqrt(scatter) > 0.2 * step_size)
		return NAN;
	double sky_rows = 0;
	for (int k = 5; k <= 9; k++) { // rows vc-4 .. vc
		const double sky = lineAt(y, 0, 4, k), sea = lineAt(y, 10, 13, k);
		if (std::abs(sky - sea) < min_step)
			return NAN;
		sky_rows += 1 - std::clamp((sky - y[k]) / (sky - sea), 0.0, 1.0);
	}
	return a + 5 - 0.5 + sky_rows;
}

} // namespace

void findEdges(const uint8_t *rgb, int w, int h, const std::vector<StripBand> &bands, const HorizonParams &p,
	       std::vector<EdgePoint> *edges, EdgeStats *stats)
{
	edges->clear();
	*stats = {};
	const int step = p.column_step_px, n_strips = (int)bands.size();
	int y_lo = h, y_hi = -1;
	for (const StripBand &b : bands) {
		if (b.y_hi - b.y_lo + 1 >= 16) {
			y_lo = std::min(y_lo, b.y_lo);
			y_hi = std::max(y_hi, b.y_hi);
		}
	}
	if (y_hi < y_lo)
		return;
	const int rows2 = (y_hi - y_lo + 1) / 2;
	std::vector<uint32_t> prof;
	stripProfiles(rgb, w, y_lo, rows2, step, n_strips, &prof);

	std::vector<double> q(rows2), e3(rows2, 0);
	for (int k = 0; k < n_strips; k++) {
		const StripBand &b = bands[k];
		if (b.y_hi - b.y_lo + 1 < 16)
			continue;
		stats->strips++;
		const int cols = std::min(step, w - k * step);
		const double norm = 1.0 / (2 * cols * 4); // grey levels 0..255
		const int i0 = std::max(0, (b.y_lo - y_lo) / 2), i1 = std::min(rows2 - 1, (b.y_hi - y_lo) / 2);
		for (int i = i0; i <= i1; i++)
			q[i] = prof[(size_t)i * n_strips + k] * norm;
		// e3[i]: the step across the boundary below half-row i, three
		// half-rows (6 px) either side; positive when it gets brighter
		// going down.
		double strongest = 0;
		for (int i = i0 + 2; i <= i1 - 3; i++) {
			e3[i] = (q[i + 1] + q[i + 2] + q[i + 3] - q[i] - q[i - 1] - q[i - 2]) / 3;
			strongest = std::max(strongest, std::abs(e3[i]));
		}
		if (strongest < p.min_contrast)
			continue;
		stats->with_contrast++;
		const double threshold = std::max(p.min_contrast, p.min_relative_contrast * strongest);
		for (int i = i0 + 3; i <= i1 - 4; i++) {
			const double a = std::abs(e3[i]);
			if (a < threshold || a < std::abs(e3[i - 1]) || a < std::abs(e3[i + 1]))
				continue;
			// Sharp: the two largest one-row steps of this sign next
			// to the boundary carry most of the 3-row step.
			const double sgn = e3[i] > 0 ? 1 : -1;
			double d[5], sum = 0, moment = 0;
			for (int j = -2; j <= 2; j++) {
				d[j + 2] = std::max(0.0, sgn * (q[i + j + 1] - q[i + j]));
				sum += d[j + 2];
				moment += j * d[j + 2];
			}
			const double two = d[2] + std::max(d[1], d[3]);
			if (two < p.min_sharpness * a)
				break; // the first edge is a ramp: no horizon in this strip
			// Boundary below half-row i is at full-resolution row
			// y_lo + 2 i + 1.5; the centroid of the one-row steps
			// places the edge between boundaries.
			const double v_coarse = y_lo + 2 * (i + moment / sum) + 1.5;
			const double v = refineEdge(rgb, w, h, k * step, cols, v_coarse, 0.5 * p.min_contrast);
			if (!std::isfinite(v))
				break;
			edges->push_back({k * step + (cols - 1) * 0.5, v, a});
			stats->with_edge++;
			break;
		}
	}
}

std::vector<Eigen::Vector2d> horizonPixels(const CameraModel &cam, const Eigen::Vector3d &down, double sin_dip,
					   int samples)
{
	// Forward along the optical axis projected on the local horizontal,
	// right = down x forward; the cone is cos(dip) (cos phi forward + sin
	// phi right) + sin(dip) down.
	Eigen::Vector3d fwd = Eigen::Vector3d::UnitZ() - down.z() * down;
	if (fwd.norm() < 1e-6)
		return {};
	fwd.normalize();
	const Eigen::Vector3d right = down.cross(fwd);
	const double cos_dip = std::sqrt(1 - sin_dip * sin_dip);
	std::vector<Eigen::Vector2d> out;
	for (int i = 0; i < samples; i++) {
		const double phi = -M_PI / 2 + M_PI * i / (samples - 1);
		const Eigen::Vector3d r = cos_dip * (std::cos(phi) * fwd + std::sin(phi) * right) + sin_dip * down;
		Eigen::Vector2d uv;
		if (cam.project(r, &uv, 0.05))
			out.push_back(uv);
	}
	return out;
}

} // namespace bb::vision::detail
