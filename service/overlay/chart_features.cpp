// SPDX-License-Identifier: MIT
// The chart's dangers and its shoreline and structures on the sea
// (docs/OVERLAY.md, "Charted dangers and shoreline"). What is drawn comes
// from the pipeline's per-frame chart query (FrameInput::dangers and
// ::chart_lines, within the visual range and the camera's field); the
// composer calls these only with a valid pose, and they fade with the
// attitude sigma like every world-relative symbol (Palette::world_alpha).
//
// Conventions (S-52 / INT 1, simplified for a picture of the real sea):
// - a danger in the alert class (dangerAlert()) gets the isolated danger
//   circle, dotted, in the alert colour, with its glyph inside: a wreck the
//   hull and masts (INT 1 K 28), a rock a cross (K 11), an obstruction a
//   dot; the nearest few within danger_label_m are named ("wreck 3.2 m",
//   "obstruction, dries") through the label placer;
// - any other danger is its glyph alone, small and grey, never labelled;
// - the coastline and the piers, quays, pontoons a thin grey line at the
//   waterline; a bridge at its vertical clearance.
#include "compose_internal.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace bb::overlay::detail {

namespace {

// At most this many dangers drawn, nearest first, and this many named: a
// harbour's hundred obstructions must not hide the water.
constexpr size_t kMaxDangers = 40;
constexpr int kMaxDangerLabels = 4;
constexpr float kAlertRadius_px = 11, kSubduedRadius_px = 5;
// Chart lines are sampled every 20 m (the route every 10 m): a thin grey
// line needs less of the lens's bending than the route steered by, and
// the coastline in view is ten times longer; this halves their cost.
constexpr double kLineStep_m = 20.0;

bool dangerPixel(const Frame &f, const FrameInput &in, const OverlayDanger &d, Eigen::Vector2d *uv)
{
	const Eigen::Vector3d p = geodeticToEcef({d.lat_deg, d.lon_deg, in.sea_height_m});
	return f.beforeHorizon((p - f.p_e_ec).norm()) && f.pixel(p, uv) && f.cam->inImage(*uv);
}

void segment(float x0, float y0, float x1, float y1, float width, Rgba c, DrawList *out)
{
	Polyline l;
	l.width_px = width;
	l.colour = c;
	l.points = {{x0, y0}, {x1, y1}};
	out->lines.push_back(l);
}

void glyph(DangerKind kind, float x, float y, float r, float width, Rgba c, DrawList *out)
{
	switch (kind) {
	case DangerKind::kWreck: // the hull and three masts
		segment(x - r, y, x + r, y, width, c, out);
		for (float dx : {-0.5f * r, 0.0f, 0.5f * r})
			segment(x + dx, y - 0.55f * r, x + dx, y + 0.55f * r, width, c, out);
		break;
	case DangerKind::kRock:
		segment(x - 0.7f * r, y, x + 0.7f * r, y, width, c, out);
		segment(x, y - 0.7f * r, x, y + 0.7f * r, width, c, out);
		break;
	case DangerKind::kObstruction:
		segment(x - 0.2f * r, y, x + 0.2f * r, y, width * 2, c, out);
		break;
	}
}

// The dotted circle of S-52's isolated danger / danger line.
void dottedCircle(float x, float y, float r, float width, Rgba c, DrawList *out)
{
	constexpr int kDots = 12;
	for (int k = 0; k < kDots; k++) {
		const float a0 = (float)(2 * kPi * k / kDots), a1 = a0 + (float)(kPi / kDots);
		segment(x + r * std::cos(a0), y + r * std::sin(a0), x + r * std::cos(a1), y + r * std::sin(a1), width, c, out);
	}
}

std::string dangerText(const OverlayDanger &d)
{
	const char *what = d.kind == DangerKind::kWreck ? "wreck" : d.kind == DangerKind::kRock ? "rock" : "obstruction";
	char b[96];
	if (d.watlev == 2 || (std::isfinite(d.depth_m) && d.depth_m < 0))
		std::snprintf(b, sizeof b, "%s, dries", what);
	else if (d.watlev == 4)
		std::snprintf(b, sizeof b, "%s, covers", what);
	else if (d.watlev == 5)
		std::snprintf(b, sizeof b, "%s, awash", what);
	else if (d.watlev == 1)
		std::snprintf(b, sizeof b, "%s, partly submerged", what);
	else if (std::isfinite(d.depth_m))
		std::snprintf(b, sizeof b, "%s %.1f m", what, d.depth_m);
	else
		std::snprintf(b, sizeof b, "%s, depth unknown", what);
	return b;
}

struct Shown {
	const OverlayDanger *d;
	Eigen::Vector2d uv;
	bool alert;
};

bool alertClass(const OverlayDanger &d, double safety_depth_m);

// The dangers drawn, nearest first: seen, at most kMaxDangers, and one
// symbol for a cluster (a wreck field, obstructions charted metres apart):
// the nearest; the others whose symbol would overlap one drawn are left out.
std::vector<Shown> shownDangers(const Frame &f, const FrameInput &in)
{
	std::vector<Shown> shown;
	for (size_t i = 0; i < in.dangers.size() && i < kMaxDangers; i++) {
		const OverlayDanger &d = in.dangers[i];
		Shown s{&d, {}, alertClass(d, f.s->safety_depth_m)};
		if (!dangerPixel(f, in, d, &s.uv))
			continue;
		const double r_px = s.alert ? 1.5 * kAlertRadius_px : 2.0 * kSubduedRadius_px;
		bool crowded = false;
		for (const Shown &o : shown)
			crowded = crowded || (o.uv - s.uv).norm() < r_px;
		if (!crowded)
			shown.push_back(s);
	}
	return shown;
}

bool alertClass(const OverlayDanger &d, double safety_depth_m)
{
	if (d.watlev == 1 || d.watlev == 2 || d.watlev == 4 || d.watlev == 5)
		return true; // above the water at some tide
	return !std::isfinite(d.depth_m) || d.depth_m < safety_depth_m;
}

} // namespace

