// SPDX-License-Identifier: MIT
// What the composer needs to know for one frame, as plain values: the pose
// of the camera at the frame's time (from the pose module), own ship's state, the
// targets (from service/nav), and the settings. The pipeline fills it.
#pragma once

#include <bb/core/camera_model.h>
#include <bb/overlay/overlay_chart.h>
#include <bb/pose/pose_estimate.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace bb::overlay {

// Where a target is known from (bits).
enum TargetSource : uint32_t { kFromChart = 1u << 0, kFromAis = 1u << 1, kFromCamera = 1u << 2, kFromRadar = 1u << 3 };

// The colour of a target's symbol: the colour of the mark itself (IALA: a
// port-hand mark is red in region A and green in region B), or a ship.
enum class TargetRole { kRed, kGreen, kCardinal, kIsolatedDanger, kSafeWater, kSpecial, kShip, kAircraft, kOther };

struct OverlayTarget {
	uint32_t id = 0;              // stable across frames (label hysteresis)
	bool is_ship = false;
	bool is_aircraft = false;     // a SAR aircraft (AIS type 9): an aircraft symbol, its altitude
	bool is_radar = false;        // a radar (ARPA) target without AIS: a circle, its age
	double age_s = NAN;           // radar targets: since the radar last reported it
	double altitude_m = NAN;      // aircraft: as reported; NAN if unknown
	uint32_t sources = 0;         // TargetSource bits
	TargetRole role = TargetRole::kOther;
	std::string name;             // "P1", "MAERSK KOTKA"
	std::string type;             // "port lateral", "cargo"
	double lat_deg = 0, lon_deg = 0;
	double height_m = 2;          // of the point to mark, above the sea
	double size_m = 2;            // across, for the box (ships: length)
	double range_m = 0, bearing_deg = 0;
	double sog_m_s = NAN, cog_deg = NAN; // ships
	double cpa_m = NAN, tcpa_s = NAN;
	bool caution = false;         // inside the CPA/TCPA caution zone
	bool selected = false;
	OverlayLight light;           // charted aids: the light on it ("" character: unlit)
	// Aids from AIS type 21 (docs/OVERLAY.md, "AIS aids to navigation"):
	bool virtual_aid = false;     // no physical mark there: a diamond, never the box of a mark
	bool off_position = false;    // the aid reports itself off position: symbol and flag in the caution colour
	double ais_offset_m = NAN;    // a charted aid whose AIS position is beyond the match radius: how far; else NAN
	// Charted aids the camera sees in this frame (vision associated a
	// detection): the symbol goes where it was seen, not where the pose
	// projects the chart's position (docs/VISION.md).
	bool seen = false;
	double seen_u_px = 0, seen_v_px = 0;
};

struct OwnShipState {
	bool valid = false;
	double lat_deg = 0, lon_deg = 0;
	double heading_deg = 0, cog_deg = NAN, sog_m_s = NAN, rot_deg_s = 0;
	std::string fix;              // "GNSS fix", "DGNSS", "no fix"
};

// A point on the sea, WGS-84 (drawn at the frame's sea_height_m).
struct OverlayGeoPoint {
	double lat_deg = 0, lon_deg = 0;
};

struct OverlayWaypoint {
	std::string name;             // the file's name, or "WP<id>" when it gives none
	double lat_deg = 0, lon_deg = 0;
};

// The planned route as the route tracker (service/route) sees it at this
// frame: the pipeline fills it from RouteTracker::status() and the route's
// geometry. Nothing of it is drawn unless valid and the pose is valid.
struct OverlayRoute {
	bool valid = false;           // a route is loaded and the tracker has a status for this frame
	std::string name;             // the route's name ("" when the file gives none)
	// The centre lines of the active leg and the legs after it, in order.
	std::vector<std::vector<OverlayGeoPoint>> track;
	// Cross-track limit lines (XTD) of the active and the next leg, both
	// sides; a side without a limit is left out.
	std::vector<std::vector<OverlayGeoPoint>> limits;
	std::vector<OverlayWaypoint> next_wps; // the waypoint steered for and up to 2 after it
	bool has_wheel_over = false;  // the active leg ends in a turn
	OverlayGeoPoint wheel_over;   // its wheel-over point
	double wheel_over_course_deg = NAN; // the leg's course there (the bar is drawn across it)
	double to_wheel_over_m = NAN; // along the track; < 0 past it
	double xte_m = NAN;           // > 0 own ship is to starboard of the track
	double xtd_limit_m = NAN;     // the limit on the side she is on; NaN: none
	bool outside_corridor = false;
	double distance_to_wp_m = NAN, bearing_to_wp_deg = NAN; // to next_wps[0]
	bool arrived = false;         // past the last waypoint
};

