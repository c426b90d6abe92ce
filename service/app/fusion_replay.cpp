// SPDX-License-Identifier: MIT
#include "fusion_replay.h"

#include <bb/config/config.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion_params.h>
#include <bb/log/channels.h>
#include <bb/sim/scenario.h>
#include <bb/sim/truth.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace bb::app {

namespace {

enum TruthKind { kTruthShipCh = 1, kTruthCameraCh = 2, kTruthObjectsCh = 3 };

constexpr uint64_t kEvalPeriodNs = 100000000ULL; // 10 Hz

// The small rotation d with R_est = (I + [d x]) R_true.
Eigen::Vector3d rotationError(const Eigen::Matrix3d &R_est, const Eigen::Matrix3d &R_true)
{
	const Eigen::AngleAxisd aa(R_est * R_true.transpose());
	return aa.angle() * aa.axis();
}

double nees(const Eigen::Vector3d &e, const Eigen::Matrix3d &P)
{
	const Eigen::LDLT<Eigen::Matrix3d> ldlt(P);
	return ldlt.info() == Eigen::Success ? e.dot(ldlt.solve(e)) : NAN;
}

// Pinhole projection without distortion; false behind the camera.
bool project(const Eigen::Matrix3d &K, const Eigen::Vector3d &p_c, Eigen::Vector2d *uv)
{
	if (p_c.z() <= 1.0)
		return false;
	const Eigen::Vector3d h = K * p_c;
	*uv = h.head<2>() / h.z();
	return true;
}

Eigen::Matrix3d fromQuat(const double q[4])
{
	return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

} // namespace

ErrorStats errorStats(const std::vector<double> &v)
{
	ErrorStats s;
	s.n = v.size();
	if (v.empty())
		return s;
	std::vector<double> a;
	a.reserve(v.size());
	double sq = 0;
	for (double x : v) {
		sq += x * x;
		a.push_back(std::fabs(x));
	}
	std::sort(a.begin(), a.end());
	s.rms = std::sqrt(sq / v.size());
	s.p95 = a[std::min(a.size() - 1, (size_t)std::floor(0.95 * (a.size() - 1) + 0.5))];
	s.max = a.back();
	return s;
}

bool FusionReplay::init(const mcap::Reader &reader, std::string *why)
{
	std::string yaml, scenario_yaml;
	for (const auto &[name, kv] : reader.metadata()) {
		if (name == rec::kConfigMetadata && kv.count("yaml"))
			yaml = kv.at("yaml");
		if (name == rec::kScenarioMetadata && kv.count("yaml"))
			scenario_yaml = kv.at("yaml");
	}
	if (yaml.empty()) {
		*why = "the recording has no bb.config metadata (which ports, lever arms, noise)";
		return false;
	}
	std::vector<ConfigError> errors;
	if (loadConfigString(yaml, "(recorded bb.config)", cfg_, errors) < 0) {
		*why = "its bb.config does not load: " + (errors.empty() ? std::string("?") : errors[0].key_path + ": " + errors[0].reason);
		return false;
	}
	fusion_ = std::make_unique<fusion::Fusion>(fusion::fusionParamsFromConfig(cfg_));
	const auto &ci = cfg_.installation.camera;
	K_ << ci.intrinsics_px[0], 0, ci.intrinsics_px[2], 0, ci.intrinsics_px[1], ci.intrinsics_px[3], 0, 0, 1;
	r_.image_width_px = ci.image_size_px[0];
	r_.image_height_px = ci.image_size_px[1];

	if (!scenario_yaml.empty()) {
		sim::Scenario sc;
		if (sim::loadScenarioString(scenario_yaml, "(recorded scenario)", sc, errors) == 0) {
			world_ = std::make_unique<WorldFrame>(Geodetic{sc.origin[0], sc.origin[1], sc.origin[2]});
			r_.scenario = sc.name;
		}
	}

	for (const auto &[id, ch] : reader.channels()) {
		if (ch.message_encoding == rec::kSerialEncoding || ch.message_encoding == rec::kUdpEncoding) {
			ingest::NmeaSamplerConfig nc;
			const std::string name = ch.topic.substr(ch.topic.rfind('/') + 1);
			for (size_t i = 0; i < cfg_.sensors.serial.size(); i++) {
				const SerialPortConfig &p = cfg_.sensors.serial[i];
				if (p.name != name)
					continue;
				nc.source = (uint16_t)i;
				nc.baud_bd = ch.message_encoding == rec::kSerialEncoding ? p.baud_bd : 0;
				nc.latency_ns = (uint64_t)p.latency_ms * 1000000ULL;
				nc.max_sentence_length = std::max(p.max_sentence_length, 164);
				nc.require_checksum = p.require_checksum;
			}
			nmea_.emplace(id, ingest::NmeaSampler(nc));
		} else if (ch.message_encoding == rec::kImuFifoEncoding) {
			const auto chip_kv = ch.metadata.find("chip");
			const bb_imu_chip *chip = bb_imu_chip_find(
				chip_kv != ch.metadata.end() ? chip_kv->second.c_str() : ch.message_encoding.c_str());
			auto get = [&](const char *k, int def) {
				const auto it = ch.metadata.find(k);
				return it == ch.metadata.end() ? def : std::atoi(it->second.c_str());
			};
			bb_imu_config ic{};
			ic.odr_hz = get("odr_hz", cfg_.sensors.imu.odr_hz);
			ic.accel_range_g = get("accel_range_g", cfg_.sensors.imu.accel_range_g);
			ic.gyro_range_dps = get("gyro_range_dps", cfg_.sensors.imu.gyro_range_dps);
			bb_imu_timestamper ts;
			if (chip && bb_imu_timestamper_init(&ts, chip, &ic, 0, 0) == 0) {
				ts.replay = 1;
				imu_.emplace(id, ts);
			}
		} else if (ch.message_encoding == rec::kTruthEncoding) {
			if (ch.topic == "/truth/ship")
				truth_kind_[id] = kTruthShipCh;
			else if (ch.topic.rfind("/truth/camera/", 0) == 0 && truth_kind_.end() == std::find_if(
					 truth_kind_.begin(), truth_kind_.end(),
					 [](const auto &kv) { return kv.second == kTruthCameraCh; }))
				truth_kind_[id] = kTruthCameraCh; // the first camera only
			else if (ch.topic.rfind("/truth/objects/", 0) == 0)
				truth_kind_[id] = kTruthObjectsCh;
		}
	}
	r_.has_truth = world_ && !truth_kind_.empty();
	imu_buf_.resize(BB_IMU_MAX_BURST_SAMPLES);
	sink_.gnss = [this](const bb_gnss_fix &f) {
		r_.gnss_fixes++;
		fusion_->addGnss(f);
	};
	sink_.heading = [this](const bb_heading &h) {
		r_.headings++;
		fusion_->addHeading(h);
	};
	return true;
}

void FusionReplay::onMessage(const mcap::Message &m)
{
	if (auto it = nmea_.find(m.channel_id); it != nmea_.end()) {
		it->second.feed(m.data.data(), m.data.size(), m.log_time_ns, sink_);
		fusion_->advanceTo(m.log_time_ns);
		return;
	}
	if (auto it = imu_.find(m.channel_id); it != imu_.end()) {
		const int n = bb_imu_timestamper_feed(&it->second, m.data.data(), m.data.size(), m.log_time_ns, 0,
						      imu_buf_.data(), imu_buf_.size());
		for (int i = 0; i < n; i++)
			fusion_->addImu(imu_buf_[i]);
		r_.imu_samples += n > 0 ? n : 0;
		return;
	}
	const auto tk = truth_kind_.find(m.channel_id);
	if (tk == truth_kind_.end() || !world_)
		return;
	if (tk->second == kTruthShipCh)
		onTruthShip(m.data.data(), m.data.size());
	else if (tk->second == kTruthCameraCh)
		onTruthCamera(m.data.data(), m.data.size());
	else
		onTruthObjects(m.data.data(), m.data.size());
}

void FusionReplay::onTruthShip(const uint8_t *data, size_t len)
{
	sim::TruthShip t;
	if (!sim::unpackTruth(data, len, 0, &t))
		return;
	if (t0_truth_ns_ == 0) {
		t0_truth_ns_ = t.t_mono_ns;
		next_eval_ns_ = t.t_mono_ns;
	}
	if (t.t_mono_ns < next_eval_ns_)
		return;
	next_eval_ns_ += kEvalPeriodNs;
	const fusion::PoseEstimate e = fusion_->poseAt(t.t_mono_ns);
	if (!e.valid)
		return;

	// Truth: the reference point (midship, waterline) and R_e_s.
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(t.lat_deg, t.lon_deg);
	const Eigen::Matrix3d R_n_b =
		rotationFromEulerZyx({deg2rad(t.roll_deg), deg2rad(t.pitch_deg), deg2rad(t.heading_deg)});
	const Eigen::Matrix3d R_e_s = R_e_n * R_n_b * rotationShipFromBody().transpose();
	const ShipConfig &ship = cfg_.installation.ship;
	const Eigen::Vector3d p_s_sR(ship.length_m / 2, 0, ship.draft_m);
	const Eigen::Vector3d p_e_R = geodeticToEcef({t.lat_deg, t.lon_deg, t.h_m});
	const Eigen::Vector3d p_e_R_est = e.p_e_es_m + e.R_e_s * p_s_sR;
	const Eigen::Vector3d dp_n = R_e_n.transpose() * (p_e_R_est - p_e_R);

	FusionErrorSample s;
	s.t_s = (double)(t.t_mono_ns - t0_truth_ns_) * 1e-9;
	s.err_roll_deg = rad2deg(wrapPi(deg2rad(e.roll_deg - t.roll_deg)));
	s.err_pitch_deg = e.pitch_deg - t.pitch_deg;
	s.err_heading_deg = rad2deg(wrapPi(deg2rad(e.heading_deg - t.heading_deg)));
	// The filter's sigmas about north/east/down are, for small roll and
	// pitch, those of roll (about the bow: north when heading north ...),
	// so rotate them into the ship's heading.
	const Eigen::Matrix3d R_e_b_est = e.R_e_s * rotationShipFromBody();
	const Eigen::Matrix3d Pb = R_e_b_est.transpose() * e.P_att_e * R_e_b_est;
	s.sig_roll_deg = rad2deg(std::sqrt(std::max(Pb(0, 0), 0.0)));
	s.sig_pitch_deg = rad2deg(std::sqrt(std::max(Pb(1, 1), 0.0)));
	s.sig_heading_deg = e.sigma_att_ned_deg.z();
	s.err_n_m = dp_n.x();
	s.err_e_m = dp_n.y();
	s.err_d_m = dp_n.z();
	s.sig_n_m = e.sigma_pos_ned_m.x();
	s.sig_e_m = e.sigma_pos_ned_m.y();
	s.sig_d_m = e.sigma_pos_ned_m.z();
	if (e.has_tilt) {
		s.nees_att = nees(rotationError(e.R_e_s, R_e_s), e.P_att_e);
		// Position NEES of the IMU, whose covariance the filter carries.
		const Eigen::Vector3d p_si = Eigen::Map<const Eigen::Vector3d>(cfg_.installation.imu.p_s_si_m.data());
		const Eigen::Vector3d p_true = p_e_R + R_e_s * (p_si - p_s_sR);
		const Eigen::Vector3d p_est = e.p_e_es_m + e.R_e_s * p_si;
		s.nees_pos = nees(p_est - p_true, e.P_pos_e);
	} else {
		s.nees_att = s.nees_pos = NAN;
	}
	// Table 7's test point: 2 km ahead, 500 m to starboard, 13 m up, in the
	// ship frame, seen with the true and with the estimated camera pose.
	const Eigen::Matrix3d R_s_c = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
		cfg_.installation.camera.R_s_c.data());
	const Eigen::Vector3d p_s_sc = Eigen::Map<const Eigen::Vector3d>(cfg_.installation.camera.p_s_sc_m.data());
	const Eigen::Vector3d p_s_sR_e = p_s_sR; // reference point, for the true ship origin
	const Eigen::Vector3d p_e_es = p_e_R - R_e_s * p_s_sR_e;
	const Eigen::Vector3d p_e_P = p_e_es + R_e_s * Eigen::Vector3d(2000 + p_s_sc.x(), -500, 13);
	const Eigen::Matrix3d R_e_c = R_e_s * R_s_c;
	const Eigen::Vector3d p_e_c = p_e_es + R_e_s * p_s_sc;
	Eigen::Vector2d uv_t, uv_e;
	if (project(K_, R_e_c.transpose() * (p_e_P - p_e_c), &uv_t) &&
	    project(K_, e.R_e_c.transpose() * (p_e_P - e.p_e_ec_m), &uv_e))
		s.pix_2km = (uv_e - uv_t).norm();
	else
		s.pix_2km = NAN;
	s.mode = (int)e.mode;
	s.reasons = e.reasons;
	r_.series.push_back(s);
}

