// SPDX-License-Identifier: MIT
// A simulator scenario: everything `bridgebox sim` needs to write a voyage
// (docs/SIMULATOR.md). Loaded from YAML through the config binder, so a bad
// scenario is reported like a bad bridgebox.yaml: file, line, column, key.
#pragma once

#include <bb/config/config_error.h>
#include <bb/config/enums.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bb::sim {

enum class ImuNoise { kSet1, kSet2, kIcm42688p, kNone };
enum class HeadingSentence { kThs, kHdt, kHdg };
enum class MruSentence { kPashr, kXdr, kPhtro };
enum class AisClass { kA, kB };
enum class TargetKind { kShip, kSarAircraft };
enum class Condition { kClear, kHaze, kLowSun, kNight };
enum class AidShape { kCan, kCone, kSphere, kPillar, kSpar };
// IALA categories; with the region they decide colour, shape and topmark
// (region A: port red cans, starboard green cones; region B the other way).
enum class IalaCategory {
	kPort, kStarboard, kNorth, kEast, kSouth, kWest, kIsolatedDanger, kSafeWater, kSpecial
};
enum class Region { kA, kB };

} // namespace bb::sim

namespace bb {
BB_CONFIG_ENUM_TRAITS(sim::ImuNoise, {sim::ImuNoise::kSet1, "set1"}, {sim::ImuNoise::kSet2, "set2"},
		      {sim::ImuNoise::kIcm42688p, "icm42688p"}, {sim::ImuNoise::kNone, "none"});
BB_CONFIG_ENUM_TRAITS(sim::HeadingSentence, {sim::HeadingSentence::kThs, "ths"},
		      {sim::HeadingSentence::kHdt, "hdt"}, {sim::HeadingSentence::kHdg, "hdg"});
BB_CONFIG_ENUM_TRAITS(sim::MruSentence, {sim::MruSentence::kPashr, "pashr"}, {sim::MruSentence::kXdr, "xdr"},
		      {sim::MruSentence::kPhtro, "phtro"});
BB_CONFIG_ENUM_TRAITS(sim::AisClass, {sim::AisClass::kA, "A"}, {sim::AisClass::kB, "B"});
BB_CONFIG_ENUM_TRAITS(sim::TargetKind, {sim::TargetKind::kShip, "ship"},
		      {sim::TargetKind::kSarAircraft, "sar_aircraft"});
BB_CONFIG_ENUM_TRAITS(sim::Condition, {sim::Condition::kClear, "clear"}, {sim::Condition::kHaze, "haze"},
		      {sim::Condition::kLowSun, "low_sun"}, {sim::Condition::kNight, "night"});
BB_CONFIG_ENUM_TRAITS(sim::AidShape, {sim::AidShape::kCan, "can"}, {sim::AidShape::kCone, "cone"},
		      {sim::AidShape::kSphere, "sphere"}, {sim::AidShape::kPillar, "pillar"},
		      {sim::AidShape::kSpar, "spar"});
BB_CONFIG_ENUM_TRAITS(sim::IalaCategory, {sim::IalaCategory::kPort, "port"},
		      {sim::IalaCategory::kStarboard, "starboard"}, {sim::IalaCategory::kNorth, "north"},
		      {sim::IalaCategory::kEast, "east"}, {sim::IalaCategory::kSouth, "south"},
		      {sim::IalaCategory::kWest, "west"}, {sim::IalaCategory::kIsolatedDanger, "isolated_danger"},
		      {sim::IalaCategory::kSafeWater, "safe_water"}, {sim::IalaCategory::kSpecial, "special"});
BB_CONFIG_ENUM_TRAITS(sim::Region, {sim::Region::kA, "A"}, {sim::Region::kB, "B"});
} // namespace bb

