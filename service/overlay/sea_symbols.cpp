// SPDX-License-Identifier: MIT
// The sea-surface symbols of the dissertation's chapter 8: the planar
// rectangular grid (8.3), the circular range rings with bearing lines
// (8.4), the expected trajectory (8.5); and the horizon line. All lie on the
// sea surface, which is level (gravity-aligned through the fused attitude)
// and curved with the Earth; they are drawn only before the horizon.
#include "compose_internal.h"

#include <bb/core/frames.h>

#include <cmath>

namespace bb::overlay::detail {

void drawSeaGrid(const Frame &f, DrawList *out)
{
	// Centred grid_ahead_m ahead along the heading, 2 nx x 2 ny cells of
	// cell_x (along) x cell_y (across): 100 m x 25 m, nx 3, ny 10 by default.
	const OverlaySettings &s = *f.s;
	const double x0 = s.grid_ahead_m - s.grid_nx * s.grid_cell_x_m, x1 = s.grid_ahead_m + s.grid_nx * s.grid_cell_x_m;
	const double y0 = -s.grid_ny * s.grid_cell_y_m, y1 = s.grid_ny * s.grid_cell_y_m;
	const Rgba c = withAlpha(f.pal.grid, f.pal.world_alpha);
	for (int i = -s.grid_nx; i <= s.grid_nx; i++) {
		const double x = s.grid_ahead_m + i * s.grid_cell_x_m;
		if (x <= 0 || !f.beforeHorizon(x))
			continue;
		addWorldLine(f, {f.seaAhead(x, y0), f.seaAhead(x, y1)}, i == 0 ? 2.0f : 1.5f, c, out);
	}
	for (int j = -s.grid_ny; j <= s.grid_ny; j++) {
		const double y = j * s.grid_cell_y_m;
		addWorldLine(f, {f.seaAhead(std::max(x0, 1.0), y), f.seaAhead(std::min(x1, f.horizon_m), y)},
			     j == 0 ? 2.0f : 1.5f, c, out);
	}
}

void drawRangeRings(const Frame &f, DrawList *out)
{
	// Rings around own ship's camera, ring_spacing_m apart, and bearing
	// lines every (2 half-angle / sections) degrees within +-half-angle of
	// the bow: read a target's range and relative bearing off the sea.
	const OverlaySettings &s = *f.s;
	const Rgba c = withAlpha(f.pal.rings, f.pal.world_alpha);
	const double half = deg2rad(s.bearing_half_angle_deg);
	for (int k = 1; k <= s.ring_count; k++) {
		const double r = k * s.ring_spacing_m;
		if (!f.beforeHorizon(r))
			continue;
		std::vector<Eigen::Vector3d> pts;
		for (double a = -half - deg2rad(20); a <= half + deg2rad(20) + 1e-9; a += deg2rad(1))
			pts.push_back(f.seaAhead(r * std::cos(a), r * std::sin(a)));
		addWorldLine(f, pts, 1.8f, c, out);
		Eigen::Vector2d uv;
		if (f.pixel(f.seaAhead(r, 0), &uv) && f.cam->inImage(uv)) {
			Text t;
			t.utf8 = formatRange(r);
			t.pos = {(float)uv.x(), (float)uv.y() - 3};
			t.anchor = Anchor::kBottomCentre;
			t.size_px = s.font_px * 0.85f;
			t.colour = c;
			out->texts.push_back(t);
		}
	}
	const double outer = s.ring_count * s.ring_spacing_m;
	for (int i = 0; i <= s.bearing_sections; i++) {
		const double a = -half + 2 * half * i / std::max(s.bearing_sections, 1);
		addWorldLine(f, {f.seaAhead(0.25 * s.ring_spacing_m * std::cos(a), 0.25 * s.ring_spacing_m * std::sin(a)),
				 f.seaAhead(outer * std::cos(a), outer * std::sin(a))},
			     1.2f, withAlpha(c, 0.8f), out);
	}
}

void drawTrajectory(const Frame &f, const OwnShipState &own, DrawList *out)
{
	// Own ship's swept path: constant speed and rate of turn from the bow,
	// as wide as her beam. Only when she makes way.
	const OverlaySettings &s = *f.s;
	if (!own.valid || !std::isfinite(own.sog_m_s) || own.sog_m_s < 0.3)
		return;
	const double cog = std::isfinite(own.cog_deg) ? deg2rad(own.cog_deg) : f.heading_rad;
	const double rot = deg2rad(std::isfinite(own.rot_deg_s) ? own.rot_deg_s : 0.0);
	std::vector<Eigen::Vector3d> left, right;
	double n = 0, e = 0, c = cog;
	const double dt = 2.0;
	for (double t = 0; t <= s.trajectory_s + 1e-9; t += dt) {
		const double side_n = -std::sin(c) * s.beam_m / 2, side_e = std::cos(c) * s.beam_m / 2;
		if (std::hypot(n, e) > 15 && f.beforeHorizon(std::hypot(n, e))) {
			left.push_back(f.sea(n - side_n, e - side_e));
			right.push_back(f.sea(n + side_n, e + side_e));
		}
		n += own.sog_m_s * dt * std::cos(c);
		e += own.sog_m_s * dt * std::sin(c);
		c += rot * dt;
	}
	if (left.size() < 2)
		return;
	const Rgba edge = withAlpha(f.pal.track_edge, f.pal.world_alpha);
	addWorldLine(f, left, 2.0f, edge, out);
	addWorldLine(f, right, 2.0f, edge, out);
	// The fill: a polygon of the visible points of both edges.
	Polygon p;
	p.colour = withAlpha(f.pal.track_fill, f.pal.world_alpha);
	auto push = [&](const Eigen::Vector3d &q) {
		Eigen::Vector2d uv;
		if (f.pixel(q, &uv) && f.cam->inImage(uv, 400))
			p.points.push_back({(float)uv.x(), (float)uv.y()});
	};
	for (const auto &q : left)
		push(q);
	for (auto it = right.rbegin(); it != right.rend(); ++it)
		push(*it);
	if (p.points.size() >= 3)
		out->fills.push_back(p);
}

void drawHorizon(const Frame &f, DrawList *out)
{
	// The geometric horizon: the sea at the horizon distance all round,
	// seen across the camera's field.
	std::vector<Eigen::Vector3d> pts;
	for (double a = -100; a <= 100; a += 0.5) {
		const double az = f.heading_rad + deg2rad(a);
		pts.push_back(f.sea(f.horizon_m * std::cos(az), f.horizon_m * std::sin(az)));
	}
	addWorldLine(f, pts, 1.5f, withAlpha(f.pal.horizon, f.pal.world_alpha), out);
}

} // namespace bb::overlay::detail
