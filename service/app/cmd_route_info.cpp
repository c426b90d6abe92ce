// SPDX-License-Identifier: MIT
// bridgebox route-info FILE: what a route file (RTZ or GPX) holds, as the
// route module reads it: waypoints, legs with course, length, geometry,
// corridor and wheel-over distance, and the totals.
#include "cli.h"

#include <bb/route/route_geometry.h>
#include <bb/route/route_io.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace bb::app {

namespace {

using namespace bb::route;

// "-" for NaN (not set in the file), else %.1f.
std::string orDash(double v, const char *fmt = "%.1f")
{
	if (!std::isfinite(v))
		return "-";
	char buf[32];
	std::snprintf(buf, sizeof(buf), fmt, v);
	return buf;
}

std::string speedWindow(const Leg &l)
{
	if (std::isnan(l.speed_min_kn) && std::isnan(l.speed_max_kn))
		return "-";
	return orDash(l.speed_min_kn) + ".." + orDash(l.speed_max_kn);
}

void printRoute(const std::string &path, const Route &r)
{
	const RouteGeometry g(r);
	std::printf("file: %s\n", path.c_str());
	std::printf("format: %s %s\n", r.format == RouteFormat::kRtz ? "RTZ" : r.format == RouteFormat::kGpx ? "GPX" : "NMEA", r.format_version.c_str());
	std::printf("name: %s\n", r.name.c_str());
	for (const std::string &n : r.notes)
		std::printf("note: %s\n", n.c_str());
	std::printf("waypoints: %zu\n", r.waypoints.size());
	std::printf("  %-6s %12s %13s %9s  %s\n", "id", "lat_deg", "lon_deg", "radius_m", "name");
	for (const Waypoint &w : r.waypoints)
		std::printf("  %-6lld %12.6f %13.6f %9.1f  %s\n", (long long)w.id, w.lat_deg, w.lon_deg,
			    w.turn_radius_m, w.name.c_str());
	std::printf("legs: %zu\n", g.legCount());
	std::printf("  %-13s %10s %10s %10s %-10s %8s %8s %10s %8s %12s\n", "from->to", "course_deg", "final_deg",
		    "length_nm", "geometry", "xtd_port", "xtd_stbd", "speed_kn", "turn_deg", "wheel_over_m");
	size_t tight = 0;
	for (size_t i = 0; i < g.legCount(); i++) {
		const LegPath &l = g.leg(i);
		const Leg &a = r.legs[i];
		const std::string ft = std::to_string(r.waypoints[i].id) + "->" + std::to_string(r.waypoints[i + 1].id);
		const bool last = i + 1 == g.legCount();
		const Turn &t = g.turns()[i + 1];
		tight += t.too_tight;
		std::printf("  %-13s %10.1f %10.1f %10.3f %-10s %8s %8s %10s %8s %12s%s\n", ft.c_str(),
			    l.initialCourse_deg(), l.finalCourse_deg(), l.length_m() / kMetresPerNm,
			    legGeometryName(a.geometry), orDash(a.xtd_port_m).c_str(), orDash(a.xtd_starboard_m).c_str(),
			    speedWindow(a).c_str(), last ? "-" : orDash(t.turn_deg, "%+.1f").c_str(),
			    last ? "-" : orDash(t.wheel_over_distance_m).c_str(),
			    t.too_tight ? "  (radius too large for these legs)" : "");
	}
	std::printf("total: %.3f nm (%.0f m), %zu legs, %zu turns with a radius too large\n",
		    g.totalLength_m() / kMetresPerNm, g.totalLength_m(), g.legCount(), tight);
}

} // namespace

int cmdRouteInfo(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox route-info FILE\n\n"
		"Read a route, RTZ (IEC 61174: .rtz) or GPX 1.1 (its first <rte>), and\n"
		"print its waypoints (id, lat, lon, turn radius, name) and legs (initial\n"
		"and final true course, length in NM, loxodrome or orthodrome, XTD limits\n"
		"to port and starboard in metres, planned speed, the turn at the leg's\n"
		"end and its wheel-over distance R*tan(turn/2) in metres), then totals.\n"
		"A bad file is reported as FILE:LINE: ELEMENT: reason, exit status 2.\n";
	if (wantsHelp(argc, argv) || argc != 2)
		return usage(kUsage, wantsHelp(argc, argv));
	const std::string path = argv[1];
	Route r;
	std::vector<RouteError> errors;
	if (readRouteFile(path, r, errors) != 0) {
		for (const RouteError &e : errors)
			std::fprintf(stderr, "%s\n", e.format().c_str());
		return kExitBadInput;
	}
	printRoute(path, r);
	return kExitOk;
}

} // namespace bb::app