namespace bb::sim {

// A position either in the world frame (east/north of the origin) or by
// latitude/longitude; exactly one of the two is given (checked).
struct Place {
	double east_m = 0, north_m = 0;
	double lat_deg = 0, lon_deg = 0;
	bool geodetic = false; // lat/lon given
	bool world = false;    // east/north given
};

struct Waypoint {
	Place at;
	double speed_kn = 0; // speed on the leg that starts here
};

// One sinusoid of a motion component: a * sin(2 pi t / period + phase).
struct Sinusoid {
	double amplitude = 0; // deg for angles, m for heave
	double period_s = 10;
	double phase_deg = 0;
};

struct ShipMotionSpec {
	std::vector<Sinusoid> roll_deg, pitch_deg, heave_m, yaw_deg;
};

struct OwnShip {
	double length_m = 200, beam_m = 32, draft_m = 12;
	std::vector<Waypoint> route;      // at least 2 (from route_file when that is given)
	// An RTZ or GPX route file (relative to the scenario's folder) that
	// gives the route instead (docs/SIMULATOR.md, "Charts and route files").
	std::string route_file;
	int64_t route_from_id = 0;        // start at the waypoint with this id; 0: the first
	double route_speed_kn = 8;        // on legs for which the file gives no speed
	double max_rate_of_turn_deg_s = 0.6;
	double rot_ramp_s = 6;            // time to build up the rate of turn
	double acceleration_m_s2 = 0.05;  // speed changes at waypoints
	ShipMotionSpec motion;
};

struct CameraSpec {
	std::string name = "main";
	std::array<int, 2> image_size_px{1280, 720};
	double fps_hz = 15;
	std::array<double, 4> intrinsics_px{1000, 1000, 640, 360};
	std::array<double, 5> distortion{};
	std::array<double, 3> p_s_sc_m{150, 0, 30};
	std::array<double, 9> R_s_c{0, 0, 1, -1, 0, 0, 0, -1, 0};
	int jpeg_quality = 85;
	double exposure_ms = 5;
	double latency_ms = 30;           // exposure start -> buffer dequeued
	// The installation's record of the mounting is off by this (roll, pitch,
	// yaw about the ship's x, y, z axes): the recording's bb.config carries
	// R_s_c turned by it, the camera itself looks along R_s_c.
	std::array<double, 3> config_error_deg{0, 0, 0};
};

struct TimeWindow {
	double start_s = 0;
	double duration_s = 0;
};

// Whether t_s falls in one of the windows (outages, freezes, gaps).
inline bool inAnyWindow(const std::vector<TimeWindow> &windows, double t_s)
{
	for (const TimeWindow &w : windows)
		if (t_s >= w.start_s && t_s < w.start_s + w.duration_s)
			return true;
	return false;
}

// A GNSS position jump: the receiver reports positions offset by this much.
struct GnssJump {
	double start_s = 0, duration_s = 0;
	double east_m = 0, north_m = 0;
};

// A spoofer's drift: from start_s the reported position walks away at
// east/north_m_s (its speed reached over ramp_s, an acceleration the INS
// barely sees), and the reported velocity walks with it, so that position
// and velocity agree; at start_s + duration_s the spoofer stops and the
// receiver is back on the truth.
struct GnssDrift {
	double start_s = 0, duration_s = 0, ramp_s = 0;
	double east_m_s = 0, north_m_s = 0;
};

struct ImuSpec {
	bool enabled = true;
	ImuNoise noise = ImuNoise::kSet1;
	int odr_hz = 200;
	int accel_range_g = 2;
	int gyro_range_dps = 250;
	double fifo_read_interval_ms = 20; // the driver's burst-read period
	double fifo_read_jitter_ms = 6;    // each read late by up to this (a dithered timer)
	double chip_clock_ppm = 40;        // the chip's ODR clock error
	std::array<double, 3> p_s_si_m{};
	std::array<double, 9> R_s_imu{1, 0, 0, 0, 1, 0, 0, 0, 1};
	std::vector<TimeWindow> gaps;      // no samples (fault injection)
};

struct GnssSpec {
	bool enabled = true;
	std::string port = "gnss";
	int baud_bd = 38400;
	double rate_hz = 5;
	double latency_ms = 110;           // fix time -> first byte on the line
	std::string talker = "GN";
	bool gst = true, zda = true, vtg = true;
	double horizontal_sigma_m = 1.0;
	double vertical_sigma_m = 2.0;
	double velocity_sigma_m_s = 0.05;
	double correlation_time_s = 60;    // position errors are first-order Gauss-Markov
	std::array<double, 3> p_s_sa_m{};
	std::vector<TimeWindow> outages;
	std::vector<GnssJump> jumps;
	std::vector<GnssDrift> drifts;
};

struct HeadingSpec {
	bool enabled = true;
	std::string port = "heading";
	int baud_bd = 4800;
	HeadingSentence sentence = HeadingSentence::kThs;
	std::string talker = "HE";
	double rate_hz = 10;
	double latency_ms = 30;
	double sigma_deg = 0.1;
	double deviation_deg = 0;          // HDG only
	double variation_deg = 0;          // HDG only, east positive
	std::vector<TimeWindow> freezes;   // repeats its last value (fault injection)
	std::vector<TimeWindow> outages;   // sends nothing: the sensor or its line is dead
	bool rot = false;                  // also a ROT sentence with each heading (a gyrocompass)
	double rot_sigma_deg_s = 0.05;     // its white error
};

// A speed log (EM or Doppler): the speed through water along the ship's
// heading at its transducer, as VHW.
struct SpeedLogSpec {
	bool enabled = false;
	std::string port = "log";
	int baud_bd = 4800;
	std::string talker = "VW";
	double rate_hz = 1;
	double latency_ms = 100;
	double sigma_kn = 0.1;             // white error
	double scale_error = 0;            // reads (1 + this) x the true speed
	std::array<double, 3> p_s_sl_m{};  // transducer in the ship frame
	std::vector<TimeWindow> outages;
	double filter_lateral_sigma_m_s = 0.2; // the recorded bridgebox.yaml's fusion.water.lateral_sigma_m_s
};

// The ship's own motion reference unit (or INS, or an autopilot's AHRS):
// roll, pitch and heave (and with PASHR the true heading) at its rate. Its
// error is white noise plus a slow bias per axis (first-order Gauss-Markov):
// a motion sensor is a filter itself, and its errors last.
struct MruSpec {
	bool enabled = false;
	std::string port = "mru";
	int baud_bd = 38400;
	MruSentence sentence = MruSentence::kPashr;
	std::string talker = "II";         // XDR only
	double rate_hz = 25;
	double latency_ms = 20;
	double sigma_deg = 0.01;           // white error of roll and pitch
	double bias_sigma_deg = 0.03;      // the slow error's 1-sigma
	double bias_tau_s = 60;            // and its correlation time
	double heave_sigma_m = 0.05;
	bool heading = false;              // PASHR: send the true heading too
	double heading_sigma_deg = 0.1;
	bool send_sigmas = true;           // PASHR: fill its sigma fields with the truth of the above
	std::vector<TimeWindow> outages;
	double filter_sigma_deg = 0;       // the recorded bridgebox.yaml's attitude_sigma_deg (0: from the errors above)
};

// The water the ship sails in: a current (set: the direction it flows
// towards; drift: its speed) and the leeway the wind gives the hull. The
// ship keeps its planned track over ground and heads so that its track
// through the water is that less the current: heading = water track -
// leeway.
struct WaterSpec {
	double current_set_deg = 0;
	double current_drift_kn = 0;
	double leeway_deg = 0;             // water track minus heading, hull slipping to starboard positive
};

struct AisSpec {
	bool enabled = true;
	std::string port = "ais";
	int baud_bd = 38400;
	int64_t own_mmsi = 0;              // 0: no VDO of own ship
};

// A safety related text a target broadcasts once (AIS type 14) at t_s.
struct SafetyTextSpec {
	double t_s = 0;
	std::string text;                  // 1..161 characters of 6-bit ASCII
};

struct Target {
	std::string name;
	TargetKind kind = TargetKind::kShip;
	bool ais = true;                   // ships only: false, a boat without AIS (radar and camera only)
	int64_t mmsi = 0;
	AisClass ais_class = AisClass::kA;
	std::string callsign;
	int ship_type = 70;                // AIS ship and cargo type
	double length_m = 120, beam_m = 20;
	std::vector<Waypoint> route;       // at least 2
	double max_rate_of_turn_deg_s = 0.5;
	double altitude_m = 300;           // SAR aircraft: flies its route at this height (AIS type 9)
	std::vector<SafetyTextSpec> safety_texts; // AIS targets: type 14 broadcasts
};

struct RadarTrack {
	std::string target;                // a target's name
};

// A radar with ARPA: TTM for each tracked target every antenna turn, from
// the truth (own ship's reference point and the target) with white range
// and bearing errors; true bearing, true motion, unit N.
struct RadarSpec {
	bool enabled = false;
	std::string port = "radar";
	int baud_bd = 4800;
	std::string talker = "RA";
	double interval_s = 2.5;           // one antenna turn
	double latency_ms = 0;
	double range_sigma_m = 10;
	double bearing_sigma_deg = 0.3;
	bool tll = false;                  // also a TLL (the target's position) after each TTM
	std::vector<RadarTrack> tracks;    // the targets it tracks; TTM number = place in this list + 1
};

// An ECDIS sending own ship's route (WPL for each waypoint, then the RTE
// group) every route_interval_s and the leg it steers (RMB) every
// rmb_interval_s.
struct EcdisSpec {
	bool enabled = false;
	std::string port = "ecdis";
	int baud_bd = 4800;
	std::string talker = "EC";
	double route_interval_s = 10;
	double rmb_interval_s = 1;
	double latency_ms = 0;
	std::string route_id = "ROUTE";
};

struct AidSpec {
	std::string name;
	int64_t mmsi = 0;                  // 0: charted only, no AIS (type 21)
	Place at;
	IalaCategory category = IalaCategory::kPort;
	Region region = Region::kA;
	std::string shape;                 // can|cone|sphere|pillar|spar; empty: from the category
	double height_m = 3.0;             // above the waterline
	double diameter_m = 1.8;
	bool virtual_aid = false;          // AIS only: nothing to see
	bool off_position = false;         // type 21's off-position flag set (its monitoring says it has moved)
	std::string light_character;       // e.g. "Fl(2) R 6s"; empty: unlit
	int aid_type = 0;                  // AIS type 21 code; 0: from the category
};

struct ShorePoint {
	Place at;
};

struct ShoreSpec {
	std::vector<ShorePoint> points;
	double height_m = 15;
};

// An S-57 ENC cell the world is built from (docs/SIMULATOR.md, "Charts and
// route files"): its buoys and beacons become aids, its coastline and
// shoreline constructions shores.
struct ChartedAis {
	std::string name;                  // the aid's chart name (OBJNAM)
	int64_t mmsi = 0;                  // its AIS AtoN MMSI (type 21)
};

struct ChartSpec {
	std::string path;                  // the .000 cell (updates beside it applied); "" none
	double radius_m = 4000;            // only what lies within this distance of the origin
	Region region = Region::kA;        // lateral marks when the cell does not say (M_NSYS)
	double land_height_m = 8;          // coastline whose height the chart does not give
	bool aids = true, shores = true;
	std::vector<ChartedAis> ais;       // chart aids that also send AIS type 21
};

struct VisualSpec {
	Condition condition = Condition::kClear;
	double visibility_m = 20000;
	double wave_height_m = 0.6;
	double wave_direction_deg = 200;
	double sun_elevation_deg = 40;
	double sun_azimuth_deg = 300;
};

struct Scenario {
	int version = 1;
	std::string name;
	int64_t seed = 1;
	double duration_s = 60;
	std::string start_utc = "2026-06-01T12:00:00Z";
	std::array<double, 3> origin{0, 0, 0}; // lat_deg, lon_deg, h_m
	OwnShip own_ship;
	std::vector<CameraSpec> cameras;
	ImuSpec imu;
	GnssSpec gnss;
	HeadingSpec heading;
	SpeedLogSpec speed_log;
	MruSpec mru;
	WaterSpec water;
	AisSpec ais;
	RadarSpec radar;
	EcdisSpec ecdis;
	std::vector<Target> targets;
	std::vector<AidSpec> aids;
	std::vector<ShoreSpec> shores;
	ChartSpec chart;
	VisualSpec visual;
	// Line and column of the keys loadScenarioFiles() reports errors on
	// ("chart.path", "own_ship.route_file", ...), set by the loader.
	std::map<std::string, std::array<int, 2>> key_pos;
};

// Load and check a scenario file (0, or -EINVAL / -errno with @errors).
int loadScenarioFile(const std::string &path, Scenario &out, std::vector<ConfigError> &errors);
int loadScenarioString(const std::string &text, const std::string &name, Scenario &out,
		       std::vector<ConfigError> &errors);

/**
 * loadScenarioFiles() - read the files a loaded scenario names: the own-ship
 * route from own_ship.route_file, the aids and shores of chart.path (paths
 * relative to @scenario_path's folder). Nothing is done for a scenario that
 * names neither. loadScenarioFile() calls it; loadScenarioString() does no
 * file I/O, so that a recorded scenario loads without its files.
 * Return: 0, or -EINVAL with @errors naming the scenario file, the key and
 * the route's or chart's own error (its file, line or record).
 */
int loadScenarioFiles(Scenario &s, const std::string &scenario_path, std::vector<ConfigError> &errors);

// "2026-06-01T12:00:00Z" -> ns since 1970; false if not a valid UTC time.
bool parseUtc(const std::string &s, int64_t *t_utc_ns);

// The markdown reference of every scenario key (docs/SIMULATOR.md).
std::string scenarioReferenceMarkdown();

} // namespace bb::sim
