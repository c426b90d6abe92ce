// SPDX-License-Identifier: MIT
// Names of the estimator's mode and reasons, as the banner and the panel
// print them.
#include <bb/pose/pose_estimate.h>

#include <bb/core/geodesy.h>

#include <utility>

namespace bb::pose {

const char *modeName(FusionMode m)
{
	switch (m) {
	case FusionMode::kInitialising:
		return "INITIALISING";
	case FusionMode::kAligned:
		return "ALIGNED";
	case FusionMode::kDegraded:
		return "DEGRADED";
	case FusionMode::kFailed:
		return "FAILED";
	}
	return "?";
}

std::string reasonsText(uint32_t r)
{
	static const std::pair<uint32_t, const char *> names[] = {
		{kReasonAligning, "ALIGNING"},        {kReasonNoImu, "NO IMU"},
		{kReasonImuGap, "IMU GAP"},           {kReasonNoGnss, "NO GNSS"},
		{kReasonGnssRejected, "GNSS REJECTED"}, {kReasonGnssFrozen, "GNSS FROZEN"},
		{kReasonNoHeading, "HEADING LOST"},   {kReasonHeadingRejected, "HEADING REJECTED"},
		{kReasonHeadingFrozen, "HEADING FROZEN"}, {kReasonGnssLate, "GNSS LATE"},
		{kReasonGnssSuspect, "GNSS SUSPECT"},
	};
	std::string s;
	for (const auto &n : names) {
		if (r & n.first) {
			if (!s.empty())
				s += ", ";
			s += n.second;
		}
	}
	return s;
}

Geodetic seaSurfacePoint(const PoseEstimate &p, const Eigen::Vector3d &p_s_waterline_m)
{
	return ecefToGeodetic(p.p_e_es_m + p.R_e_s * p_s_waterline_m);
}

double seaSurfaceHeight_m(const PoseEstimate &p, const Eigen::Vector3d &p_s_waterline_m)
{
	return seaSurfacePoint(p, p_s_waterline_m).h_m;
}

} // namespace bb::pose
