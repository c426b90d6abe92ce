// SPDX-License-Identifier: MIT
// Closest point of approach on a flat local plane (docs/NAV.md, "CPA and
// TCPA"). Vectors are horizontal East-North components in metres (and m/s)
// of the local tangent plane at own ship; both vessels keep their velocity.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace bb::nav {

struct Approach {
	double cpa_m = NAN;  // distance at the closest point; NAN if the motion is unknown
	double tcpa_s = NAN; // time to it from now; < 0 when it is past
};

// Relative speeds below this (m/s) count as "no relative motion": then the
// range never changes, and cpa_m = the current range, tcpa_s = 0.
constexpr double kNoRelativeMotion_m_s = 1e-3;

// P_REL_EN_M: target minus own ship; V_REL_EN_M_S: target velocity minus
// own ship velocity. TCPA = -(p . v) / |v|^2 and CPA = |p + v TCPA|, except
// that for TCPA < 0 (diverging) CPA is the current range |p| by convention:
// the vessels will never be closer than now. Any NAN input gives NAN out.
Approach closestApproach(const Eigen::Vector2d &p_rel_en_m, const Eigen::Vector2d &v_rel_en_m_s);

// True bearing (deg, [0, 360)) of the East-North vector P_EN_M; NAN for the
// zero vector or NAN input.
double trueBearing_deg(const Eigen::Vector2d &p_en_m);

// East-North velocity from speed and course over ground (true, deg). A
// finite SOG below kNoRelativeMotion_m_s with an unknown course is taken as
// stopped (AIS often reports COG "not available" for a ship at rest); any
// other unknown gives NAN components.
Eigen::Vector2d velocityFromSogCog_en_m_s(double sog_m_s, double cog_deg);

} // namespace bb::nav