bool dangerAlert(const OverlayDanger &d, double safety_depth_m)
{
	return alertClass(d, safety_depth_m);
}

void drawChartLines(const Frame &f, const FrameInput &in, DrawList *out)
{
	const Rgba shore = withAlpha(f.pal.other, 0.75f * f.pal.world_alpha);
	const Rgba structure = withAlpha(f.pal.other, 0.9f * f.pal.world_alpha);
	for (const OverlayChartLine &l : in.chart_lines) {
		const float width = l.kind == ChartLineKind::kShoreline ? 1.5f : 2.0f;
		addSeaPolyline(f, l.points, in.sea_height_m + l.height_m, width,
			       l.kind == ChartLineKind::kShoreline ? shore : structure, false, out, kLineStep_m);
	}
}

void drawChartDangers(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out)
{
	const Rgba alert = withAlpha(f.pal.alert, f.pal.world_alpha);
	const Rgba subdued = withAlpha(f.pal.other, 0.6f * f.pal.world_alpha);
	for (const Shown &sh : shownDangers(f, in)) {
		const OverlayDanger &d = *sh.d;
		const float x = (float)sh.uv.x(), y = (float)sh.uv.y();
		if (sh.alert) {
			dottedCircle(x, y, kAlertRadius_px, 2.0f, alert, out);
			glyph(d.kind, x, y, 0.7f * kAlertRadius_px, 2.0f, alert, out);
			labels->occupy({x - kAlertRadius_px, y - kAlertRadius_px, x + kAlertRadius_px, y + kAlertRadius_px});
		} else {
			glyph(d.kind, x, y, kSubduedRadius_px, 1.2f, subdued, out);
		}
	}
}

void labelChartDangers(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out)
{
	const Rgba c = withAlpha(f.pal.alert, f.pal.world_alpha);
	int n = 0;
	for (const Shown &sh : shownDangers(f, in)) {
		const OverlayDanger &d = *sh.d;
		const Eigen::Vector2d &uv = sh.uv;
		if (n >= kMaxDangerLabels)
			break;
		if (d.range_m > f.s->danger_label_m || !sh.alert)
			continue;
		if (!placeWorldLabel(f, labels, d.id, uv, kAlertRadius_px, dangerText(d), f.s->font_px * 0.85f, c, out))
			continue;
		n++;
	}
}

} // namespace bb::overlay::detail
