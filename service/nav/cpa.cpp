// SPDX-License-Identifier: MIT
#include <bb/nav/cpa.h>

#include <bb/core/frames.h>

#include <cmath>

namespace bb::nav {

Approach closestApproach(const Eigen::Vector2d &p_rel_en_m, const Eigen::Vector2d &v_rel_en_m_s)
{
	Approach a;
	if (!p_rel_en_m.allFinite() || !v_rel_en_m_s.allFinite())
		return a;
	const double range_m = p_rel_en_m.norm();
	const double v2 = v_rel_en_m_s.squaredNorm();
	if (v2 < kNoRelativeMotion_m_s * kNoRelativeMotion_m_s) {
		a.cpa_m = range_m;
		a.tcpa_s = 0.0;
		return a;
	}
	a.tcpa_s = -p_rel_en_m.dot(v_rel_en_m_s) / v2;
	a.cpa_m = a.tcpa_s < 0.0 ? range_m : (p_rel_en_m + v_rel_en_m_s * a.tcpa_s).norm();
	return a;
}

double trueBearing_deg(const Eigen::Vector2d &p_en_m)
{
	if (!p_en_m.allFinite() || (p_en_m.x() == 0.0 && p_en_m.y() == 0.0))
		return NAN;
	// atan2(east, north): clockwise from north.
	return rad2deg(wrapTwoPi(std::atan2(p_en_m.x(), p_en_m.y())));
}

Eigen::Vector2d velocityFromSogCog_en_m_s(double sog_m_s, double cog_deg)
{
	if (std::isfinite(sog_m_s) && !std::isfinite(cog_deg) && sog_m_s < kNoRelativeMotion_m_s)
		return Eigen::Vector2d::Zero();
	if (!std::isfinite(sog_m_s) || !std::isfinite(cog_deg))
		return Eigen::Vector2d::Constant(NAN);
	const double c = deg2rad(cog_deg);
	return {sog_m_s * std::sin(c), sog_m_s * std::cos(c)};
}

} // namespace bb::nav
