// SPDX-License-Identifier: MIT
#include <bb/pipeline/pipeline.h>

#include <bb/capture/frame_codec.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion_params.h>
#include <bb/nav/target_table.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>

namespace bb::pipeline {

namespace {

overlay::TargetRole roleOf(const nav::Target &t)
{
	if (t.kind == nav::TargetKind::kShip)
		return overlay::TargetRole::kShip;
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
	default:
		return overlay::TargetRole::kSpecial;
	}
}

std::string typeOf(const nav::Target &t)
{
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
	return s;
}

CameraModel cameraModelFromConfig(const Config &c)
{
	const CameraInstallation &k = c.installation.camera;
	return CameraModel(k.image_size_px[0], k.image_size_px[1], k.intrinsics_px[0], k.intrinsics_px[1],
			   k.intrinsics_px[2], k.intrinsics_px[3], k.distortion);
}

Pipeline::Pipeline(const Config &cfg, std::unique_ptr<FrameRenderer> renderer)
	: cfg_(cfg), renderer_(std::move(renderer))
{
	fusion_ = std::make_unique<fusion::Fusion>(fusion::fusionParamsFromConfig(cfg_));
	nav_ = std::make_unique<nav::TargetTable>();
	nav::NavDisplayParams np;
	np.ais_max_range_m = cfg_.overlays.ais_max_range_m;
	np.cpa_caution_m = cfg_.overlays.cpa_caution_m;
	np.tcpa_caution_s = cfg_.overlays.tcpa_caution_s;
	nav_->init(cfg_.charted_aids, np);
	FrameRenderer *r = renderer_.get();
	composer_ = std::make_unique<overlay::Composer>(
		cameraModelFromConfig(cfg_), overlaySettingsFromConfig(cfg_),
		[r](const std::string &s, float px, bool bold) { return r ? r->measure(s, px, bold) : overlay::Vec2{}; });

	for (size_t i = 0; i < cfg_.sensors.serial.size(); i++) {
		const SerialPortConfig &p = cfg_.sensors.serial[i];
		ingest::NmeaSamplerConfig nc;
		nc.source = (uint16_t)i;
		nc.baud_bd = p.baud_bd;
		nc.latency_ns = (uint64_t)p.latency_ms * 1000000ULL;
		nc.max_sentence_length = std::max(p.max_sentence_length, 164);
		nc.require_checksum = p.require_checksum;
		serial_.emplace_back(nc);
	}
	for (size_t i = 0; i < cfg_.sensors.udp.size(); i++) {
		ingest::NmeaSamplerConfig nc;
		nc.source = (uint16_t)(cfg_.sensors.serial.size() + i);
		nc.latency_ns = (uint64_t)cfg_.sensors.udp[i].latency_ms * 1000000ULL;
		udp_.emplace_back(nc);
	}
	sink_.gnss = [this](const bb_gnss_fix &f) {
		st_.gnss_fixes++;
		last_fix_ = f;
		have_fix_ = true;
		fusion_->addGnss(f);
	};
	sink_.heading = [this](const bb_heading &h) {
		st_.headings++;
		fusion_->addHeading(h);
	};
	sink_.ais = [this](const bb_ais_report &a) {
		st_.ais_reports++;
		nav_->addAis(a);
	};
	if (cfg_.sensors.imu.enabled) {
		const bb_imu_chip *chip = bb_imu_chip_find(enumName(cfg_.sensors.imu.chip));
		bb_imu_config ic{};
		ic.odr_hz = cfg_.sensors.imu.odr_hz;
		ic.accel_range_g = cfg_.sensors.imu.accel_range_g;
		ic.gyro_range_dps = cfg_.sensors.imu.gyro_range_dps;
		have_imu_ = chip && bb_imu_timestamper_init(&imu_ts_, chip, &ic, 0, 0) == 0;
		imu_buf_.resize(BB_IMU_MAX_BURST_SAMPLES);
	}
	decoder_ = new capture::FrameDecoder();
}

Pipeline::~Pipeline()
{
	delete static_cast<capture::FrameDecoder *>(decoder_);
}

void Pipeline::serialBytes(size_t port, const uint8_t *data, size_t len, uint64_t t_rx_ns)
{
	if (port < serial_.size())
		serial_[port].feed(data, len, t_rx_ns, sink_);
	fusion_->advanceTo(t_rx_ns);
}

void Pipeline::udpDatagram(size_t port, const uint8_t *data, size_t len, uint64_t t_rx_ns)
{
	if (port < udp_.size())
		udp_[port].feed(data, len, t_rx_ns, sink_);
	fusion_->advanceTo(t_rx_ns);
}

void Pipeline::imuBurst(const uint8_t *data, size_t len, uint64_t t_read_ns)
{
	if (!have_imu_)
		return;
	const int n = bb_imu_timestamper_feed(&imu_ts_, data, len, t_read_ns, 0, imu_buf_.data(), imu_buf_.size());
	for (int i = 0; i < n; i++)
		fusion_->addImu(imu_buf_[i]);
	st_.imu_samples += n > 0 ? (uint64_t)n : 0;
}

void Pipeline::tick(uint64_t t_ns)
{
	fusion_->advanceTo(t_ns);
}

void Pipeline::setPalette(int palette)
{
	composer_->setPalette(palette);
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
		const Eigen::Vector3d wl = p.p_e_es_m + p.R_e_s * Eigen::Vector3d(ship.length_m / 2, 0, ship.draft_m);
		const Geodetic g = ecefToGeodetic(wl);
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
		in.own.rot_deg_s = rot_deg_s_;
		in.own.fix = have_fix_ ? fixName(last_fix_.fix_quality) : "no fix";
		own.lat_deg = g.lat_deg;
		own.lon_deg = g.lon_deg;
		own.vel_north_m_s = v_n.x();
		own.vel_east_m_s = v_n.y();
	}
	nav_->update(own, t_ns);
	for (const nav::DisplayItem &d : nav_->displayList()) {
		const nav::Target &t = d.target;
		if (t.stale) {
			in.stale_targets++; // never drawn as if valid
			continue;
		}
		overlay::OverlayTarget o;
		o.id = t.kind == nav::TargetKind::kShip ? t.id : 0x40000000u | t.id;
		o.is_ship = t.kind == nav::TargetKind::kShip;
		o.sources = (t.sources & nav::kSourceCharted ? overlay::kFromChart : 0) |
			    (t.sources & nav::kSourceAis && !t.ais_stale ? overlay::kFromAis : 0);
		o.role = roleOf(t);
		o.name = t.name;
		o.type = typeOf(t);
		o.lat_deg = std::isfinite(t.dr_lat_deg) ? t.dr_lat_deg : t.lat_deg;
		o.lon_deg = std::isfinite(t.dr_lon_deg) ? t.dr_lon_deg : t.lon_deg;
		o.height_m = o.is_ship ? 5.0 : (std::isfinite(t.height_m) ? t.height_m * 0.5 : 1.5);
		o.size_m = o.is_ship ? (std::isfinite(t.length_m) ? t.length_m : 60.0) : 3.0;
		o.range_m = t.range_m;
		o.bearing_deg = t.bearing_deg;
		o.sog_m_s = t.sog_m_s;
		o.cog_deg = t.cog_deg;
		o.cpa_m = t.cpa_m;
		o.tcpa_s = t.tcpa_s;
		o.caution = d.reasons & nav::kShowCaution;
		o.selected = d.reasons & nav::kShowSelected;
		in.targets.push_back(o);
	}
	return in;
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
	auto *dec = static_cast<capture::FrameDecoder *>(decoder_);
	capture::RgbImage img;
	if (dec->toRgb(f, &img) < 0) {
		st_.frames_undecodable++;
		return 0; // counted; the next frame will do
	}
	const CameraInstallation &k = cfg_.installation.camera;
	if ((int)img.width_px != k.image_size_px[0] || (int)img.height_px != k.image_size_px[1]) {
		// The calibration is for another size: drawing would misregister.
		st_.frames_undecodable++;
		return 0;
	}
	return renderAndEmit(img.rgb.data(), (int)img.width_px, (int)img.height_px, f.frame.hdr.t_meas_ns);
}

int Pipeline::blankFrame(uint64_t t_ns, int width_px, int height_px)
{
	st_.frames_in++;
	return renderAndEmit(nullptr, width_px, height_px, t_ns);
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
