// SPDX-License-Identifier: MIT
// Every scenario key, declared once (docs/SIMULATOR.md is generated from
// here). Defaults are the member initialisers of scenario.h: `.def(c.x)`
// reads them from the default-constructed struct being bound.
#include "scenario_bind.h"

#include <cctype>

namespace bb::sim {

using cfg::Binder;

namespace {

constexpr double kMaxRange_m = 200000; // scenario objects within 200 km of the origin

void bindPlace(Binder &b, Place &c)
{
	b.key("east_m", c.east_m).def(c.east_m).range(-kMaxRange_m, kMaxRange_m).unit("m")
		.doc("East of the world origin (give east_m/north_m or lat_deg/lon_deg).");
	b.key("north_m", c.north_m).def(c.north_m).range(-kMaxRange_m, kMaxRange_m).unit("m")
		.doc("North of the world origin.");
	b.key("lat_deg", c.lat_deg).def(c.lat_deg).range(-89, 89).unit("deg").doc("WGS-84 latitude.");
	b.key("lon_deg", c.lon_deg).def(c.lon_deg).range(-180, 180).unit("deg").doc("WGS-84 longitude.");
}

void bindWaypoint(Binder &b, Waypoint &c)
{
	bindPlace(b, c.at);
	b.key("speed_kn", c.speed_kn).required().range(0, 40).unit("kn")
		.doc("Speed through the water on the leg that starts here (the last waypoint's is ignored).");
}

// A target's: up to an aircraft's speed (a ship's 40 kn is checked with its kind).
void bindTargetWaypoint(Binder &b, Waypoint &c)
{
	bindPlace(b, c.at);
	b.key("speed_kn", c.speed_kn).required().range(0, 600).unit("kn")
		.doc("Speed on the leg that starts here (the last waypoint's is ignored): a ship's through the water, "
		     "at most 40 kn; a SAR aircraft's, at most 600 kn.");
}

void bindSinusoid(Binder &b, Sinusoid &c)
{
	b.key("amplitude", c.amplitude).required().range(0, 45).unit("deg or m")
		.doc("Amplitude: degrees for roll, pitch and yaw, metres for heave.");
	b.key("period_s", c.period_s).def(c.period_s).range(1, 120).unit("s").doc("Period.");
	b.key("phase_deg", c.phase_deg).def(c.phase_deg).range(-360, 360).unit("deg").doc("Phase at t = 0.");
}

void bindMotion(Binder &b, ShipMotionSpec &c)
{
	b.list("roll_deg", c.roll_deg, bindSinusoid).maxItems(8).doc("Roll (starboard down positive) as a sum of sinusoids.");
	b.list("pitch_deg", c.pitch_deg, bindSinusoid).maxItems(8).doc("Pitch (bow up positive).");
	b.list("heave_m", c.heave_m, bindSinusoid).maxItems(8).doc("Heave (up positive).");
	b.list("yaw_deg", c.yaw_deg, bindSinusoid).maxItems(8).doc("Yaw oscillation about the course.");
}

void bindOwnShip(Binder &b, OwnShip &c)
{
	b.key("length_m", c.length_m).def(c.length_m).range(5, 500).unit("m").doc("Length overall.");
	b.key("beam_m", c.beam_m).def(c.beam_m).range(1, 80).unit("m").doc("Beam.");
	b.key("draft_m", c.draft_m).def(c.draft_m).range(0.3, 30).unit("m")
		.doc("Draft: the keel (ship frame z = 0) is this far below the waterline.");
	b.list("route", c.route, bindWaypoint).maxItems(1000)
		.doc("Waypoints, at least two; the ship starts at the first, on course to the second. "
		     "Give this or route_file.");
	b.key("route_file", c.route_file).def(c.route_file)
		.doc("An RTZ or GPX route file (relative to the scenario's folder) to sail instead of route: its "
		     "waypoints, at the middle of each leg's planned speed window (docs/SIMULATOR.md).");
	b.key("route_from_id", c.route_from_id).def(c.route_from_id).range(0, 1e15)
		.doc("With route_file: start at the waypoint with this id (RTZ id; GPX: its place from 1); 0: the first.");
	b.key("route_speed_kn", c.route_speed_kn).def(c.route_speed_kn).range(0.5, 40).unit("kn")
		.doc("With route_file: the speed on legs for which the file gives none.");
	b.key("max_rate_of_turn_deg_s", c.max_rate_of_turn_deg_s).def(c.max_rate_of_turn_deg_s).range(0.05, 10)
		.unit("deg/s").doc("Rate of turn in the turns at waypoints.");
	b.key("rot_ramp_s", c.rot_ramp_s).def(c.rot_ramp_s).range(0.5, 60).unit("s")
		.doc("Time to build up (and take off) the rate of turn.");
	b.key("acceleration_m_s2", c.acceleration_m_s2).def(c.acceleration_m_s2).range(0.001, 1).unit("m/s^2")
		.doc("Speed changes between legs happen at this rate.");
	b.section("motion", c.motion, bindMotion).doc("Wave-induced motion.");
}

void bindCamera(Binder &b, CameraSpec &c)
{
	b.key("name", c.name).def(c.name).check(cfg::isIdentifier, cfg::kIdentifierDoc)
		.doc("Camera name: the recording topic is /camera/<name>/frames.");
	b.key("image_size_px", c.image_size_px).def(c.image_size_px).range(16, 8192).unit("px").doc("Width, height.");
	b.key("fps_hz", c.fps_hz).def(c.fps_hz).range(0.1, 120).unit("Hz").doc("Frame rate.");
	b.key("intrinsics_px", c.intrinsics_px).def(c.intrinsics_px).range(-100000, 100000).unit("px")
		.doc("fx, fy, cx, cy (OpenCV pinhole).");
	b.key("distortion", c.distortion).def(c.distortion).range(-10, 10).doc("k1, k2, p1, p2, k3 (OpenCV model).");
	b.key("p_s_sc_m", c.p_s_sc_m).def(c.p_s_sc_m).range(-600, 600).unit("m")
		.doc("Optical centre in the ship frame (forward, left, up from aft perpendicular, centreline, keel).");
	b.key("R_s_c", c.R_s_c).def(c.R_s_c).range(-1, 1).matrix3x3()
		.doc("Camera axes (x right, y down, z forward) in the ship frame; the default looks straight ahead.");
	b.key("jpeg_quality", c.jpeg_quality).def(c.jpeg_quality).range(1, 100).doc("JPEG quality of recorded frames.");
	b.key("exposure_ms", c.exposure_ms).def(c.exposure_ms).range(0.01, 100).unit("ms").doc("Exposure time.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 1000).unit("ms")
		.doc("Start of exposure to the frame's arrival at the driver.");
	b.key("config_error_deg", c.config_error_deg).def(c.config_error_deg).range(-20, 20).unit("deg")
		.doc("The box's configuration has the mounting wrong by this: roll, pitch, yaw about the ship's x "
		     "(forward), y (left) and z (up) axes, applied to R_s_c in the recording's installation "
		     "(bb.config); the simulated camera looks along R_s_c. Tests the on-line mounting estimate.");
}

void bindWindow(Binder &b, TimeWindow &c)
{
	b.key("start_s", c.start_s).required().range(0, 1e6).unit("s").doc("Start, from the scenario start.");
	b.key("duration_s", c.duration_s).required().range(0, 1e6).unit("s").doc("Length.");
}

void bindJump(Binder &b, GnssJump &c)
{
	b.key("start_s", c.start_s).required().range(0, 1e6).unit("s").doc("Start.");
	b.key("duration_s", c.duration_s).required().range(0, 1e6).unit("s").doc("Length.");
	b.key("east_m", c.east_m).def(c.east_m).range(-1e5, 1e5).unit("m").doc("Offset east.");
	b.key("north_m", c.north_m).def(c.north_m).range(-1e5, 1e5).unit("m").doc("Offset north.");
}

void bindDrift(Binder &b, GnssDrift &c)
{
	b.key("start_s", c.start_s).required().range(0, 1e6).unit("s").doc("Start.");
	b.key("duration_s", c.duration_s).required().range(0, 1e6).unit("s").doc("Length; then the offset is gone.");
	b.key("ramp_s", c.ramp_s).def(c.ramp_s).range(0, 1e4).unit("s")
		.doc("Time over which the drift's speed builds up (0: at once).");
	b.key("east_m_s", c.east_m_s).def(c.east_m_s).range(-100, 100).unit("m/s").doc("Drift speed east.");
	b.key("north_m_s", c.north_m_s).def(c.north_m_s).range(-100, 100).unit("m/s").doc("Drift speed north.");
}

void bindImu(Binder &b, ImuSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate the IMU (an ICM-42688-P, raw FIFO bytes).");
	b.key("noise", c.noise).def(c.noise)
		.doc("Error model: set1 / set2 (dissertation parameter sets 1 and 2), icm42688p (datasheet), none.");
	b.key("odr_hz", c.odr_hz).def(c.odr_hz).oneOf({100, 200, 500, 1000}).unit("Hz").doc("Output data rate.");
	b.key("accel_range_g", c.accel_range_g).def(c.accel_range_g).oneOf({2, 4, 8, 16}).unit("g").doc("Full scale.");
	b.key("gyro_range_dps", c.gyro_range_dps).def(c.gyro_range_dps).oneOf({125, 250, 500, 1000, 2000})
		.unit("deg/s").doc("Full scale.");
	b.key("fifo_read_interval_ms", c.fifo_read_interval_ms).def(c.fifo_read_interval_ms).range(1, 60).unit("ms")
		.doc("How often the driver reads the FIFO in a burst (one recorded message per burst).");
	b.key("fifo_read_jitter_ms", c.fifo_read_jitter_ms).def(c.fifo_read_jitter_ms).range(0, 30).unit("ms")
		.doc("Each read comes late by a uniform 0..this, as bridgebox's dithered poll timer does. Reads in "
		     "step with the samples would leave the phase between chip clock and reads unobservable to the "
		     "timestamper (docs/IMU.md); at least one sample period keeps it observable. Capped at 0.9 of "
		     "fifo_read_interval_ms so that reads stay in order.");
	b.key("chip_clock_ppm", c.chip_clock_ppm).def(c.chip_clock_ppm).range(-20000, 20000).unit("ppm")
		.doc("Error of the chip's sample clock against CLOCK_MONOTONIC.");
	b.key("p_s_si_m", c.p_s_si_m).def(c.p_s_si_m).range(-600, 600).unit("m").doc("IMU position in the ship frame.");
	b.key("R_s_imu", c.R_s_imu).def(c.R_s_imu).range(-1, 1).matrix3x3().doc("IMU chip axes in the ship frame.");
	b.list("gaps", c.gaps, bindWindow).maxItems(100).doc("Intervals with no IMU data (fault injection).");
}

void bindGnss(Binder &b, GnssSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate the GNSS receiver.");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 19200, 38400, 57600, 115200}).unit("Bd").doc("Line rate.");
	b.key("rate_hz", c.rate_hz).def(c.rate_hz).range(0.1, 20).unit("Hz").doc("Fix rate.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 2000).unit("ms")
		.doc("Fix time to the first byte of its first sentence.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id.");
	b.key("gst", c.gst).def(c.gst).doc("Send GST (error estimates).");
	b.key("zda", c.zda).def(c.zda).doc("Send ZDA (date and time).");
	b.key("vtg", c.vtg).def(c.vtg).doc("Send VTG (course and speed).");
	b.key("horizontal_sigma_m", c.horizontal_sigma_m).def(c.horizontal_sigma_m).range(0, 1000).unit("m")
		.doc("1-sigma horizontal position error per axis.");
	b.key("vertical_sigma_m", c.vertical_sigma_m).def(c.vertical_sigma_m).range(0, 1000).unit("m").doc("1-sigma.");
	b.key("velocity_sigma_m_s", c.velocity_sigma_m_s).def(c.velocity_sigma_m_s).range(0, 100).unit("m/s")
		.doc("1-sigma velocity error per axis.");
	b.key("correlation_time_s", c.correlation_time_s).def(c.correlation_time_s).range(0, 3600).unit("s")
		.doc("Position errors are Gauss-Markov with this time constant; 0: white.");
	b.key("p_s_sa_m", c.p_s_sa_m).def(c.p_s_sa_m).range(-600, 600).unit("m").doc("Antenna in the ship frame.");
	b.list("outages", c.outages, bindWindow).maxItems(100).doc("Intervals with no fix (sentences with empty fields).");
	b.list("jumps", c.jumps, bindJump).maxItems(100).doc("Intervals of offset positions (fault injection).");
	b.list("drifts", c.drifts, bindDrift).maxItems(100)
		.doc("A spoofer's slow drift: position and velocity walk away together (fault injection).");
}

void bindHeading(Binder &b, HeadingSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate the heading sensor.");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 19200, 38400}).unit("Bd").doc("Line rate.");
	b.key("sentence", c.sentence).def(c.sentence)
		.doc("ths / hdt: true heading (gyro or satellite compass); hdg: magnetic compass.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id.");
	b.key("rate_hz", c.rate_hz).def(c.rate_hz).range(0.1, 50).unit("Hz").doc("Output rate.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 2000).unit("ms").doc("Measurement to first byte.");
	b.key("sigma_deg", c.sigma_deg).def(c.sigma_deg).range(0, 30).unit("deg").doc("1-sigma white error.");
	b.key("deviation_deg", c.deviation_deg).def(c.deviation_deg).range(-30, 30).unit("deg")
		.doc("Compass deviation (hdg), east positive.");
	b.key("variation_deg", c.variation_deg).def(c.variation_deg).range(-90, 90).unit("deg")
		.doc("Magnetic variation (hdg), east positive.");
	b.list("freezes", c.freezes, bindWindow).maxItems(100).doc("Intervals where the output repeats its last value.");
	b.list("outages", c.outages, bindWindow).maxItems(100)
		.doc("Intervals where the heading sensor sends nothing (a dead sensor or line; fault injection).");
	b.key("rot", c.rot).def(c.rot).doc("Send ROT (rate of turn) after each heading, as a gyrocompass does.");
	b.key("rot_sigma_deg_s", c.rot_sigma_deg_s).def(c.rot_sigma_deg_s).range(0, 10).unit("deg/s")
		.doc("1-sigma white error of ROT.");
}

void bindSpeedLog(Binder &b, SpeedLogSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate a speed log (VHW).");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 19200, 38400}).unit("Bd").doc("Line rate.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id.");
	b.key("rate_hz", c.rate_hz).def(c.rate_hz).range(0.1, 20).unit("Hz").doc("Output rate.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 2000).unit("ms").doc("Measurement to first byte.");
	b.key("sigma_kn", c.sigma_kn).def(c.sigma_kn).range(0, 5).unit("kn").doc("1-sigma white error.");
	b.key("scale_error", c.scale_error).def(c.scale_error).range(-0.2, 0.2)
		.doc("Calibration error: the log reads (1 + scale_error) times the true speed.");
	b.key("p_s_sl_m", c.p_s_sl_m).def(c.p_s_sl_m).range(-600, 600).unit("m").doc("Transducer in the ship frame.");
	b.list("outages", c.outages, bindWindow).maxItems(100).doc("Intervals where the log sends nothing.");
	b.key("filter_lateral_sigma_m_s", c.filter_lateral_sigma_m_s).def(c.filter_lateral_sigma_m_s).range(0, 5)
		.unit("m/s").doc("Written into the recorded bridgebox.yaml as fusion.water.lateral_sigma_m_s (0: the filter "
				 "takes no speed across the heading as zero).");
}

void bindMru(Binder &b, MruSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate the ship's motion sensor (MRU, INS).");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 19200, 38400, 115200}).unit("Bd").doc("Line rate.");
	b.key("sentence", c.sentence).def(c.sentence)
		.doc("pashr (roll, pitch, heave, optional heading and sigmas), xdr (PTCH and ROLL transducers) or phtro.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id (XDR).");
	b.key("rate_hz", c.rate_hz).def(c.rate_hz).range(0.5, 100).unit("Hz").doc("Output rate.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 2000).unit("ms").doc("Measurement to first byte.");
	b.key("sigma_deg", c.sigma_deg).def(c.sigma_deg).range(0, 10).unit("deg").doc("White error of roll and pitch.");
	b.key("bias_sigma_deg", c.bias_sigma_deg).def(c.bias_sigma_deg).range(0, 10).unit("deg")
		.doc("1-sigma of the slow error of roll and pitch (first-order Gauss-Markov).");
	b.key("bias_tau_s", c.bias_tau_s).def(c.bias_tau_s).range(0.1, 100000).unit("s").doc("Its correlation time.");
	b.key("heave_sigma_m", c.heave_sigma_m).def(c.heave_sigma_m).range(0, 10).unit("m").doc("White error of heave.");
	b.key("heading", c.heading).def(c.heading).doc("PASHR: send the true heading too.");
	b.key("heading_sigma_deg", c.heading_sigma_deg).def(c.heading_sigma_deg).range(0, 30).unit("deg")
		.doc("White error of that heading.");
	b.key("send_sigmas", c.send_sigmas).def(c.send_sigmas).doc("PASHR: fill the roll, pitch and heading sigma fields.");
	b.list("outages", c.outages, bindWindow).maxItems(100).doc("Intervals where the sensor sends nothing.");
	b.key("filter_sigma_deg", c.filter_sigma_deg).def(c.filter_sigma_deg).range(0, 10).unit("deg")
		.doc("Written into the recorded bridgebox.yaml as the port's attitude_sigma_deg; 0: the root sum square "
		     "of sigma_deg and bias_sigma_deg.");
}

void bindWater(Binder &b, WaterSpec &c)
{
	b.key("current_set_deg", c.current_set_deg).def(c.current_set_deg).range(0, 360).unit("deg")
		.doc("Direction the current flows towards, true.");
	b.key("current_drift_kn", c.current_drift_kn).def(c.current_drift_kn).range(0, 10).unit("kn")
		.doc("Speed of the current; the ship keeps its track over ground and crabs.");
	b.key("leeway_deg", c.leeway_deg).def(c.leeway_deg).range(-15, 15).unit("deg")
		.doc("Track through the water minus heading (the hull slipping to starboard: positive).");
}

void bindAis(Binder &b, AisSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate the AIS transponder's VDM output.");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 38400}).unit("Bd").doc("Line rate.");
	b.key("own_mmsi", c.own_mmsi).def(c.own_mmsi).range(0, 999999999).doc("Own ship MMSI for VDO; 0: none.");
}

void bindSafetyText(Binder &b, SafetyTextSpec &c)
{
	b.key("t_s", c.t_s).required().range(0, 1e6).unit("s").doc("Scenario time of the broadcast.");
	b.key("text", c.text).required()
		.check([](const std::string &s) { return !s.empty() && s.size() <= 161; }, "1 to 161 characters")
		.doc("The text (6-bit ASCII: upper case, digits, punctuation; others are sent as '?').");
}

void bindTarget(Binder &b, Target &c)
{
	b.key("name", c.name).required().check(cfg::isNonEmpty, "a non-empty name").doc("Ship name (AIS).");
	b.key("kind", c.kind).def(c.kind)
		.doc("ship, or sar_aircraft: a search and rescue aircraft flying its route at altitude_m, reporting "
		     "AIS type 9 every 10 s (no static data, not rendered in the camera frames).");
	b.key("ais", c.ais).def(c.ais).doc("Ships: false for a boat without AIS (seen by the camera and the radar only).");
	b.key("mmsi", c.mmsi).def(c.mmsi).range(0, 999999999)
		.doc("MMSI (100000000..999999999; a SAR aircraft's is 111MIDxxx); 0 only with ais: false.");
	b.key("class", c.ais_class).def(c.ais_class).doc("AIS class A (types 1-3, 5) or B (18, 24).");
	b.key("callsign", c.callsign).def(c.callsign).doc("Call sign.");
	b.key("ship_type", c.ship_type).def(c.ship_type).range(0, 99).doc("AIS ship and cargo type.");
	b.key("length_m", c.length_m).def(c.length_m).range(3, 500).unit("m").doc("Length.");
	b.key("beam_m", c.beam_m).def(c.beam_m).range(1, 80).unit("m").doc("Beam.");
	b.list("route", c.route, bindTargetWaypoint).required().maxItems(1000).doc("Waypoints, at least two.");
	b.key("max_rate_of_turn_deg_s", c.max_rate_of_turn_deg_s).def(c.max_rate_of_turn_deg_s).range(0.05, 10)
		.unit("deg/s").doc("Rate of turn at waypoints.");
	b.key("altitude_m", c.altitude_m).def(c.altitude_m).range(0, 4094).unit("m")
		.doc("SAR aircraft: height above the sea (AIS type 9 altitude).");
	b.list("safety_texts", c.safety_texts, bindSafetyText).maxItems(20)
		.doc("AIS safety related broadcasts (type 14) the target sends, each once at its t_s.");
}

void bindRadarTrack(Binder &b, RadarTrack &c)
{
	b.key("target", c.target).required().check(cfg::isNonEmpty, "a target's name").doc("Name of a target.");
}

void bindRadar(Binder &b, RadarSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate a radar's ARPA output (TTM).");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 38400}).unit("Bd").doc("Line rate.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id.");
	b.key("interval_s", c.interval_s).def(c.interval_s).range(0.5, 30).unit("s")
		.doc("One antenna turn: a TTM per tracked target each turn.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 5000).unit("ms")
		.doc("Measurement to first byte (also the recorded port's latency_ms).");
	b.key("range_sigma_m", c.range_sigma_m).def(c.range_sigma_m).range(0, 1000).unit("m").doc("1-sigma white range error.");
	b.key("bearing_sigma_deg", c.bearing_sigma_deg).def(c.bearing_sigma_deg).range(0, 10).unit("deg")
		.doc("1-sigma white bearing error.");
	b.key("tll", c.tll).def(c.tll).doc("Also send TLL (the target's position, from the noisy range and bearing).");
	b.list("tracks", c.tracks, bindRadarTrack).maxItems(999)
		.doc("The targets the radar tracks (ships, with or without AIS); the TTM target number is the place "
		     "in this list, from 1.");
}

bool isNmeaId(const std::string &s)
{
	if (s.empty() || s.size() > 24)
		return false;
	for (char ch : s)
		if (!std::isalnum((unsigned char)ch) && ch != '_' && ch != '-')
			return false;
	return true;
}

void bindEcdis(Binder &b, EcdisSpec &c)
{
	b.key("enabled", c.enabled).def(c.enabled).doc("Simulate an ECDIS sending own ship's route (WPL, RTE) and leg (RMB).");
	b.key("port", c.port).def(c.port).check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Serial port name.");
	b.key("baud", c.baud_bd).def(c.baud_bd).oneOf({4800, 9600, 38400}).unit("Bd").doc("Line rate.");
	b.key("talker", c.talker).def(c.talker).check(isTalker, "two upper-case letters").doc("Talker id.");
	b.key("route_interval_s", c.route_interval_s).def(c.route_interval_s).range(1, 600).unit("s")
		.doc("The whole route (every WPL, then the RTE group) this often, from t = 0.");
	b.key("rmb_interval_s", c.rmb_interval_s).def(c.rmb_interval_s).range(0.1, 60).unit("s")
		.doc("The leg steered (RMB) this often.");
	b.key("latency_ms", c.latency_ms).def(c.latency_ms).range(0, 5000).unit("ms")
		.doc("Measurement to first byte (also the recorded port's latency_ms).");
	b.key("route_id", c.route_id).def(c.route_id).check(isNmeaId, "1 to 24 letters, digits, '_' or '-'")
		.doc("The RTE route id; waypoints are sent as WP<n>, n from 1 along own_ship's route.");
}

void bindAid(Binder &b, AidSpec &c)
{
	b.key("name", c.name).required().check(cfg::isNonEmpty, "a non-empty name").doc("Name (chart, AIS).");
	b.key("mmsi", c.mmsi).def(c.mmsi).range(0, 999999999).doc("AIS AtoN MMSI (type 21); 0: no AIS.");
	bindPlace(b, c.at);
	b.key("category", c.category).def(c.category).doc("IALA category: colour, shape and topmark follow from it.");
	b.key("region", c.region).def(c.region).doc("IALA region of the lateral marks.");
	b.key("shape", c.shape).def(c.shape).check(isAidShapeOrEmpty, "can, cone, sphere, pillar, spar or empty")
		.doc("Body shape; empty: the category's usual shape.");
	b.key("height_m", c.height_m).def(c.height_m).range(0.3, 30).unit("m").doc("Body height above the waterline.");
	b.key("diameter_m", c.diameter_m).def(c.diameter_m).range(0.1, 10).unit("m").doc("Body diameter.");
	b.key("virtual", c.virtual_aid).def(c.virtual_aid).doc("A virtual AIS aid: reported, not drawn.");
	b.key("off_position", c.off_position).def(c.off_position)
		.doc("AIS aids: type 21 reports with the off-position flag set (the aid is drawn where it is).");
	b.key("light", c.light_character).def(c.light_character)
		.doc("Light character, e.g. 'Fl(2) R 6s', 'Q G', 'Iso W 4s', 'F Y'; empty: unlit.");
	b.key("aid_type", c.aid_type).def(c.aid_type).range(0, 31).doc("AIS aid type code; 0: from the category.");
}

void bindShorePoint(Binder &b, ShorePoint &c)
{
	bindPlace(b, c.at);
}

void bindShore(Binder &b, ShoreSpec &c)
{
	b.list("points", c.points, bindShorePoint).required().maxItems(10000).doc("The waterline, two points or more.");
	b.key("height_m", c.height_m).def(c.height_m).range(0.5, 500).unit("m").doc("Height of the land.");
}

void bindChartedAis(Binder &b, ChartedAis &c)
{
	b.key("name", c.name).required().check(cfg::isNonEmpty, "a non-empty name").doc("The aid's name in the chart (OBJNAM).");
	b.key("mmsi", c.mmsi).required().range(100000000, 999999999).doc("Its AIS AtoN MMSI: it also sends type 21.");
}

void bindChart(Binder &b, ChartSpec &c)
{
	b.key("path", c.path).def(c.path)
		.doc("An S-57 ENC base cell (.000; the updates beside it are applied), relative to the scenario's "
		     "folder: its buoys and beacons become aids, its COALNE and SLCONS lines shores. \"\": none.");
	b.key("radius_m", c.radius_m).def(c.radius_m).range(100, 50000).unit("m")
		.doc("Only the chart's objects within this distance of the origin are simulated.");
	b.key("region", c.region).def(c.region).doc("IALA region of the lateral marks when the cell has no M_NSYS.");
	b.key("land_height_m", c.land_height_m).def(c.land_height_m).range(0.5, 500).unit("m")
		.doc("Height of the coastline where the chart gives none.");
	b.key("aids", c.aids).def(c.aids).doc("Take the chart's buoys and beacons.");
	b.key("shores", c.shores).def(c.shores).doc("Take the chart's coastline and shoreline constructions.");
	b.list("ais", c.ais, bindChartedAis).maxItems(200).doc("Chart aids that also report on AIS (type 21).");
}

void bindVisual(Binder &b, VisualSpec &c)
{
	b.key("condition", c.condition).def(c.condition).doc("clear, haze (fog), low_sun (glitter), night (lights only).");
	b.key("visibility_m", c.visibility_m).def(c.visibility_m).range(50, 100000).unit("m")
		.doc("Meteorological visibility: contrast falls to 2 % at this range.");
	b.key("wave_height_m", c.wave_height_m).def(c.wave_height_m).range(0, 10).unit("m").doc("Significant wave height.");
	b.key("wave_direction_deg", c.wave_direction_deg).def(c.wave_direction_deg).range(0, 360).unit("deg")
		.doc("Direction the waves travel towards, from north.");
	b.key("sun_elevation_deg", c.sun_elevation_deg).def(c.sun_elevation_deg).range(-90, 90).unit("deg").doc("Sun elevation.");
	b.key("sun_azimuth_deg", c.sun_azimuth_deg).def(c.sun_azimuth_deg).range(0, 360).unit("deg").doc("Sun azimuth from north.");
}

} // namespace

bool isAidShapeOrEmpty(const std::string &s)
{
	if (s.empty())
		return true;
	for (const auto &e : EnumTraits<AidShape>::kEntries)
		if (s == e.name)
			return true;
	return false;
}

void bindScenario(Binder &b, Scenario &c)
{
	b.key("version", c.version).required().oneOf({1}).doc("Scenario format version: 1.");
	b.key("name", c.name).required().check(cfg::isIdentifier, cfg::kIdentifierDoc).doc("Scenario name.");
	b.key("seed", c.seed).def(c.seed).range(0, 4294967295.0).doc("Random seed: same seed and file, same bytes.");
	b.key("duration_s", c.duration_s).required().range(0.1, 86400).unit("s").doc("Simulated time.");
	b.key("start_utc", c.start_utc).def(c.start_utc).check(isUtcTime, "YYYY-MM-DDTHH:MM:SSZ")
		.doc("UTC at the start (GNSS time, ZDA/RMC dates).");
	b.key("origin", c.origin).required().range(-180, 180)
		.doc("World origin: latitude (deg), longitude (deg), height (m) of the ENU world frame.");
	b.section("own_ship", c.own_ship, bindOwnShip).required().doc("The ship carrying the bridge box.");
	b.list("cameras", c.cameras, bindCamera).maxItems(8).doc("Cameras; two for a stereo pair.");
	b.section("imu", c.imu, bindImu).doc("The IMU.");
	b.section("gnss", c.gnss, bindGnss).doc("The GNSS receiver (NMEA 0183).");
	b.section("heading", c.heading, bindHeading).doc("The heading sensor (NMEA 0183).");
	b.section("speed_log", c.speed_log, bindSpeedLog).doc("The speed log (NMEA 0183 VHW).");
	b.section("mru", c.mru, bindMru).doc("The ship's motion sensor (NMEA 0183 PASHR, XDR or PHTRO).");
	b.section("water", c.water, bindWater).doc("Current and leeway.");
	b.section("ais", c.ais, bindAis).doc("The AIS transponder (AIVDM).");
	b.section("radar", c.radar, bindRadar).doc("The radar's tracked targets (NMEA 0183 TTM, ARPA).");
	b.section("ecdis", c.ecdis, bindEcdis).doc("An ECDIS sending own ship's route (NMEA 0183 WPL, RTE, RMB).");
	b.list("targets", c.targets, bindTarget).maxItems(200).doc("Other ships (with or without AIS) and SAR aircraft.");
	b.list("aids", c.aids, bindAid).maxItems(2000).doc("Buoys and beacons.");
	b.list("shores", c.shores, bindShore).maxItems(100).doc("Shorelines.");
	b.section("chart", c.chart, bindChart).doc("An ENC cell the aids and shores are taken from (besides aids and shores).");
	b.section("visual", c.visual, bindVisual).doc("Light, weather and sea.");
}

} // namespace bb::sim