void FusionReplay::onTruthCamera(const uint8_t *data, size_t len)
{
	sim::TruthCamera c;
	if (!sim::unpackTruth(data, len, 0, &c))
		return;
	const Eigen::Vector3d p_w(c.p_w_wc_m[0], c.p_w_wc_m[1], c.p_w_wc_m[2]);
	p_e_ec_true_ = world_->ecefFromWorld(p_w);
	R_e_c_true_ = world_->R_e_w() * fromQuat(c.q_w_c);
	cam_t_ns_ = c.t_mono_ns;
	cam_est_ = fusion_->poseAt(c.t_mono_ns);
	have_cam_ = true;
}

void FusionReplay::onTruthObjects(const uint8_t *data, size_t len)
{
	sim::TruthObjectsHeader h;
	if (!have_cam_ || !cam_est_.valid || !sim::unpackTruth(data, len, 0, &h) || h.t_mono_ns != cam_t_ns_)
		return;
	for (uint32_t i = 0; i < h.count; i++) {
		sim::TruthObject o;
		if (!sim::unpackTruth(data, len, sizeof(h) + i * sizeof(o), &o))
			break;
		if (o.kind != sim::kTruthAid || !o.in_view)
			continue;
		const Eigen::Vector3d p_c(o.p_c_m[0], o.p_c_m[1], o.p_c_m[2]);
		const Eigen::Vector3d p_e = p_e_ec_true_ + R_e_c_true_ * p_c;
		Eigen::Vector2d uv_t, uv_e;
		if (!project(K_, p_c, &uv_t) || !project(K_, cam_est_.R_e_c.transpose() * (p_e - cam_est_.p_e_ec_m), &uv_e))
			continue;
		RegistrationSample r;
		r.t_s = (double)(h.t_mono_ns - t0_truth_ns_) * 1e-9;
		r.range_m = o.range_m;
		r.err_px = (uv_e - uv_t).norm();
		r_.registration.push_back(r);
	}
}

FusionReplayResult FusionReplay::finish()
{
	for (auto &[id, s] : nmea_)
		s.flush(sink_);
	r_.status = fusion_->status();
	return r_;
}

} // namespace bb::app
