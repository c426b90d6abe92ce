// SPDX-License-Identifier: MIT
#include "compose_internal.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/light_symbols.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bb::overlay {

using namespace detail;

namespace {

constexpr double kEarthRadius_m = 6371000.0;

std::string targetLabel(const OverlayTarget &t)
{
	char b[256];
	std::string s = t.name.empty() ? (t.is_ship ? "unknown ship" : t.is_aircraft ? "aircraft" : "aid") : t.name;
	if (!t.type.empty())
		s += " \xc2\xb7 " + t.type; // middle dot
	std::snprintf(b, sizeof b, "\n%s  %03.0f\xc2\xb0", formatRange(t.range_m).c_str(), t.bearing_deg);
	s += b;
	if (t.is_aircraft) {
		s += std::isfinite(t.altitude_m) ? "  alt " + formatRange(t.altitude_m) : std::string("  alt n/a");
	}
	if (t.is_ship || t.is_aircraft || t.is_radar) {
		std::snprintf(b, sizeof b, "  %s", formatSpeedKn(t.sog_m_s).c_str());
		s += b;
		if (std::isfinite(t.cog_deg)) {
			std::snprintf(b, sizeof b, " %03.0f\xc2\xb0", t.cog_deg);
			s += b;
		}
		if (std::isfinite(t.cpa_m) && std::isfinite(t.tcpa_s) && t.tcpa_s > 0) {
			std::snprintf(b, sizeof b, "\nCPA %s in %.1f min", formatRange(t.cpa_m).c_str(), t.tcpa_s / 60);
			s += b;
		}
	}
	const std::string light = lightLabelLine(t);
	if (!light.empty())
		s += "\n" + light;
	s += aidFlagLines(t);
	if (t.is_ship && (t.sources & kFromRadar))
		s += "\nAIS + radar";
	if (t.is_radar && std::isfinite(t.age_s)) {
		std::snprintf(b, sizeof b, "\nradar, %.0f s ago", t.age_s);
		s += b;
	}
	return s;
}

// The symbol says where a target is known from: charted and AIS, a full
// box; charted only, corner brackets; AIS only, a dashed box.
void targetSymbol(const Box &b, uint32_t sources, float width, Rgba c, DrawList *out)
{
	const bool chart = sources & kFromChart, ais = sources & kFromAis;
	auto seg = [&](float x0, float y0, float x1, float y1) {
		Polyline l;
		l.width_px = width;
		l.colour = c;
		l.points = {{x0, y0}, {x1, y1}};
		out->lines.push_back(l);
	};
	if (chart && ais) {
		Polyline l;
		l.width_px = width;
		l.colour = c;
		l.closed = true;
		l.points = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
		out->lines.push_back(l);
	} else if (chart) {
		const float k = 0.3f * std::min(b.x1 - b.x0, b.y1 - b.y0);
		seg(b.x0, b.y0, b.x0 + k, b.y0), seg(b.x0, b.y0, b.x0, b.y0 + k);
		seg(b.x1, b.y0, b.x1 - k, b.y0), seg(b.x1, b.y0, b.x1, b.y0 + k);
		seg(b.x0, b.y1, b.x0 + k, b.y1), seg(b.x0, b.y1, b.x0, b.y1 - k);
		seg(b.x1, b.y1, b.x1 - k, b.y1), seg(b.x1, b.y1, b.x1, b.y1 - k);
	} else {
		const float dash = 5;
		for (float x = b.x0; x < b.x1; x += 2 * dash) {
			seg(x, b.y0, std::min(x + dash, b.x1), b.y0);
			seg(x, b.y1, std::min(x + dash, b.x1), b.y1);
		}
		for (float y = b.y0; y < b.y1; y += 2 * dash) {
			seg(b.x0, y, b.x0, std::min(y + dash, b.y1));
			seg(b.x1, y, b.x1, std::min(y + dash, b.y1));
		}
	}
}

// A radar (ARPA) target without AIS: a circle, as on the radar display
// (IEC 62388 draws a tracked target as a circle), so that it is never read
// as an AIS ship's box.
// A mark the camera sees: short ticks from the box's sides toward its
// centre, so that a symbol on what the camera found is told from one on
// where the chart and the pose put it.
void seenTicks(const Box &b, Rgba c, DrawList *out)
{
	const float cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2, k = 0.25f * (b.x1 - b.x0);
	const float ends[4][4] = {{b.x0, cy, b.x0 + k, cy}, {b.x1, cy, b.x1 - k, cy}, {cx, b.y0, cx, b.y0 + k},
				  {cx, b.y1, cx, b.y1 - k}};
	for (const auto &e : ends) {
		Polyline l;
		l.width_px = 2.0f;
		l.colour = c;
		l.points = {{e[0], e[1]}, {e[2], e[3]}};
		out->lines.push_back(l);
	}
}

void radarSymbol(const Box &b, float width, Rgba c, DrawList *out)
{
	const float cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2, r = (b.x1 - b.x0) / 2;
	Polyline l;
	l.width_px = width;
	l.colour = c;
	l.closed = true;
	for (int i = 0; i < 24; i++) {
		const float a = (float)(2 * M_PI * i / 24);
		l.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
	}
	out->lines.push_back(l);
}

// An aircraft seen from below or behind: fuselage, wings and tailplane in
// the target's box, so that a SAR aircraft is never read as a ship or a mark.
void aircraftSymbol(const Box &b, float width, Rgba c, DrawList *out)
{
	const float cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
	const float w = (b.x1 - b.x0) / 2, h = (b.y1 - b.y0) / 2;
	auto seg = [&](float x0, float y0, float x1, float y1) {
		Polyline l;
		l.width_px = width;
		l.colour = c;
		l.points = {{cx + x0 * w, cy + y0 * h}, {cx + x1 * w, cy + y1 * h}};
		out->lines.push_back(l);
	};
	seg(0, -0.9f, 0, 0.9f);          // fuselage
	seg(-1, -0.1f, 1, -0.1f);        // wings
	seg(-0.4f, 0.75f, 0.4f, 0.75f);  // tailplane
}

} // namespace