// An AIS safety related text in force (types 12 and 14), for the alert
// banner; the text is sanitised already (service/nav SafetyMessageList).
struct OverlaySafetyText {
	uint32_t mmsi = 0;            // the sender
	std::string name;             // the sender's name if the target table knows it; else ""
	std::string text;
	double age_s = 0;             // since it was last heard
	bool addressed = false;       // type 12; else 14, broadcast
	uint32_t dest_mmsi = 0;       // type 12's addressee
	bool to_own = false;          // addressed to own ship
};

// A charted danger near own ship (WRECKS, OBSTRN, UWTROC), from the
// pipeline's per-frame chart query (docs/OVERLAY.md, "Charted dangers and
// shoreline").
enum class DangerKind : uint8_t { kWreck, kObstruction, kRock };

struct OverlayDanger {
	uint32_t id = 0;              // stable across frames (label hysteresis)
	DangerKind kind = DangerKind::kObstruction;
	double lat_deg = 0, lon_deg = 0; // its point; a line or area danger's point nearest own ship
	double depth_m = NAN;         // VALSOU over it; NAN: not charted; < 0: dries
	int watlev = 0;               // WATLEV: 1 partly submerged, 2 dry, 3 under, 4 covers/uncovers, 5 awash; 0 not charted
	double range_m = 0;           // from own ship
};

// A charted line on the sea, cut at the chart query's range.
enum class ChartLineKind : uint8_t { kShoreline /* COALNE */, kStructure /* SLCONS, PONTON */, kBridge };

struct OverlayChartLine {
	ChartLineKind kind = ChartLineKind::kShoreline;
	double height_m = 0;          // above the sea: a bridge's vertical clearance, else 0 (the waterline)
	std::vector<OverlayGeoPoint> points;
};

struct OverlaySettings {
	bool highlight = true, zoom = true, grid = true, range_rings = true, trajectory = true;
	bool horizon = true, heading_tape = true, state_panel = true, route = true;
	int palette = 0;                     // 0 day, 1 dusk, 2 night
	double fade_sigma_deg = 1.0;         // attitude 1-sigma beyond which world symbols fade
	double grid_ahead_m = 500, grid_cell_x_m = 100, grid_cell_y_m = 25;
	int grid_nx = 3, grid_ny = 10;
	double ring_spacing_m = 150;
	int ring_count = 2;
	double bearing_half_angle_deg = 36;
	int bearing_sections = 8;
	double trajectory_s = 120;
	double beam_m = 32;
	double zoom_below_px = 14;           // targets whose box is smaller get an inset
	double zoom_factor = 4;
	int zoom_max = 3;
	float font_px = 15;
	int safety_lines = 3;                // AIS safety texts shown at once, newest first; then "+k more"
	int safety_chars = 120;              // of one text in the banner; longer ends in "..."
	double safety_depth_m = 7;           // own ship's draft + clearance: a danger shallower is in the alert class
	double danger_label_m = 1852;        // alert dangers nearer than this are named
};

struct FrameInput {
	uint64_t t_ns = 0;
	pose::PoseEstimate pose;             // at t_ns; camera and ship
	double sea_height_m = 0;             // ellipsoidal height of the sea surface here
	OwnShipState own;
	std::vector<OverlayTarget> targets;
	int stale_targets = 0;               // AIS targets not drawn because they are stale
	OverlayRoute route;                  // the planned route; not valid when none is loaded
	// UTC of the frame (ns since 1970) when known (from the last GNSS
	// fix); INT64_MIN when not: the lights' flash phase (docs/OVERLAY.md).
	int64_t t_utc_ns = INT64_MIN;
	OverlayChart chart;                  // the chart in use; not loaded when none is
	std::vector<OverlaySafetyText> safety; // AIS safety texts in force, most recently heard first
	// The chart near own ship inside the camera's field (the pipeline's
	// per-frame query): dangers nearest first, lines cut at the range.
	std::vector<OverlayDanger> dangers;
	std::vector<OverlayChartLine> chart_lines;
};

} // namespace bb::overlay
