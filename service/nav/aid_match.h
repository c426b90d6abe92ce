// SPDX-License-Identifier: MIT
// Helpers for matching AIS aids to charted aids (internal to bb_nav).
#pragma once

#include <bb/config/enums.h>

#include <cstdint>
#include <optional>
#include <string>

namespace bb::nav::detail {

// NAME in upper case without whitespace: "Nab  tower" and "NAB TOWER" match.
std::string normalizedAidName(const std::string &name);

// The IALA category of an M.1371-5 "type of AtoN" code (Table 74 of Annex
// 8): 9..19 fixed beacons and 20..30 floating marks map to the cardinal,
// lateral, isolated danger, safe water and special marks; 4 is the
// emergency wreck marking buoy. Lights, RACONs, reference points,
// structures and light vessels (0..3, 5..8, 31) have no IALA category.
std::optional<AidType> aidTypeFromAis(uint8_t ais_aid_type);

// Horizontal distance (m) between two WGS-84 points, measured in the local
// tangent plane at the first; NAN if either is not finite. Exact to well
// under a metre at the distances it is used for (match radii).
double horizontalDistance_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg);

} // namespace bb::nav::detail
