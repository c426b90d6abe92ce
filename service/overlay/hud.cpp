// SPDX-License-Identifier: MIT
// The heading tape (2-D world-relative: its ticks stand over the true
// bearings they name) and the own-ship state panel (screen-relative).
#include "compose_internal.h"

#include <bb/core/frames.h>

#include <cmath>
#include <cstdio>

namespace bb::overlay::detail {

void drawHeadingTape(const Frame &f, const OwnShipState &own, DrawList *out, Box *reserved)
{
	const OverlaySettings &s = *f.s;
	const float top = 4, h = 34;
	*reserved = {0, 0, (float)f.cam->width(), top + h + 4};
	Polygon bg;
	bg.colour = f.pal.tape_bg;
	bg.points = {{0, top}, {(float)f.cam->width(), top}, {(float)f.cam->width(), top + h}, {0, top + h}};
	out->fills.push_back(bg);
	// Each bearing's column: where that azimuth at the horizon is seen.
	auto column = [&](double az_rad, float *u) {
		Eigen::Vector2d uv;
		const Eigen::Vector3d p = f.sea(f.horizon_m * std::cos(az_rad), f.horizon_m * std::sin(az_rad));
		if (!f.pixel(p, &uv) || uv.x() < 0 || uv.x() > f.cam->width() - 1)
			return false;
		*u = (float)uv.x();
		return true;
	};
	// The ticks stand over true bearings found through the attitude: they
	// fade with the other world-relative symbols.
	const Rgba ink = withAlpha(f.pal.tape, f.pal.world_alpha);
	const double hdg = rad2deg(f.heading_rad);
	for (int d = (int)std::floor(hdg) - 90; d <= (int)std::ceil(hdg) + 90; d++) {
		if (d % 5)
			continue;
		float u;
		if (!column(deg2rad(d), &u))
			continue;
		const bool major = d % 10 == 0;
		Polyline tick;
		tick.width_px = 1.5f;
		tick.colour = ink;
		tick.points = {{u, top + h}, {u, top + h - (major ? 10.0f : 5.0f)}};
		out->lines.push_back(tick);
		if (major) {
			char b[8];
			std::snprintf(b, sizeof b, "%03d", ((d % 360) + 360) % 360);
			Text t;
			t.utf8 = b;
			t.pos = {u, top + 3};
			t.anchor = Anchor::kTopCentre;
			t.size_px = s.font_px * 0.85f;
			t.colour = ink;
			out->texts.push_back(t);
		}
	}
	// Heading: a caret at the bow's bearing with its value; COG: a diamond.
	float u;
	if (column(f.heading_rad, &u)) {
		Polygon caret;
		caret.colour = ink;
		caret.points = {{u - 7, top + h + 9}, {u + 7, top + h + 9}, {u, top + h}};
		out->fills.push_back(caret);
	}
	if (own.valid && std::isfinite(own.cog_deg) && column(deg2rad(own.cog_deg), &u)) {
		Polygon cog;
		cog.colour = withAlpha(f.pal.track_edge, f.pal.world_alpha);
		const float y = top + h - 14;
		cog.points = {{u, y - 6}, {u + 6, y}, {u, y + 6}, {u - 6, y}};
		out->fills.push_back(cog);
	}
}

void drawStatePanel(const Frame &f, const FrameInput &in, DrawList *out, Box *reserved)
{
	const OverlaySettings &s = *f.s;
	const OwnShipState &o = in.own;
	const pose::PoseEstimate &p = in.pose;
	char b[512];
	auto ll = [](double v, char pos, char neg) {
		char t[32];
		const double a = std::fabs(v);
		std::snprintf(t, sizeof t, "%02d\xc2\xb0%06.3f'%c", (int)a, (a - std::floor(a)) * 60, v >= 0 ? pos : neg);
		return std::string(t);
	};
	std::string text;
	if (o.valid) {
		std::snprintf(b, sizeof b, "%s  %s\nHDG %05.1f\xc2\xb0  COG %s  SOG %s\n", ll(o.lat_deg, 'N', 'S').c_str(),
			      ll(o.lon_deg, 'E', 'W').c_str(), o.heading_deg,
			      std::isfinite(o.cog_deg) ? (std::to_string((int)std::lround(o.cog_deg)) + "\xc2\xb0").c_str()
						       : "-",
			      formatSpeedKn(o.sog_m_s).c_str());
		text = b;
	} else {
		text = "position unknown\n";
	}
	std::snprintf(b, sizeof b, "%s  %s  att %.2f\xc2\xb0  pos %.1f m", o.fix.empty() ? "no fix" : o.fix.c_str(),
		      pose::modeName(p.mode), p.valid ? p.sigma_att_max_deg() : 0.0,
		      p.valid ? std::hypot(p.sigma_pos_ned_m.x(), p.sigma_pos_ned_m.y()) : 0.0);
	text += b;
	text += "\n" + chartPanelText(in.chart);
	if (in.stale_targets > 0) {
		std::snprintf(b, sizeof b, "\n%d AIS target%s lost", in.stale_targets, in.stale_targets == 1 ? "" : "s");
		text += b;
	}
	Text t;
	t.utf8 = text;
	t.size_px = s.font_px;
	t.colour = f.pal.text;
	t.background = f.pal.text_bg;
	t.padding_px = 6;
	t.anchor = Anchor::kBottomLeft;
	t.pos = {10, (float)f.cam->height() - 10};
	out->texts.push_back(t);
	const Vec2 sz = (*f.measure)(text, s.font_px, false);
	*reserved = {0, (float)f.cam->height() - 10 - sz.y - 14, 10 + sz.x + 14, (float)f.cam->height()};
}

} // namespace bb::overlay::detail
