// SPDX-License-Identifier: MIT
#include "compose_internal.h"

#include <bb/core/geodesy.h>

#include <cmath>
#include <cstdio>

namespace bb::overlay::detail {

bool Frame::pixel(const Eigen::Vector3d &p_e, Eigen::Vector2d *uv) const
{
	return cam->project(toCamera(p_e), uv, 1.0);
}

Eigen::Vector3d Frame::sea(double north_m, double east_m) const
{
	// The sea is a sphere: at d metres it has dropped d^2 / 2R below the
	// plane (2 cm at 500 m, 31 m at the horizon of a 44 m high camera).
	const double d2 = north_m * north_m + east_m * east_m;
	return p_e_sea + R_e_n * Eigen::Vector3d(north_m, east_m, d2 / (2 * 6371000.0));
}

Eigen::Vector3d Frame::seaAhead(double ahead_m, double right_m) const
{
	const double c = std::cos(heading_rad), s = std::sin(heading_rad);
	return sea(ahead_m * c - right_m * s, ahead_m * s + right_m * c);
}

bool Frame::beforeHorizon(double distance_m, double target_height_m) const
{
	const double target_horizon = std::sqrt(2 * 6371000.0 * std::max(target_height_m, 0.0));
	return distance_m < horizon_m + target_horizon;
}

void addWorldLine(const Frame &f, const std::vector<Eigen::Vector3d> &pts, float width, Rgba colour, DrawList *out)
{
	Polyline run;
	run.width_px = width;
	run.colour = colour;
	auto flush = [&] {
		if (run.points.size() >= 2)
			out->lines.push_back(run);
		run.points.clear();
	};
	for (size_t i = 0; i + 1 < pts.size(); i++) {
		// About every 10 m or 1/20 of the segment, whichever is finer.
		const double len = (pts[i + 1] - pts[i]).norm();
		const int n = std::max(1, std::min(200, (int)std::ceil(len / 10.0)));
		for (int k = (i == 0 ? 0 : 1); k <= n; k++) {
			const Eigen::Vector3d p = pts[i] + (pts[i + 1] - pts[i]) * ((double)k / n);
			Eigen::Vector2d uv;
			if (f.pixel(p, &uv) && f.cam->inImage(uv, 200)) {
				run.points.push_back({(float)uv.x(), (float)uv.y()});
			} else {
				flush();
			}
		}
	}
	flush();
}

std::string formatRange(double m)
{
	char b[32];
	if (!std::isfinite(m))
		return "-";
	if (m < 1852 * 0.5)
		std::snprintf(b, sizeof b, "%.0f m", m);
	else
		std::snprintf(b, sizeof b, "%.2f NM", m / 1852);
	return b;
}

std::string formatSpeedKn(double m_s)
{
	char b[32];
	if (!std::isfinite(m_s))
		return "-";
	std::snprintf(b, sizeof b, "%.1f kn", m_s * 3600 / 1852);
	return b;
}

} // namespace bb::overlay::detail
