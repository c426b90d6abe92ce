// SPDX-License-Identifier: MIT
// The planned route on the sea and in the panel (docs/OVERLAY.md): the
// track of the active leg and the legs after it, the cross-track limit
// lines of the active and the next leg, the next waypoints with their
// names, the wheel-over point of the active leg; and the route panel (the
// waypoint steered for, its distance and bearing, the cross-track error in
// the alert colour beyond the leg's limit). All of it comes from the route
// tracker through FrameInput::route; the composer draws it only on a valid
// pose, like every other world-relative symbol.
#include "compose_internal.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bb::overlay::detail {

namespace {

// Route lines are sampled this finely on the sea before projection: the
// lens bends them, and they are cut where they pass the horizon.
constexpr double kSampleStep_m = 10.0;
// Screen-space dashes of the limit lines (px): dashes in metres would
// shrink to nothing towards the horizon.
constexpr float kDashOn_px = 12, kDashOff_px = 8;

constexpr float kWaypointRadius_px = 9;
// Label ids of the route's names (the targets' are AIS MMSIs and
// 0x40000000 | aid id; zoom insets set the top bit).
constexpr uint32_t kRouteLabelId = 0x20000000u;

Eigen::Vector3d seaPoint(double lat_deg, double lon_deg, double sea_height_m)
{
	return geodeticToEcef({lat_deg, lon_deg, sea_height_m});
}

// A point of the route on the sea, when it is seen: before the horizon, in
// front of the camera, in the image.
bool waypointPixel(const Frame &f, const FrameInput &in, double lat_deg, double lon_deg, Eigen::Vector2d *uv)
{
	const Eigen::Vector3d p = seaPoint(lat_deg, lon_deg, in.sea_height_m);
	return f.beforeHorizon((p - f.p_e_ec).norm()) && f.pixel(p, uv) && f.cam->inImage(*uv);
}

// Cut a pixel polyline into dashes of kDashOn_px every kDashOn_px + kDashOff_px.
void dash(const Polyline &run, DrawList *out)
{
	Polyline d = run;
	d.points.clear();
	float phase = 0; // distance into the current on+off period
	for (size_t i = 0; i + 1 < run.points.size(); i++) {
		const Vec2 a = run.points[i], b = run.points[i + 1];
		const float len = std::hypot(b.x - a.x, b.y - a.y);
		float s = 0;
		while (s < len) {
			const bool on = phase < kDashOn_px;
			const float step = std::min(len - s, (on ? kDashOn_px : kDashOn_px + kDashOff_px) - phase);
			if (!(step > 0))
				break; // float rounding at the end of a segment
			const Vec2 p0{a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len};
			const Vec2 p1{a.x + (b.x - a.x) * (s + step) / len, a.y + (b.y - a.y) * (s + step) / len};
			if (on) {
				if (d.points.empty())
					d.points.push_back(p0);
				d.points.push_back(p1);
			}
			s += step;
			phase += step;
			if (on && phase >= kDashOn_px) {
				if (d.points.size() >= 2)
					out->lines.push_back(d);
				d.points.clear();
			}
			if (phase >= kDashOn_px + kDashOff_px)
				phase = 0;
		}
	}
	if (d.points.size() >= 2)
		out->lines.push_back(d);
}

} // namespace

// A geodetic polyline on the sea: sampled every STEP_M (kSampleStep_m for
// the route), cut where
// it is beyond the horizon, behind the camera or outside the lens's field.
void addSeaPolyline(const Frame &f, const std::vector<OverlayGeoPoint> &pts, double sea_height_m, float width,
		    Rgba colour, bool dashed, DrawList *out, double step_m)
{
	Polyline run;
	run.width_px = width;
	run.colour = colour;
	auto flush = [&] {
		if (run.points.size() >= 2) {
			if (dashed)
				dash(run, out);
			else
				out->lines.push_back(run);
		}
		run.points.clear();
	};
	// Each vertex's ECEF point once: a segment's end is the next one's start
	// (the conversion costs as much as a few samples' projection).
	Eigen::Vector3d b = pts.empty() ? Eigen::Vector3d::Zero() : seaPoint(pts[0].lat_deg, pts[0].lon_deg, sea_height_m);
	for (size_t i = 0; i + 1 < pts.size(); i++) {
		const Eigen::Vector3d a = b;
		b = seaPoint(pts[i + 1].lat_deg, pts[i + 1].lon_deg, sea_height_m);
		// No point of the segment comes nearer than |a - camera| - |b - a|:
		// an ocean route's far legs cost a distance each, not a sampling.
		if ((a - f.p_e_ec).norm() - (b - a).norm() > f.horizon_m) {
			flush();
			continue;
		}
		// A leg's polyline is sampled every 1 km (RouteGeometry): the chord
		// between samples sags 2 cm below the sea, nothing at these scales.
		const int n = std::max(1, std::min(2000, (int)std::ceil((b - a).norm() / step_m)));
		for (int k = (i == 0 ? 0 : 1); k <= n; k++) {
			const Eigen::Vector3d p = a + (b - a) * ((double)k / n);
			Eigen::Vector2d uv;
			if (f.beforeHorizon((p - f.p_e_ec).norm()) && f.pixel(p, &uv) && f.cam->inImage(uv, 200))
				run.points.push_back({(float)uv.x(), (float)uv.y()});
			else
				flush();
		}
	}
	flush();
}

