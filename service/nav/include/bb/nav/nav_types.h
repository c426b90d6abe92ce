// SPDX-License-Identifier: MIT
// The value types of service/nav (docs/NAV.md): one navigational target as
// the renderer sees it, own ship's state, the display parameters, and the
// reasons a target is drawn.
//
// Times are CLOCK_MONOTONIC ns (the t_meas_ns of the samples); positions are
// WGS-84; angles are true (clockwise from north) in degrees. NAN means
// unknown, as in bb/sample.h.
#pragma once

#include <bb/config/config_types.h>
#include <bb/config/enums.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bb::nav {

enum class TargetKind : uint8_t { kAid, kShip, kAircraft, kRadar }; // kAircraft: AIS type 9 (SAR); kRadar: a radar (ARPA) target without AIS

// Target::sources bits: where a target is known from.
constexpr uint32_t kSourceCharted = 1u << 0; // configuration `charted_aids`
constexpr uint32_t kSourceAis = 1u << 1;     // AIS reports (types 1-3/18/19/27, 5/24, 21)
constexpr uint32_t kSourceCamera = 1u << 2;  // reserved for camera detections; not set yet
constexpr uint32_t kSourceRadar = 1u << 3;   // a radar's tracked target (TTM/TLL); on a ship: associated

// What kind of AIS station last reported the target; decides the ageing
// (docs/NAV.md, "Ageing").
enum class AisClass : uint8_t {
	kNone,      // no AIS position yet (chart only, or static data only)
	kA,         // types 1, 2, 3
	kB,         // types 18, 19
	kLongRange, // type 27
	kAton,      // type 21
	kSar,       // type 9, SAR aircraft
};

struct Target {
	uint32_t id = 0;        // aids: stable index (charted: config order, then AIS-only aids); ships: MMSI
	TargetKind kind = TargetKind::kAid;
	uint32_t sources = 0;   // kSource* bits
	uint32_t mmsi = 0;      // 0 for an aid known only from the chart
	std::string name;       // charted name, else the AIS name; "" if unknown
	std::string callsign;   // ships (types 5, 24 B); "" if unknown

	// Aids: the charted type; for AIS-only aids mapped from the M.1371 aid
	// type when it has an IALA meaning (9..30, 4), else empty.
	std::optional<AidType> aid_type;
	std::optional<IalaRegion> region; // charted aids only
	uint8_t ais_aid_type = 0;   // type 21 "type of AtoN" 0..31; 0 = not specified or no AIS
	bool virtual_aid = false;   // type 21: no physical aid at the position
	bool off_position = false;  // type 21: the aid reports itself off position
	uint8_t ship_type = 0;      // M.1371 ship and cargo type; 0 = not available
	uint8_t nav_status = 15;    // types 1-3, 27; 15 = not defined
	AisClass ais_class = AisClass::kNone;

	// Position: for an aid with a charted position the chart's (the AIS one
	// is in ais_lat/lon_deg); otherwise the last reported one, at
	// last_report_ns. NAN while unknown (a ship known only from static data).
	double lat_deg = NAN;
	double lon_deg = NAN;
	double height_m = NAN;      // aids: focal height above the waterline (chart); NAN if unknown
	double altitude_m = NAN;    // SAR aircraft: above sea level as reported; NAN if unknown
	double ais_lat_deg = NAN;   // charted aids with AIS: the AIS position; else NAN
	double ais_lon_deg = NAN;

	double sog_m_s = NAN;
	double cog_deg = NAN;       // [0, 360)
	double heading_deg = NAN;   // [0, 360)
	double to_bow_m = NAN, to_stern_m = NAN, to_port_m = NAN, to_starboard_m = NAN;
	double length_m = NAN;      // to_bow + to_stern
	double beam_m = NAN;        // to_port + to_starboard

	uint64_t last_report_ns = 0; // t_meas_ns of the last AIS position (or static data if no position); 0 if none
	double report_interval_s = NAN; // nominal M.1371 interval used for ageing; NAN for chart only

	// ais_stale: the AIS data is older than its stale limit. stale: the
	// target as a whole has no valid source (AIS stale and not charted); the
	// renderer must never draw a stale target as valid.
	bool ais_stale = false;
	bool stale = false;
	bool ais_position_disagrees = false; // charted aid: AIS position farther than match_radius_m
	double ais_offset_m = NAN;  // charted aid with an AIS position: from the chart's to the AIS one; else NAN

	// Radar targets (kind kRadar): the radar's target number, and the AIS
	// ship it was associated with at the last update() (0: none; then it is
	// drawn as a radar target, else only the ship is, with kSourceRadar).
	uint16_t radar_number = 0;
	uint32_t radar_ship_mmsi = 0;

	// Set by TargetTable::update(): the position dead-reckoned to the update
	// time (ships with SOG/COG; otherwise the reported position) and the
	// quantities relative to own ship. NAN when unknown.
	double dr_lat_deg = NAN;
	double dr_lon_deg = NAN;
	double range_m = NAN;
	double bearing_deg = NAN;   // true, from own ship, [0, 360)
	double cpa_m = NAN;
	double tcpa_s = NAN;        // < 0: the closest point is past; then cpa_m = range_m

	// Charted aids: the light's character ("Fl(2) R 6s"; "" unlit or not
	// known) and a sectored light's sectors (ChartedAid::light, light_sectors).
	std::string light;
	std::vector<ChartedLightSector> light_sectors;

	bool hasPosition() const { return std::isfinite(lat_deg) && std::isfinite(lon_deg); }
};

// Own ship at one time: position and velocity over ground. NAN velocity
// components mean unknown (no CPA/TCPA then).
struct OwnShip {
	double lat_deg = NAN;
	double lon_deg = NAN;
	double vel_north_m_s = NAN;
	double vel_east_m_s = NAN;
};

struct NavDisplayParams {
	double ais_max_range_m = 3704;  // 2 NM: AIS ships farther away are drawn only if selected or in caution
	double cpa_caution_m = 926;     // 0.5 NM
	double tcpa_caution_s = 1200;   // 20 min
	double match_radius_m = 50;     // AIS aid <-> charted aid by position; larger = "disagrees"
	double stale_factor = 3;        // stale after this many nominal reporting intervals
	double lost_after_s = 360;      // removed after this long (at least twice the stale time)
};

// DisplayItem::reasons bits.
constexpr uint32_t kShowCharted = 1u << 0;  // a charted aid: always drawn
constexpr uint32_t kShowInRange = 1u << 1;  // range <= ais_max_range_m
constexpr uint32_t kShowCaution = 1u << 2;  // cpa < cpa_caution_m and tcpa <= tcpa_caution_s
constexpr uint32_t kShowSelected = 1u << 3; // select()ed by the operator

struct DisplayItem {
	Target target;
	uint32_t reasons = 0; // kShow* bits, never 0
};

} // namespace bb::nav