Composer::Composer(const CameraModel &camera, const OverlaySettings &s, MeasureText measure)
	: cam_(camera), s_(s), measure_(std::move(measure))
{
}

void Composer::compose(const FrameInput &in, DrawList *out, Stats *stats)
{
	Stats st;
	out->clear();
	Frame f;
	f.cam = &cam_;
	f.s = &s_;
	f.measure = &measure_;
	f.pal = palette(s_.palette);
	const pose::PoseEstimate &p = in.pose;

	// Integrity: no pose, no world-relative symbol; an uncertain attitude
	// fades them; either way the banner says why.
	std::string banner;
	if (!p.valid) {
		banner = "NO POSE: WORLD OVERLAYS OFF";
	} else if (p.sigma_att_max_deg() > s_.fade_sigma_deg) {
		char b[96];
		std::snprintf(b, sizeof b, "ATTITUDE UNCERTAIN (%.1f\xc2\xb0): OVERLAYS MAY BE MISPLACED", p.sigma_att_max_deg());
		banner = b;
		f.pal.world_alpha = 0.3f;
		st.faded = true;
	}
	const std::string reasons = pose::reasonsText(p.reasons);
	if (!reasons.empty())
		banner += (banner.empty() ? "" : " \xe2\x80\x94 ") + reasons; // em dash
	st.banner = banner;
	st.world_symbols = p.valid;

	std::vector<Box> reserved;
	if (p.valid) {
		f.R_c_e = p.R_e_c.transpose();
		f.p_e_ec = p.p_e_ec_m;
		const Geodetic g = ecefToGeodetic(p.p_e_ec_m);
		f.cam_lat = g.lat_deg;
		f.cam_lon = g.lon_deg;
		f.R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
		f.cam_height_m = std::max(g.h_m - in.sea_height_m, 0.5);
		f.horizon_m = std::sqrt(2 * kEarthRadius_m * f.cam_height_m);
		f.heading_rad = deg2rad(p.heading_deg);
		f.p_e_sea = geodeticToEcef({g.lat_deg, g.lon_deg, in.sea_height_m});

		if (s_.grid)
			drawSeaGrid(f, out);
		if (s_.range_rings)
			drawRangeRings(f, out);
		if (s_.trajectory)
			drawTrajectory(f, in.own, out);
		// The route only with a valid pose (and the tracker's status of
		// this frame): the pipeline updates it from the same pose.
		const bool route = s_.route && in.route.valid;
		drawChartLines(f, in, out);
		if (route)
			drawRoute(f, in, out);
		if (s_.highlight)
			drawLightSectors(f, in, out);
		if (s_.horizon)
			drawHorizon(f, out);
		if (route) {
			Box r;
			drawRoutePanel(f, in, out, &r);
			reserved.push_back(r);
		}
		if (s_.heading_tape) {
			Box r;
			drawHeadingTape(f, in.own, out, &r);
			reserved.push_back(r);
		}
	}
	if (s_.state_panel) {
		Box r;
		drawStatePanel(f, in, out, &r);
		reserved.push_back(r);
	}
	Box banner_box;
	if (!banner.empty()) {
		Text t;
		t.utf8 = banner;
		t.size_px = s_.font_px * 1.2f;
		t.bold = true;
		t.colour = f.pal.banner;
		t.background = st.faded || !p.valid ? f.pal.banner_bg : withAlpha(f.pal.banner_bg, 0.6f);
		t.padding_px = 8;
		t.anchor = Anchor::kTopCentre;
		t.pos = {cam_.width() / 2.0f, 50};
		out->texts.push_back(t);
		const Vec2 sz = measure_(banner, t.size_px, true);
		banner_box = {cam_.width() / 2.0f - sz.x / 2 - 10, 42, cam_.width() / 2.0f + sz.x / 2 + 10, 50 + sz.y + 10};
		reserved.push_back(banner_box);
	}
	if (!in.safety.empty()) {
		Box r;
		drawSafetyBanner(f, in, banner.empty() ? 42.0f : banner_box.y1 + 4, out, &r);
		reserved.push_back(r);
	}

	labels_.begin((float)cam_.width(), (float)cam_.height(), reserved);
	if (p.valid)
		drawChartDangers(f, in, &labels_, out);
	const bool route_labels = p.valid && s_.route && in.route.valid;
	if (!p.valid || !s_.highlight) {
		if (p.valid)
			labelChartDangers(f, in, &labels_, out);
		if (route_labels)
			labelRoute(f, in, &labels_, out);
		if (stats)
			*stats = st;
		return;
	}

	// Targets, nearest first: their boxes take their place before any label.
	struct Placed {
		const OverlayTarget *t;
		Box box;
		Eigen::Vector2d uv;
		double box_px;
	};
	std::vector<const OverlayTarget *> order;
	for (const OverlayTarget &t : in.targets)
		order.push_back(&t);
	std::sort(order.begin(), order.end(), [](auto *a, auto *b) { return a->range_m < b->range_m; });
	std::vector<Placed> placed;
	const double light_t_s = lightPhaseTime_s(in.t_utc_ns, in.t_ns);
	for (const OverlayTarget *t : order) {
		const Eigen::Vector3d p_e = geodeticToEcef({t->lat_deg, t->lon_deg, in.sea_height_m + t->height_m});
		const Eigen::Vector3d p_c = f.toCamera(p_e);
		const double d = p_c.norm();
		if (!f.beforeHorizon(d, t->height_m))
			continue; // behind the curve of the sea: it cannot be seen
		Eigen::Vector2d uv;
		if (!cam_.project(p_c, &uv, 1.0) || !cam_.inImage(uv))
			continue;
		if (t->seen)
			uv = Eigen::Vector2d(t->seen_u_px, t->seen_v_px);
		const double px = std::clamp(0.5 * cam_.fx() * t->size_m / std::max(d, 1.0), 9.0, 80.0);
		const Box b{(float)(uv.x() - px), (float)(uv.y() - px), (float)(uv.x() + px), (float)(uv.y() + px)};
		placed.push_back({t, b, uv, cam_.fx() * t->size_m / std::max(d, 1.0)});
		labels_.occupy(b);
		// A lit aid's flare above its box, kept clear of labels like the box.
		if (!t->light.character.empty() || !t->light.sectors.empty())
			labels_.occupy(drawLightFlare(f, *t, b, light_t_s, out));
	}
	for (const Placed &pl : placed) {
		const OverlayTarget &t = *pl.t;
		// An aid off position is in the caution colour: its mark is not
		// where the chart (or its own report) puts the danger it marks.
		const bool caution = t.caution || t.off_position;
		Rgba c = withAlpha(caution ? f.pal.caution : roleColour(f.pal, t.role), f.pal.world_alpha);
		if (t.virtual_aid)
			virtualAidSymbol(pl.box, caution || t.selected ? 3.0f : 2.0f, c, out);
		else if (t.is_aircraft)
			aircraftSymbol(pl.box, t.selected ? 3.0f : 2.0f, c, out);
		else if (t.is_radar)
			radarSymbol(pl.box, t.caution || t.selected ? 3.0f : 2.0f, c, out);
		else
			targetSymbol(pl.box, t.sources, t.caution || t.selected ? 3.0f : 2.0f, c, out);
		if (t.seen)
			seenTicks(pl.box, c, out);
		st.targets_drawn++;
		st.centres.push_back({t.id, {(float)pl.uv.x(), (float)pl.uv.y()}});
		const std::string text = targetLabel(t);
		const Vec2 sz = measure_(text, s_.font_px, false);
		Vec2 tl;
		bool leader = false;
		const float pad = 4;
		if (!labels_.place(t.id, pl.box, sz.x + 2 * pad, sz.y + 2 * pad, &tl, &leader)) {
			st.labels_hidden++;
			continue;
		}
		Text tx;
		tx.utf8 = text;
		tx.pos = {tl.x + pad, tl.y + pad};
		tx.size_px = s_.font_px;
		tx.colour = withAlpha(f.pal.text, f.pal.world_alpha);
		tx.background = withAlpha(f.pal.text_bg, f.pal.world_alpha);
		tx.padding_px = pad;
		out->texts.push_back(tx);
		if (t.off_position)
			colourLabelLine(f, "OFF POSITION", withAlpha(f.pal.caution, f.pal.world_alpha), out);
		st.labels++;
		if (leader) {
			Polyline l;
			l.width_px = 1.2f;
			l.colour = withAlpha(c, 0.8f);
			const float lx = std::clamp((float)pl.uv.x(), tl.x, tl.x + sz.x + 2 * pad);
			const float ly = std::clamp((float)pl.uv.y(), tl.y, tl.y + sz.y + 2 * pad);
			l.points = {{(float)pl.uv.x(), (float)pl.uv.y()}, {lx, ly}};
			out->lines.push_back(l);
		}
	}

	labelChartDangers(f, in, &labels_, out);
	if (route_labels)
		labelRoute(f, in, &labels_, out);

	// Zoom: far targets that are a few pixels across get a magnified inset.
	if (s_.zoom && !st.faded) {
		int n = 0;
		for (const Placed &pl : placed) {
			if (n >= s_.zoom_max || pl.box_px >= s_.zoom_below_px)
				continue;
			const float src = 36, dst = src * (float)s_.zoom_factor;
			Vec2 tl;
			bool leader;
			if (!labels_.place(pl.t->id | 0x80000000u, pl.box, dst, dst, &tl, &leader))
				continue;
			Inset in_;
			in_.src_x = (float)pl.uv.x() - src / 2;
			in_.src_y = (float)pl.uv.y() - src / 2;
			in_.src_w = in_.src_h = src;
			in_.dst_x = tl.x;
			in_.dst_y = tl.y;
			in_.dst_w = in_.dst_h = dst;
			in_.border = roleColour(f.pal, pl.t->role);
			out->insets.push_back(in_);
			Polyline l;
			l.width_px = 1.2f;
			l.colour = withAlpha(in_.border, 0.8f);
			l.points = {{(float)pl.uv.x(), (float)pl.uv.y()},
				    {std::clamp((float)pl.uv.x(), tl.x, tl.x + dst), std::clamp((float)pl.uv.y(), tl.y, tl.y + dst)}};
			out->lines.push_back(l);
			n++;
		}
		st.insets = n;
	}
	if (stats)
		*stats = st;
}

} // namespace bb::overlay