namespace {

std::string formatXte(double xte_m)
{
	char b[48];
	const double a = std::fabs(xte_m);
	const char *side = xte_m > 0 ? " S" : xte_m < 0 ? " P" : "";
	if (a < 1852 * 0.5)
		std::snprintf(b, sizeof b, "XTE %.0f m%s", a, std::lround(a) == 0 ? "" : side);
	else
		std::snprintf(b, sizeof b, "XTE %.2f NM%s", a / 1852, side);
	return b;
}

} // namespace

void drawRoute(const Frame &f, const FrameInput &in, DrawList *out)
{
	const OverlayRoute &r = in.route;
	const Rgba c = withAlpha(f.pal.route, f.pal.world_alpha);
	for (const auto &l : r.limits)
		addSeaPolyline(f, l, in.sea_height_m, 1.5f, withAlpha(c, 0.85f), true, out);
	for (const auto &l : r.track)
		addSeaPolyline(f, l, in.sea_height_m, 3.0f, c, false, out);

	// The wheel-over point: a bar across the track, as wide as the ship.
	if (r.has_wheel_over && std::isfinite(r.wheel_over_course_deg)) {
		const double crs = deg2rad(r.wheel_over_course_deg), half = std::max(f.s->beam_m / 2, 5.0);
		const Eigen::Vector3d p = seaPoint(r.wheel_over.lat_deg, r.wheel_over.lon_deg, in.sea_height_m);
		const Eigen::Matrix3d R_e_n = rotationEcefFromNed(r.wheel_over.lat_deg, r.wheel_over.lon_deg);
		const Eigen::Vector3d across = R_e_n * Eigen::Vector3d(-std::sin(crs), std::cos(crs), 0);
		if (f.beforeHorizon((p - f.p_e_ec).norm()))
			addWorldLine(f, {p - half * across, p + half * across}, 3.0f, c, out);
	}

	// Waypoints: a circle (the chart's waypoint symbol, a constant size on
	// the screen so that a far one stays visible); labelRoute() names them.
	for (const OverlayWaypoint &w : r.next_wps) {
		Eigen::Vector2d uv;
		if (!waypointPixel(f, in, w.lat_deg, w.lon_deg, &uv))
			continue;
		Polyline ring;
		ring.closed = true;
		ring.width_px = 2.5f;
		ring.colour = c;
		for (int k = 0; k < 16; k++)
			ring.points.push_back({(float)(uv.x() + kWaypointRadius_px * std::cos(k * kPi / 8)),
					       (float)(uv.y() + kWaypointRadius_px * std::sin(k * kPi / 8))});
		out->lines.push_back(ring);
	}
}

// A label beside the point UV (a symbol of radius R_PX there), where the
// placer finds room, with a leader line when it is set off: the route's
// waypoints and the chart's dangers label themselves this way.
bool placeWorldLabel(const Frame &f, LabelPlacer *labels, uint32_t id, const Eigen::Vector2d &uv, float r_px,
		     const std::string &text, float size, Rgba c, DrawList *out)
{
	const Box around{(float)uv.x() - r_px, (float)uv.y() - r_px, (float)uv.x() + r_px, (float)uv.y() + r_px};
	const float pad = 3;
	const Vec2 sz = (*f.measure)(text, size, false);
	Vec2 tl;
	bool leader = false;
	if (!labels->place(id, around, sz.x + 2 * pad, sz.y + 2 * pad, &tl, &leader))
		return false;
	Text t;
	t.utf8 = text;
	t.pos = {tl.x + pad, tl.y + pad};
	t.size_px = size;
	t.colour = c;
	t.background = withAlpha(f.pal.text_bg, f.pal.world_alpha);
	t.padding_px = pad;
	out->texts.push_back(t);
	if (leader) {
		Polyline l;
		l.width_px = 1.2f;
		l.colour = withAlpha(c, 0.8f);
		l.points = {{(float)uv.x(), (float)uv.y()},
			    {std::clamp((float)uv.x(), tl.x, tl.x + sz.x + 2 * pad),
			     std::clamp((float)uv.y(), tl.y, tl.y + sz.y + 2 * pad)}};
		out->lines.push_back(l);
	}
	return true;
}

