// SPDX-License-Identifier: MIT
#include <bb/pipeline/pipeline.h>
#include <bb/pipeline/chart_view.h>

#include "pipeline_internal.h"

#include <bb/capture/frame_codec.h>
#include <bb/chart/chart_index.h>
#include <bb/chart/chart_quality.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion_params.h>
#include <bb/nav/safety_messages.h>
#include <bb/nav/target_table.h>
#include <bb/route/ecdis_route.h>
#include <bb/route/route_tracker.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>

namespace bb::pipeline {

namespace {

constexpr double kSarDefaultAltitude_m = 150.0;
// The chart's quality area is looked up again when own ship has moved this
// far: M_QUAL areas are hundreds of metres across, a lookup tests every
// area's box (46 in US5WA22M) and the rings of a few.
constexpr double kChartLookup_m = 20.0;
// The chart near own ship (chartViewInput) is asked again when she has
// moved this far or the camera turned this much since the last query: at
// 10 kn once every 5 s, so that the query (0.3-0.6 ms on a dense harbour
// cell) is not paid every frame.
constexpr double kChartViewMove_m = 25.0;
constexpr double kChartViewTurn_deg = 3.0;

} // namespace

overlay::TargetRole roleOf(const nav::Target &t)
{
	if (t.kind == nav::TargetKind::kShip)
		return overlay::TargetRole::kShip;
	if (t.kind == nav::TargetKind::kAircraft)
		return overlay::TargetRole::kAircraft;
	if (t.kind == nav::TargetKind::kRadar)
		return overlay::TargetRole::kShip; // a ship the radar sees; the circle says radar
	if (!t.aid_type)
		return overlay::TargetRole::kOther;
	// Lateral marks: port-hand is red in IALA region A, green in region B
	// (the Americas, Japan, Korea, the Philippines); starboard the other.
	const bool region_b = t.region && *t.region == IalaRegion::kB;
	const overlay::TargetRole port = region_b ? overlay::TargetRole::kGreen : overlay::TargetRole::kRed;
	const overlay::TargetRole starboard = region_b ? overlay::TargetRole::kRed : overlay::TargetRole::kGreen;
	switch (*t.aid_type) {
	case AidType::kLateralPort:
	case AidType::kPreferredChannelPort:
		return port;
	case AidType::kLateralStarboard:
	case AidType::kPreferredChannelStarboard:
		return starboard;
	case AidType::kCardinalN:
	case AidType::kCardinalE:
	case AidType::kCardinalS:
	case AidType::kCardinalW:
		return overlay::TargetRole::kCardinal;
	case AidType::kIsolatedDanger:
		return overlay::TargetRole::kIsolatedDanger;
	case AidType::kSafeWater:
		return overlay::TargetRole::kSafeWater;
	case AidType::kLight:
		return overlay::TargetRole::kOther; // the flare, not the box, has the light's colour
	default:
		return overlay::TargetRole::kSpecial;
	}
}

namespace {

std::string typeOf(const nav::Target &t)
{
	if (t.kind == nav::TargetKind::kAircraft)
		return "SAR aircraft";
	if (t.kind == nav::TargetKind::kRadar)
		return "radar target";
	if (t.kind == nav::TargetKind::kShip) {
		const int s = t.ship_type / 10;
		return s == 3 ? "fishing/towing" : s == 4 ? "HSC" : s == 5 ? "pilot/tug/SAR" : s == 6 ? "passenger"
		       : s == 7 ? "cargo" : s == 8 ? "tanker" : "";
	}
	if (!t.aid_type)
		return t.virtual_aid ? "virtual aid" : "aid";
	switch (*t.aid_type) {
	case AidType::kLateralPort:
		return "port lateral";
	case AidType::kLateralStarboard:
		return "starboard lateral";
	case AidType::kPreferredChannelPort:
		return "preferred channel, port mark";
	case AidType::kPreferredChannelStarboard:
		return "preferred channel, starboard mark";
	case AidType::kCardinalN:
		return "north cardinal";
	case AidType::kCardinalE:
		return "east cardinal";
	case AidType::kCardinalS:
		return "south cardinal";
	case AidType::kCardinalW:
		return "west cardinal";
	case AidType::kIsolatedDanger:
		return "isolated danger";
	case AidType::kSafeWater:
		return "safe water";
	case AidType::kSpecial:
		return "special mark";
	case AidType::kEmergencyWreck:
		return "wreck marking";
	case AidType::kLight:
		return "light";
	}
	return "aid";
}

const char *fixName(uint8_t q)
{
	switch (q) {
	case BB_GNSS_FIX:
		return "GNSS fix";
	case BB_GNSS_DGNSS:
		return "DGNSS";
	case BB_GNSS_RTK_FIXED:
		return "RTK fixed";
	case BB_GNSS_RTK_FLOAT:
		return "RTK float";
	case BB_GNSS_DEAD_RECKONING:
		return "GNSS DR";
	default:
		return "no fix";
	}
}

// %a: hexadecimal floating point, every bit of the double, so that two pose
// streams compare equal only when they are.
void logPose(std::ostream &o, uint64_t t_ns, const fusion::PoseEstimate &p)
{
	char b[640];
	std::snprintf(b, sizeof b,
		      "%llu %d %d p_e_es %a %a %a att %a %a %a sig_att %a %a %a sig_pos %a %a %a R_e_c %a %a %a %a %a %a "
		      "%a %a %a\n",
		      (unsigned long long)t_ns, p.valid ? 1 : 0, (int)p.mode, p.p_e_es_m.x(), p.p_e_es_m.y(),
		      p.p_e_es_m.z(), p.roll_deg, p.pitch_deg, p.heading_deg, p.sigma_att_ned_deg.x(),
		      p.sigma_att_ned_deg.y(), p.sigma_att_ned_deg.z(), p.sigma_pos_ned_m.x(), p.sigma_pos_ned_m.y(),
		      p.sigma_pos_ned_m.z(), p.R_e_c(0, 0), p.R_e_c(0, 1), p.R_e_c(0, 2), p.R_e_c(1, 0), p.R_e_c(1, 1),
		      p.R_e_c(1, 2), p.R_e_c(2, 0), p.R_e_c(2, 1), p.R_e_c(2, 2));
	o << b;
}

std::vector<overlay::OverlayGeoPoint> geoLine(const route::Polyline &l)
{
	std::vector<overlay::OverlayGeoPoint> out;
	out.reserve(l.points.size());
	for (const route::GeoPoint &p : l.points)
		out.push_back({p.lat_deg, p.lon_deg});
	return out;
}

std::string waypointName(const route::Waypoint &w)
{
	return w.name.empty() ? "WP" + std::to_string(w.id) : w.name;
}

} // namespace

overlay::OverlaySettings overlaySettingsFromConfig(const Config &c)
{
	const OverlaysConfig &o = c.overlays;
	overlay::OverlaySettings s;
	s.highlight = o.highlight;
	s.zoom = o.zoom;
	s.grid = o.grid;
	s.range_rings = o.range_rings;
	s.trajectory = o.trajectory;
	s.horizon = o.horizon;
	s.heading_tape = o.heading_tape;
	s.state_panel = o.state_panel;
	s.palette = (int)o.palette;
	s.fade_sigma_deg = o.attitude_sigma_fade_deg;
	s.grid_ahead_m = o.grid_ahead_m;
	s.grid_cell_x_m = o.grid_cell_m[0];
	s.grid_cell_y_m = o.grid_cell_m[1];
	s.grid_nx = o.grid_n[0];
	s.grid_ny = o.grid_n[1];
	s.ring_spacing_m = o.range_ring_spacing_m;
	s.ring_count = o.range_ring_count;
	s.bearing_half_angle_deg = o.bearing_half_angle_deg;
	s.bearing_sections = o.bearing_sections;
	s.trajectory_s = o.trajectory_duration_s;
	s.beam_m = c.installation.ship.beam_m;
	s.zoom_below_px = o.zoom_below_px;
	s.zoom_factor = o.zoom_factor;
	s.zoom_max = o.zoom_max;
	s.font_px = (float)o.font_px;
	s.safety_lines = o.safety_text_lines;
	s.safety_depth_m = c.installation.ship.draft_m + o.danger_clearance_m;
	return s;
}

CameraModel cameraModelFromConfig(const Config &c)
{
	const CameraInstallation &k = c.installation.camera;
	return CameraModel(k.image_size_px[0], k.image_size_px[1], k.intrinsics_px[0], k.intrinsics_px[1],
			   k.intrinsics_px[2], k.intrinsics_px[3], k.distortion);
}

Pipeline::Pipeline(const Config &cfg, std::unique_ptr<FrameRenderer> renderer)
	: cfg_(cfg), renderer_(std::move(renderer)), inputs_(cfg)
{
	fusion_ = std::make_unique<fusion::Fusion>(fusion::fusionParamsFromConfig(cfg_));
	nav_ = std::make_unique<nav::TargetTable>();
	ecdis_ = std::make_unique<route::EcdisRoute>();
	nav::NavDisplayParams np;
	np.ais_max_range_m = cfg_.overlays.ais_max_range_m;
	np.cpa_caution_m = cfg_.overlays.cpa_caution_m;
	np.tcpa_caution_s = cfg_.overlays.tcpa_caution_s;
	nav_->init(cfg_.charted_aids, np);
	safety_ = std::make_unique<nav::SafetyMessageList>();
	nav::SafetyListParams sp;
	sp.expiry_s = cfg_.overlays.safety_text_expiry_s;
	safety_->init(sp);
	FrameRenderer *r = renderer_.get();
	cam_ = cameraModelFromConfig(cfg_);
	composer_ = std::make_unique<overlay::Composer>(
		cam_, overlaySettingsFromConfig(cfg_),
		[r](const std::string &s, float px, bool bold) { return r ? r->measure(s, px, bold) : overlay::Vec2{}; });

	input_sinks_.nmea.gnss = [this](const bb_gnss_fix &f) {
		st_.gnss_fixes++;
		last_fix_ = f;
		have_fix_ = true;
		fusion_->addGnss(f);
	};
	input_sinks_.nmea.heading = [this](const bb_heading &h) {
		st_.headings++;
		fusion_->addHeading(h);
	};
	input_sinks_.nmea.water = [this](const bb_water_speed &w) {
		st_.water_speeds++;
		fusion_->addWaterSpeed(w);
	};
	input_sinks_.nmea.rot = [this](const bb_rate_of_turn &r) {
		st_.rates_of_turn++;
		fusion_->addRateOfTurn(r);
	};
	input_sinks_.nmea.attitude = [this](const bb_attitude &a) {
		st_.attitudes++;
		fusion_->addAttitude(a);
	};
	input_sinks_.nmea.ais = [this](const bb_ais_report &a) {
		st_.ais_reports++;
		nav_->addAis(a);
	};
	input_sinks_.nmea.ais_text = [this](const ingest::AisSafetyText &m) {
		safety_->add(m.mmsi, m.msg_type, m.dest_mmsi, m.own_mmsi, m.text, m.t_meas_ns);
	};
	// A radar reports once an antenna turn; own ship from the last frame
	// (at most a frame interval old: centimetres at sea speeds) places it.
	input_sinks_.nmea.radar = [this](const bb_radar_target &r) {
		nav_->addRadar(r, {radar_own_lat_deg_, radar_own_lon_deg_, radar_own_heading_deg_});
	};
	input_sinks_.nmea.route = [this](const bb_nmea_message &m, uint64_t t_ns) { ecdisSentence(m, t_ns); };
	input_sinks_.imu = [this](const bb_imu_sample *s, int n) {
		for (int i = 0; i < n; i++)
			fusion_->addImu(s[i]);
		st_.imu_samples += (uint64_t)n;
	};
	decoder_ = new capture::FrameDecoder();
}

Pipeline::~Pipeline()
{
	delete static_cast<capture::FrameDecoder *>(decoder_);
}

int Pipeline::input(const ingest::RawInput &in)
{
	switch (in.kind) {
	case ingest::InputKind::kSerial:
	case ingest::InputKind::kUdp:
		inputs_.feed(in, input_sinks_);
		// What arrived may complete a delayed measurement's wait.
		fusion_->advanceTo(in.t_ns);
		return 0;
	case ingest::InputKind::kImu:
		inputs_.feed(in, input_sinks_);
		return 0;
	case ingest::InputKind::kTick:
		fusion_->advanceTo(in.t_ns);
		return 0;
	case ingest::InputKind::kBlankFrame:
		// The frame clock of a box without a camera is also its tick.
		fusion_->advanceTo(in.t_ns);
		return blankFrame(in.t_ns);
	case ingest::InputKind::kFrame: {
		capture::Frame f{};
		if (capture::frameFromMessage(in.data, in.len, &f) < 0) {
			st_.frames_in++;
			st_.frames_undecodable++;
			return 0;
		}
		f.frame.hdr.t_rx_ns = in.t_publish_ns;
		return frame(f);
	}
	}
	return 0;
}

void Pipeline::flush()
{
	inputs_.flush(input_sinks_);
}

void Pipeline::setPalette(int palette)
{
	composer_->setPalette(palette);
}

void Pipeline::setRoute(const route::Route &r)
{
	route_from_file_ = true;
	followRoute(r);
}

void Pipeline::ecdisSentence(const bb_nmea_message &m, uint64_t t_ns)
{
	switch (m.type) {
	case BB_NMEA_WPL:
		ecdis_->addWaypoint(m.wpl.id, m.wpl.lat_deg, m.wpl.lon_deg);
		return;
	case BB_NMEA_RTE: {
		const bb_nmea_rte &r = m.rte;
		std::vector<std::string> ids(r.waypoint, r.waypoint + std::min<int>(r.nwaypoints, BB_NMEA_RTE_MAX));
		// Only a completed group can give a new route (a WPL alone cannot:
		// take() tries a group once, then waits for its next repetition).
		route::Route route;
		if (ecdis_->addRouteSentence(r.total, r.number, r.mode == 'w', r.route_id, ids) == 1 &&
		    !route_from_file_ && ecdis_->take(&route))
			followRoute(route);
		return;
	}
	case BB_NMEA_RMB:
		if (m.rmb.valid && std::isfinite(m.rmb.xte_m))
			// RMB's steer is the direction to steer: 'L' when the ship is
			// to starboard of the track (RouteStatus: > 0 to starboard).
			ecdis_->steering(m.rmb.dest_id, m.rmb.steer == 'L' ? m.rmb.xte_m : -m.rmb.xte_m, t_ns);
		return;
	default:
		return;
	}
}

void Pipeline::followRoute(const route::Route &r)
{
	route_ = std::make_unique<route::RouteTracker>(r);
	const route::RouteGeometry &g = route_->geometry();
	leg_track_.clear();
	leg_port_.clear();
	leg_starboard_.clear();
	for (size_t i = 0; i < g.legCount(); i++) {
		leg_track_.push_back(geoLine(g.trackLine(i)));
		leg_port_.push_back(geoLine(g.portLimitLine(i)));
		leg_starboard_.push_back(geoLine(g.starboardLimitLine(i)));
	}
}

void Pipeline::routeInput(overlay::FrameInput *in)
{
	// Updated at each frame, from the frame's own fused position and COG:
	// the cross-track error printed is that of the picture it is printed
	// on, and the tracker is pure and cheap (a few geodesic solves). At
	// the GNSS rate the panel would lag the picture by up to 200 ms.
	const route::RouteStatus &st = route_->update(in->own.lat_deg, in->own.lon_deg, in->own.cog_deg, in->t_ns);
	if (!st.valid)
		return;
	const route::Route &rt = route_->route();
	overlay::OverlayRoute &o = in->route;
	o.valid = true;
	o.name = rt.name;
	o.arrived = st.arrived;
	const size_t leg = st.active_leg;
	for (size_t i = leg; i < leg_track_.size(); i++)
		o.track.push_back(leg_track_[i]);
	for (size_t i = leg; i < std::min(leg + 2, leg_track_.size()); i++)
		for (const auto *side : {&leg_port_[i], &leg_starboard_[i]})
			if (side->size() >= 2)
				o.limits.push_back(*side);
	for (size_t w : st.next_wps)
		o.next_wps.push_back({waypointName(rt.waypoints[w]), rt.waypoints[w].lat_deg, rt.waypoints[w].lon_deg});
	const route::Turn &turn = route_->geometry().turns()[st.to_wp];
	if (!st.arrived && st.to_wp + 1 < rt.waypoints.size() && turn.wheel_over_distance_m > 0) {
		const route::LegPath &lp = route_->geometry().leg(leg);
		o.has_wheel_over = true;
		o.wheel_over = {turn.wheel_over.lat_deg, turn.wheel_over.lon_deg};
		o.wheel_over_course_deg = lp.courseAt_deg(std::max(0.0, lp.length_m() - turn.wheel_over_distance_m));
		o.to_wheel_over_m = st.to_wheel_over_m;
	}
	o.xte_m = st.xte_m;
	o.xtd_limit_m = st.xtd_limit_m;
	o.outside_corridor = st.outside_corridor;
	o.distance_to_wp_m = st.distance_to_wp_m;
	o.bearing_to_wp_deg = st.bearing_to_wp_deg;
}

// The index holds references into the set: declared after it, destroyed first.
struct Pipeline::ChartView {
	chart::ChartSet set;
	chart::ChartIndex index;
	CameraModel cam;
	std::vector<chart::Hit> hits;
	// The last query's answer, kept while own ship is within
	// kChartViewMove_m of where it was asked and the camera within
	// kChartViewTurn_deg of its bearing then (the query reaches that much
	// further and wider).
	bool asked = false;
	double lat_deg = 0, lon_deg = 0, centre_deg = 0;
	std::vector<overlay::OverlayDanger> dangers;
	std::vector<overlay::OverlayChartLine> lines;
	ChartView(const chart::ChartSet &s, const CameraModel &c) : set(s), cam(c) {}
};

void Pipeline::setCharts(const chart::ChartSet &set)
{
	chart_view_ = std::make_unique<ChartView>(set, cam_);
	if (chart_view_->index.build(chart_view_->set) < 0)
		chart_view_.reset();
	chart_quality_ = std::make_unique<chart::ChartQuality>();
	chart_quality_->build(set);
	chart_ = {};
	chart_lat_deg_ = chart_lon_deg_ = NAN;
}

void Pipeline::chartInput(overlay::FrameInput *in)
{
	const std::vector<chart::CellMetadata> &cells = chart_quality_->cells();
	if (cells.empty())
		return;
	const bool located = in->own.valid;
	const double moved_m = std::hypot(
		(in->own.lat_deg - chart_lat_deg_) * 111320.0,
		(in->own.lon_deg - chart_lon_deg_) * 111320.0 * std::cos(deg2rad(in->own.lat_deg)));
	if (!chart_.loaded || located != chart_.located || (located && !(moved_m < kChartLookup_m))) {
		const chart::QualityHit hit = located ? chart_quality_->at(in->own.lat_deg, in->own.lon_deg)
						      : chart::QualityHit{};
		const chart::CellMetadata &m = cells[hit.cell >= 0 ? hit.cell : 0];
		chart_.loaded = true;
		chart_.located = located;
		chart_.covered = hit.cell >= 0;
		chart_.cell = chart::cellName(m);
		chart_.edition = m.edition;
		chart_.update = m.update;
		chart_.issue_date = chart::isoDate(m.issue_date);
		chart_.zoc = chart::catzocText(hit.catzoc);
		chart_lat_deg_ = in->own.lat_deg;
		chart_lon_deg_ = in->own.lon_deg;
	}
	in->chart = chart_;
}

void Pipeline::chartViewInput(overlay::FrameInput *in)
{
	const double range_m = cfg_.overlays.chart_range_m;
	if (!(range_m > 0))
		return;
	ChartView &v = *chart_view_;
	const chart::Sector sector = cameraSector(in->pose, v.cam);
	const double moved_m = std::hypot((in->own.lat_deg - v.lat_deg) * 111320.0,
					  (in->own.lon_deg - v.lon_deg) * 111320.0 * std::cos(deg2rad(in->own.lat_deg)));
	const double turned_deg = std::fabs(rad2deg(wrapPi(deg2rad(sector.centre_deg - v.centre_deg))));
	if (!v.asked || !(moved_m < kChartViewMove_m) || !(turned_deg < kChartViewTurn_deg)) {
		// An absurd position leaves both lists empty (the query's -EINVAL).
		const chart::Sector wider{sector.centre_deg, sector.half_width_deg + kChartViewTurn_deg};
		chartView(v.set, v.index, {in->own.lat_deg, in->own.lon_deg}, range_m + kChartViewMove_m, wider, false,
			  &v.hits, &v.dangers, &v.lines);
		v.asked = true;
		v.lat_deg = in->own.lat_deg;
		v.lon_deg = in->own.lon_deg;
		v.centre_deg = sector.centre_deg;
	}
	in->dangers = v.dangers;
	in->chart_lines = v.lines;
}

overlay::FrameInput Pipeline::frameInput(uint64_t t_ns)
{
	overlay::FrameInput in;
	in.t_ns = t_ns;
	in.pose = fusion_->poseAt(t_ns);
	const fusion::PoseEstimate &p = in.pose;
	nav::OwnShip own;
	if (p.valid) {
		// The sea surface: the ship's waterline at midship.
		const ShipConfig &ship = cfg_.installation.ship;
		const Geodetic g = pose::seaSurfacePoint(p, Eigen::Vector3d(ship.length_m / 2, 0, ship.draft_m));
		in.sea_height_m = g.h_m;
		const Eigen::Vector3d v_n = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose() * p.v_e_es_m_s;
		in.own.valid = true;
		in.own.lat_deg = g.lat_deg;
		in.own.lon_deg = g.lon_deg;
		in.own.heading_deg = p.heading_deg;
		in.own.sog_m_s = std::hypot(v_n.x(), v_n.y());
		in.own.cog_deg = in.own.sog_m_s > 0.2 ? rad2deg(wrapTwoPi(std::atan2(v_n.y(), v_n.x()))) : NAN;
		// Rate of turn from the headings of successive frames, smoothed.
		if (std::isfinite(last_heading_deg_) && t_ns > last_heading_t_ns_) {
			const double dt = (double)(t_ns - last_heading_t_ns_) * 1e-9;
			const double r = rad2deg(wrapPi(deg2rad(p.heading_deg - last_heading_deg_))) / dt;
			if (dt < 2)
				rot_deg_s_ += std::min(1.0, dt / 2.0) * (r - rot_deg_s_);
		}
		last_heading_deg_ = p.heading_deg;
		last_heading_t_ns_ = t_ns;
		radar_own_lat_deg_ = g.lat_deg;
		radar_own_lon_deg_ = g.lon_deg;
		radar_own_heading_deg_ = p.heading_deg;
		in.own.rot_deg_s = rot_deg_s_;
		// Position, SOG and COG are dead-reckoned when the filter has no
		// fix it trusts, whatever the receiver last said: the panel says
		// so (with the position sigma it prints beside it).
		constexpr uint32_t kGnssDoubt = pose::kReasonNoGnss | pose::kReasonGnssLate |
						pose::kReasonGnssRejected | pose::kReasonGnssFrozen | pose::kReasonGnssSuspect;
		if (p.reasons & kGnssDoubt)
			in.own.fix = "DR: " + pose::reasonsText(p.reasons & kGnssDoubt);
		else
			in.own.fix = have_fix_ ? fixName(last_fix_.fix_quality) : "no fix";
		own.lat_deg = g.lat_deg;
		own.lon_deg = g.lon_deg;
		own.vel_north_m_s = v_n.x();
		own.vel_east_m_s = v_n.y();
		if (route_)
			routeInput(&in);
		if (chart_view_)
			chartViewInput(&in);
	}
	if (chart_quality_)
		chartInput(&in);
	// The frame's UTC from the last fix's (the lights' flash phase).
	if (have_fix_ && last_fix_.t_utc_ns != BB_UTC_UNKNOWN)
		in.t_utc_ns = last_fix_.t_utc_ns + ((int64_t)t_ns - (int64_t)last_fix_.hdr.t_meas_ns);
	nav_->update(own, t_ns);
	for (const nav::DisplayItem &d : nav_->displayList()) {
		const nav::Target &t = d.target;
		if (t.stale) {
			in.stale_targets++; // never drawn as if valid
			continue;
		}
		overlay::OverlayTarget o;
		const bool mmsi_keyed = t.kind == nav::TargetKind::kShip || t.kind == nav::TargetKind::kAircraft;
		o.id = mmsi_keyed ? t.id : 0x40000000u | t.id;
		o.is_ship = t.kind == nav::TargetKind::kShip;
		o.is_aircraft = t.kind == nav::TargetKind::kAircraft;
		o.altitude_m = t.altitude_m;
		o.is_radar = t.kind == nav::TargetKind::kRadar;
		if (o.is_radar) {
			o.id = 0x20000000u | t.radar_number;
			o.age_s = t_ns > t.last_report_ns ? (double)(t_ns - t.last_report_ns) * 1e-9 : 0.0;
		}
		o.sources = (t.sources & nav::kSourceCharted ? unsigned(overlay::kFromChart) : 0u) |
			    (t.sources & nav::kSourceAis && !t.ais_stale ? unsigned(overlay::kFromAis) : 0u) |
			    (t.sources & nav::kSourceRadar ? unsigned(overlay::kFromRadar) : 0u);
		o.role = roleOf(t);
		// Type 9 carries no name: a SAR aircraft is known by its MMSI.
		o.name = t.name.empty() && t.kind == nav::TargetKind::kAircraft ? "MMSI " + std::to_string(t.mmsi) : t.name;
		o.type = typeOf(t);
		o.lat_deg = std::isfinite(t.dr_lat_deg) ? t.dr_lat_deg : t.lat_deg;
		o.lon_deg = std::isfinite(t.dr_lon_deg) ? t.dr_lon_deg : t.lon_deg;
		const bool vessel = o.is_ship || o.is_radar;
		o.height_m = vessel ? 5.0 : (std::isfinite(t.height_m) ? t.height_m * 0.5 : 1.5);
		o.size_m = vessel ? (std::isfinite(t.length_m) ? t.length_m : 60.0) : 3.0;
		if (o.is_aircraft) {
			// Drawn where it flies: at its reported altitude; without one,
			// at 150 m, a SAR search height, and the label says "alt n/a".
			o.height_m = std::isfinite(t.altitude_m) ? t.altitude_m : kSarDefaultAltitude_m;
			o.size_m = 30.0;
		}
		o.range_m = t.range_m;
		o.bearing_deg = t.bearing_deg;
		o.sog_m_s = t.sog_m_s;
		o.cog_deg = t.cog_deg;
		o.cpa_m = t.cpa_m;
		o.tcpa_s = t.tcpa_s;
		o.caution = d.reasons & nav::kShowCaution;
		o.selected = d.reasons & nav::kShowSelected;
		o.light.character = t.light;
		for (const ChartedLightSector &ls : t.light_sectors)
			o.light.sectors.push_back({ls.sectr1_deg, ls.sectr2_deg, ls.colour, ls.character});
		// Type 21's flags: what a stale AIS part said is not shown as
		// current (a virtual aid stays a diamond: nothing is there to see).
		const bool ais_now = (t.sources & nav::kSourceAis) && !t.ais_stale;
		o.virtual_aid = t.kind == nav::TargetKind::kAid && t.virtual_aid;
		o.off_position = ais_now && t.off_position;
		o.ais_offset_m = ais_now && t.ais_position_disagrees ? t.ais_offset_m : NAN;
		// Seen by the camera in this very frame (visionInput).
		if (snap_t_ns_ == t_ns) {
			const auto s = snaps_.find(o.id);
			if (s != snaps_.end()) {
				o.seen = true;
				o.seen_u_px = s->second.first;
				o.seen_v_px = s->second.second;
			}
		}
		in.targets.push_back(o);
	}
	safetyInput(t_ns, &in);
	return in;
}

void Pipeline::safetyInput(uint64_t t_ns, overlay::FrameInput *in)
{
	safety_->expire(t_ns);
	for (const nav::SafetyMessage &m : safety_->active()) {
		overlay::OverlaySafetyText o;
		o.mmsi = m.mmsi;
		// The name as the table knows it now: type 5 may come after the text.
		if (const nav::Target *ship = nav_->findShip(m.mmsi))
			o.name = nav::sanitizeAisText(ship->name, 20);
		o.text = m.text;
		o.age_s = t_ns > m.last_ns ? (double)(t_ns - m.last_ns) * 1e-9 : 0.0;
		o.addressed = m.addressed;
		o.dest_mmsi = m.dest_mmsi;
		o.to_own = m.to_own;
		in->safety.push_back(std::move(o));
	}
}

int Pipeline::renderAndEmit(const uint8_t *rgb, int w, int h, uint64_t t_ns)
{
	overlay::FrameInput in = frameInput(t_ns);
	composer_->compose(in, &list_, &last_overlay_);
	const fusion::PoseEstimate &p = in.pose;
	if (!p.valid)
		st_.frames_without_pose++;
	else if (fusion_->aligned()) { // the age of the filter state the pose was predicted from
		const double age_ms = ((double)t_ns - (double)fusion_->state().t_ns) * 1e-6;
		st_.pose_age_ms_max = std::max(st_.pose_age_ms_max, age_ms);
		st_.pose_age_ms_sum += age_ms;
		st_.pose_age_n++;
		st_.extrapolated_ms_max = std::max(st_.extrapolated_ms_max, p.extrapolated_ns * 1e-6);
	}
	if (pose_log_)
		logPose(*pose_log_, t_ns, p);
	if (last_overlay_.faded)
		st_.frames_faded++;
	if (!last_overlay_.banner.empty())
		st_.banners[last_overlay_.banner]++;
	if (!renderer_)
		return 0;
	const int ret = renderer_->render(rgb, w, h, list_, sinks_.empty() ? nullptr : &out_rgb_);
	if (ret < 0)
		return ret;
	st_.frames_rendered++;
	for (PictureSink *s : sinks_) {
		const int r = s->picture(out_rgb_.data(), w, h, t_ns);
		if (r < 0)
			return r;
	}
	return 0;
}

int Pipeline::frame(const capture::Frame &f)
{
	st_.frames_in++;
	const CameraInstallation &k = cfg_.installation.camera;
	if (!renderer_ && !vision_) {
		// Nothing to draw on (replay --report, a box without a display):
		// the overlay is composed from the header's size, the pixels stay
		// undecoded.
		if ((int)f.frame.width != k.image_size_px[0] || (int)f.frame.height != k.image_size_px[1]) {
			st_.frames_undecodable++;
			return 0;
		}
		return renderAndEmit(nullptr, k.image_size_px[0], k.image_size_px[1], f.frame.hdr.t_meas_ns);
	}
	auto *dec = static_cast<capture::FrameDecoder *>(decoder_);
	capture::RgbImage img;
	if (dec->toRgb(f, &img) < 0) {
		st_.frames_undecodable++;
		return 0; // counted; the next frame will do
	}
	if ((int)img.width_px != k.image_size_px[0] || (int)img.height_px != k.image_size_px[1]) {
		// The calibration is for another size: drawing would misregister.
		st_.frames_undecodable++;
		return 0;
	}
	runVision(img.rgb.data(), (int)img.width_px, (int)img.height_px, f.frame.hdr.t_meas_ns);
	return renderAndEmit(img.rgb.data(), (int)img.width_px, (int)img.height_px, f.frame.hdr.t_meas_ns);
}

int Pipeline::blankFrame(uint64_t t_ns)
{
	st_.frames_in++;
	const CameraInstallation &k = cfg_.installation.camera;
	return renderAndEmit(nullptr, k.image_size_px[0], k.image_size_px[1], t_ns);
}

std::string Pipeline::statusLine() const
{
	const fusion::FusionStatus &fs = fusion_->status();
	char b[512];
	std::snprintf(b, sizeof b,
		      "%s%s%s | frames %llu rendered, %llu dropped, %llu undecodable | IMU %llu, GNSS %llu, heading %llu, "
		      "AIS %llu | pose age max %.0f ms",
		      fusion::modeName(fs.mode), fs.reasons ? " " : "", fusion::reasonsText(fs.reasons).c_str(),
		      (unsigned long long)st_.frames_rendered, (unsigned long long)st_.frames_dropped,
		      (unsigned long long)st_.frames_undecodable, (unsigned long long)st_.imu_samples,
		      (unsigned long long)st_.gnss_fixes, (unsigned long long)st_.headings,
		      (unsigned long long)st_.ais_reports, st_.pose_age_ms_max);
	return b;
}

} // namespace bb::pipeline
