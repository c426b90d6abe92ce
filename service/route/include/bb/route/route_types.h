// SPDX-License-Identifier: MIT
// The planned route as an ECDIS holds it: waypoints in order and the legs
// between them. Read from RTZ (IEC 61174) or GPX 1.1 by route_io.h; every
// distance here is in metres and every angle in degrees (RTZ's nautical
// miles are converted on reading, 1 NM = 1852 m). docs/ROUTE.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bb::route {

// 1 international nautical mile (m) and 1 knot (m/s).
constexpr double kMetresPerNm = 1852.0;
constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

// How a leg runs from its start waypoint to its end waypoint (RTZ
// geometryType). Loxodrome is what a leg is when the file does not say:
// the ECDIS default, and all a GPX route can be.
enum class LegGeometry : uint8_t {
	kLoxodrome,  // rhumb line: constant true course
	kOrthodrome, // great circle (WGS-84 geodesic): shortest way
};

// "loxodrome" / "orthodrome".
const char *legGeometryName(LegGeometry g);

enum class RouteFormat : uint8_t { kRtz, kGpx, kNmea }; // kNmea: RTE/WPL from an ECDIS (ecdis_route.h)

struct Waypoint {
	int64_t id = 0;       // RTZ waypoint id (unique); GPX: the 1-based index
	std::string name;     // "" when the file gives none
	double lat_deg = 0.0; // WGS-84, north positive
	double lon_deg = 0.0; // WGS-84, east positive, [-180, 180]
	// Radius of the turn at this waypoint onto the next leg; 0 = turn at
	// the waypoint itself. Not used at the first and last waypoint.
	double turn_radius_m = 0.0;
	int line = 0; // line of the waypoint element in the file (1-based)
};

// The leg from waypoints[i] to waypoints[i + 1] is legs[i]. In RTZ the
// <leg> element of waypoint i + 1 describes it (the first waypoint's <leg>
// has no effect); <defaultWaypoint><leg> fills what a waypoint leaves out.
struct Leg {
	LegGeometry geometry = LegGeometry::kLoxodrome;
	// Cross-track distance limits (the corridor) to port and to starboard of
	// the track (m, >= 0); NaN when the file sets none.
	double xtd_port_m;
	double xtd_starboard_m;
	// Planned speed window (kn, RTZ speedMin/speedMax); NaN when not given.
	double speed_min_kn;
	double speed_max_kn;
	Leg();
};

struct Route {
	RouteFormat format = RouteFormat::kRtz;
	std::string format_version; // RTZ "1.0" / "1.1" / "1.2"; GPX "1.1"
	std::string name;           // RTZ routeInfo routeName, GPX rte/name; may be ""
	std::vector<Waypoint> waypoints; // >= 2 in a route that loaded
	std::vector<Leg> legs;           // waypoints.size() - 1
	// Things read but left out, each a sentence ("2 more <rte> ignored").
	std::vector<std::string> notes;
};

} // namespace bb::route