void labelRoute(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out)
{
	// After the targets' labels: a mark's name matters more than a
	// waypoint's; one that finds no free slot is left out.
	const OverlayRoute &r = in.route;
	const Rgba c = withAlpha(f.pal.route, f.pal.world_alpha);
	auto label = [&](uint32_t id, const Eigen::Vector2d &uv, float r_px, const std::string &text, float size) {
		placeWorldLabel(f, labels, id, uv, r_px, text, size, c, out);
	};
	for (size_t i = 0; i < r.next_wps.size(); i++) {
		Eigen::Vector2d uv;
		if (waypointPixel(f, in, r.next_wps[i].lat_deg, r.next_wps[i].lon_deg, &uv))
			label(kRouteLabelId | (uint32_t)i, uv, kWaypointRadius_px, r.next_wps[i].name, f.s->font_px);
	}
	Eigen::Vector2d uv;
	if (r.has_wheel_over && waypointPixel(f, in, r.wheel_over.lat_deg, r.wheel_over.lon_deg, &uv))
		label(kRouteLabelId | 0xffffu, uv, 4, "WOP", f.s->font_px * 0.85f);
}

void drawRoutePanel(const Frame &f, const FrameInput &in, DrawList *out, Box *reserved)
{
	const OverlayRoute &r = in.route;
	const OverlaySettings &s = *f.s;
	char b[256];
	std::string info = r.name.empty() ? std::string("ROUTE") : "ROUTE " + r.name;
	if (r.arrived) {
		info += "\narrived";
	} else if (!r.next_wps.empty()) {
		std::snprintf(b, sizeof b, "\n\xe2\x86\x92 %s  %s  %03.0f\xc2\xb0", r.next_wps[0].name.c_str(),
			      formatRange(r.distance_to_wp_m).c_str(),
			      std::isfinite(r.bearing_to_wp_deg) ? r.bearing_to_wp_deg : 0.0); // right arrow
		info += b;
		if (r.has_wheel_over && std::isfinite(r.to_wheel_over_m) && r.to_wheel_over_m >= 0)
			info += "\nWOP in " + formatRange(r.to_wheel_over_m);
	}
	std::string xte = std::isfinite(r.xte_m) ? formatXte(r.xte_m) : "XTE -";
	if (std::isfinite(r.xtd_limit_m)) {
		std::snprintf(b, sizeof b, " (limit %s)", formatRange(r.xtd_limit_m).c_str());
		xte += b;
	}
	const float x = (float)f.cam->width() - 10, pad = 6;
	const Vec2 sz_x = (*f.measure)(xte, s.font_px, r.outside_corridor);
	const Vec2 sz_i = (*f.measure)(info, s.font_px, false);
	const float y_xte = (float)f.cam->height() - 10;
	Text tx;
	tx.utf8 = xte;
	tx.size_px = s.font_px;
	tx.bold = r.outside_corridor;
	tx.colour = r.outside_corridor ? f.pal.banner : f.pal.text;
	tx.background = r.outside_corridor ? withAlpha(f.pal.alert, 0.85f) : f.pal.text_bg;
	tx.padding_px = pad;
	tx.anchor = Anchor::kBottomRight;
	tx.pos = {x, y_xte};
	Text ti = tx;
	ti.utf8 = info;
	ti.bold = false;
	ti.colour = f.pal.route;
	ti.background = f.pal.text_bg;
	ti.pos = {x, y_xte - sz_x.y - 2 * pad};
	out->texts.push_back(ti);
	out->texts.push_back(tx);
	const float w = std::max(sz_x.x, sz_i.x) + 2 * pad + 4;
	*reserved = {x - w, y_xte - sz_x.y - sz_i.y - 4 * pad - 4, (float)f.cam->width(), (float)f.cam->height()};
}

} // namespace bb::overlay::detail
