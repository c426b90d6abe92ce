// SPDX-License-Identifier: MIT
// The route an ECDIS (or a GNSS plotter) sends on NMEA 0183: waypoint
// positions in WPL sentences, the route as lists of waypoint ids in RTE
// sentences (a route longer than one sentence holds is sent as a group,
// "sentence n of N"), and the leg it steers in RMB/APB. Assembled into the
// same Route an RTZ file gives, for the RouteTracker (docs/ROUTE.md,
// "The route from the ECDIS").
//
// Pure: values in, a Route out; no NMEA types (the pipeline translates the
// drivers' decoded sentences) and no clock (times are the samples').
#pragma once

#include <bb/route/route_types.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bb::route {

struct EcdisRouteCounters {
	uint64_t waypoints = 0;        // WPL accepted
	uint64_t route_sentences = 0;  // RTE accepted
	uint64_t routes = 0;           // complete routes published (a new or changed one)
	uint64_t rejected = 0;         // absurd WPL (position), RTE out of sequence, too long a route
	uint64_t incomplete = 0;       // complete RTE groups naming a waypoint no WPL gave (yet)
};

class EcdisRoute
{
public:
	static constexpr size_t kMaxWaypoints = 1000; // kept WPL positions (oldest dropped first)
	static constexpr size_t kMaxRouteLength = 500;

	/**
	 * addWaypoint() - a WPL: waypoint @id at @lat_deg, @lon_deg (WGS-84).
	 * A later WPL of the same id moves it. Return: 0, or -EINVAL for an
	 * empty id or a position outside [-90, 90] x [-180, 180] (counted).
	 */
	int addWaypoint(const std::string &id, double lat_deg, double lon_deg);

	/**
	 * addRouteSentence() - one RTE sentence: sentence @number of @total of
	 * route @route_id (@working: mode 'w', the route from the waypoint the
	 * ship comes from; else 'c', the complete route), listing @waypoints.
	 * A group is complete when sentences 1 .. @total arrived in order; a
	 * sentence out of sequence drops the group being collected (counted).
	 * Return: 0, 1 when this sentence completed a group, -EINVAL when
	 * rejected.
	 */
	int addRouteSentence(int total, int number, bool working, const std::string &route_id,
			     const std::vector<std::string> &waypoints);

	/**
	 * take() - the last complete route, when every waypoint of it has a
	 * position and it differs from the route last taken (ids, positions or
	 * name). @out: the route: name "<route_id>", waypoint names the NMEA
	 * ids, ids 1 .. n, legs loxodromes without XTD limits or speeds (RTE
	 * carries none); format kNmea. Return: true when @out was filled.
	 */
	bool take(Route *out);

	/**
	 * steering() - the leg the ECDIS steers, from RMB (or APB): the
	 * destination waypoint id and its cross-track error (m, > 0 to
	 * starboard of the track, as RouteStatus::xte_m). Call on each RMB.
	 */
	void steering(const std::string &dest_id, double xte_m, uint64_t t_ns);

	const std::string &destination() const { return dest_id_; }
	double ecdisXte_m() const { return xte_m_; }
	uint64_t steeringTime_ns() const { return steer_t_ns_; }
	const EcdisRouteCounters &counters() const { return c_; }

private:
	struct Position {
		double lat_deg, lon_deg;
		uint64_t order; // when it was last given (for dropping the oldest)
	};
	std::map<std::string, Position> wpts_;
	uint64_t order_ = 0;
	// The group being collected and the last complete one.
	std::string group_id_;
	int group_total_ = 0, group_next_ = 0;
	bool group_working_ = false;
	std::vector<std::string> group_;
	std::string complete_id_;
	std::vector<std::string> complete_;
	Route last_;
	bool have_last_ = false;
	std::string dest_id_;
	double xte_m_ = NAN;
	uint64_t steer_t_ns_ = 0;
	EcdisRouteCounters c_;
};

} // namespace bb::route
