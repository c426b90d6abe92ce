// SPDX-License-Identifier: MIT
#include "aid_match.h"

#include <bb/core/geodesy.h>

#include <cctype>
#include <cmath>

namespace bb::nav::detail {

std::string normalizedAidName(const std::string &name)
{
	std::string out;
	out.reserve(name.size());
	for (unsigned char c : name)
		if (!std::isspace(c))
			out.push_back((char)std::toupper(c));
	return out;
}

std::optional<AidType> aidTypeFromAis(uint8_t t)
{
	// Beacons (9..19) and floating marks (20..30) list the same eleven
	// marks in the same order.
	static constexpr AidType kMarks[] = {
		AidType::kCardinalN,
		AidType::kCardinalE,
		AidType::kCardinalS,
		AidType::kCardinalW,
		AidType::kLateralPort,
		AidType::kLateralStarboard,
		AidType::kPreferredChannelPort,
		AidType::kPreferredChannelStarboard,
		AidType::kIsolatedDanger,
		AidType::kSafeWater,
		AidType::kSpecial,
	};
	if (t == 4)
		return AidType::kEmergencyWreck;
	if (t >= 9 && t <= 19)
		return kMarks[t - 9];
	if (t >= 20 && t <= 30)
		return kMarks[t - 20];
	return std::nullopt;
}

double horizontalDistance_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg)
{
	if (!std::isfinite(lat1_deg) || !std::isfinite(lon1_deg) || !std::isfinite(lat2_deg) ||
	    !std::isfinite(lon2_deg))
		return NAN;
	const WorldFrame frame(Geodetic{lat1_deg, lon1_deg, 0.0});
	const Eigen::Vector3d p = frame.worldFromGeodetic(Geodetic{lat2_deg, lon2_deg, 0.0});
	return std::hypot(p.x(), p.y());
}

} // namespace bb::nav::detail
