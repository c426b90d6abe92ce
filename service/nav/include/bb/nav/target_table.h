// SPDX-License-Identifier: MIT
// The navigational target table (docs/NAV.md): charted aids from the
// configuration merged with live AIS, aged by the AIS reporting intervals,
// with range, bearing, CPA and TCPA relative to own ship, and the choice of
// what to draw.
//
// Pure: no clock, no files, no threads. Time comes in with the reports
// (hdr.t_meas_ns, CLOCK_MONOTONIC ns) and with update(). Not thread-safe:
// one thread owns a table; copy targets()/displayList() out to share them.
#pragma once

#include <bb/config/config_types.h>
#include <bb/nav/nav_types.h>
#include <bb/sample.h>

#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace bb::nav {

struct TableCounters {
	uint64_t ais_reports = 0;       // addAis() calls that were merged
	uint64_t ignored_reports = 0;   // base station or unknown kind (-ENOMSG), bad MMSI (-EINVAL)
	uint64_t out_of_order = 0;      // position older than the one held: not used
	uint64_t no_position = 0;       // position report with "not available" position
	uint64_t aids_matched = 0;      // AIS aids merged into a charted aid
	uint64_t aids_uncharted = 0;    // AIS aids (MMSIs) with no charted aid to merge with: drawn "not charted"
	uint64_t targets_lost = 0;      // removed by update()
	uint64_t radar_reports = 0;     // addRadar() calls that placed a target
	uint64_t radar_unplaced = 0;    // TTM without own position or a true bearing: not placed
	uint64_t radar_lost = 0;        // status 'L' from the radar
};

// Own ship when a radar report was made: to turn a TTM's range and bearing
// into a position. NAN when unknown.
struct RadarOwn {
	double lat_deg = NAN;
	double lon_deg = NAN;
	double heading_deg = NAN; // true; turns a relative bearing into a true one
};

class TargetTable
{
public:
	TargetTable() = default;

	// Set the parameters and the charted aids (ids 0..N-1 in AIDS order),
	// dropping every AIS target and the selection.
	// Returns 0, or -EINVAL: a charted aid with a latitude outside
	// [-90, 90], a longitude outside [-180, 180] or not finite, or a
	// parameter that is negative, not finite, or stale_factor <= 0 (the
	// table is then left empty).
	int init(const std::vector<ChartedAid> &aids, const NavDisplayParams &params = {});

	// Merge one AIS report (hdr.t_meas_ns is its time):
	//   BB_AIS_POSITION: the ship with that MMSI (created if new): position,
	//     SOG/COG/heading, nav status, and what type 19 adds (name, type,
	//     dimensions). A position older than the one held is ignored.
	//   BB_AIS_STATIC: name, callsign, ship type, dimensions of that ship
	//     (created without a position if new); only the fields the report
	//     carries (type 24 comes in two parts) overwrite.
	//   BB_AIS_AID_TO_NAV: the aid with that MMSI; at its first report it is
	//     matched to a charted aid by name (ignoring case and spaces), else
	//     to the nearest unmatched charted aid within match_radius_m, else
	//     it becomes an AIS-only aid with the next free id.
	// NAN fields ("not available") never overwrite known values, except a
	// new position report's SOG/COG/heading, which are its current motion.
	// Returns 0, or:
	//   -ENOMSG  base station report or unknown kind (not a target)
	//   -EINVAL  MMSI 0
	int addAis(const bb_ais_report &r);

	// Merge one radar target report (TTM or TLL; docs/NAV.md, "Radar
	// targets"), keyed by the radar's target number: TLL gives the position,
	// TTM range and bearing from OWN (a relative bearing with own heading),
	// and over-ground motion when the radar reports true motion. A report
	// marked lost removes the target. Returns 0, or -ENODATA when a TTM
	// cannot be placed (no own position, or a relative bearing without own
	// heading: counted, nothing changes).
	int addRadar(const bb_radar_target &r, const RadarOwn &own);
	const Target *findRadar(uint16_t number) const;

	// Age the targets at T_NS (CLOCK_MONOTONIC ns, normally non-decreasing):
	// set ais_stale/stale, remove lost targets (an aid merged with the chart
	// loses only its AIS part), dead-reckon ships to T_NS and compute range,
	// bearing, CPA and TCPA from OWN (its position and velocity at T_NS) in
	// the local tangent plane at own ship. With an unknown own position the
	// relative quantities are NAN; with an unknown own or target velocity
	// CPA and TCPA are NAN.
	// Returns the number of targets removed.
	int update(const OwnShip &own, uint64_t t_ns);

	// Every target: aids by id, then ships by MMSI.
	std::vector<Target> targets() const;

	// What to draw, in the order of targets(), each with its reasons:
	//   charted aids (with or without AIS): always (kShowCharted);
	//   AIS ships and AIS-only aids with a position: when range <=
	//     ais_max_range_m (kShowInRange), selected (kShowSelected), or
	//     cpa < cpa_caution_m and tcpa <= tcpa_caution_s (kShowCaution; a
	//     past CPA is the current range, so a close diverging ship counts).
	// Stale targets are included with stale set: the renderer draws them as
	// stale, never as valid. Ships without a position are never included.
	std::vector<DisplayItem> displayList() const;

	// The ship with MMSI, or the aid with ID; nullptr if there is none.
	const Target *findShip(uint32_t mmsi) const;
	const Target *findAid(uint32_t id) const;

	// Select a ship for display regardless of range (the selection ends
	// when the ship is lost). Returns 0, or -ENOENT if no ship has MMSI.
	int select(uint32_t mmsi);
	void deselect(uint32_t mmsi);
	void clearSelection();
	bool isSelected(uint32_t mmsi) const { return selected_.count(mmsi) != 0; }

	const NavDisplayParams &params() const { return params_; }
	const TableCounters &counters() const { return counters_; }

private:
	struct AidEntry {
		Target t;
		bool charted = false;
		double chart_lat_deg = NAN, chart_lon_deg = NAN;
		uint64_t ais_t_ns = 0;  // time of the AIS aid report; 0 if none held
	};

	int addPosition(const bb_ais_report &r);
	int addStatic(const bb_ais_report &r);
	int addAid(const bb_ais_report &r);
	uint32_t matchCharted(const bb_ais_report &r) const;
	bool ageAid(AidEntry &a, uint64_t t_ns);
	bool ageShip(Target &s, uint64_t t_ns);
	void associateRadar();

	NavDisplayParams params_;
	std::map<uint32_t, AidEntry> aids_;        // by id
	std::map<uint32_t, Target> ships_;         // by MMSI
	std::map<uint16_t, Target> radar_;         // by the radar's target number
	std::map<uint32_t, uint32_t> aid_by_mmsi_; // AIS aid MMSI -> aid id; kept when the AIS part is lost
	std::set<uint32_t> selected_;
	uint32_t next_aid_id_ = 0;
	TableCounters counters_;
};

} // namespace bb::nav
