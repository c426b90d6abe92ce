// SPDX-License-Identifier: MIT
#include <bb/eval/fusion_eval.h>

#include <bb/config/config.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/ingest/recording_router.h>
#include <bb/log/mcap_reader.h>
#include <bb/pipeline/pipeline.h>
#include <bb/pipeline/replay.h>
#include <bb/log/channels.h>
#include <bb/sim/scenario.h>
#include <bb/sim/truth.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace bb::eval {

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

TruthEvaluator::TruthEvaluator(const Config &cfg, const std::string &scenario_yaml) : cfg_(cfg)
{
	const auto &ci = cfg_.installation.camera;
	K_ << ci.intrinsics_px[0], 0, ci.intrinsics_px[2], 0, ci.intrinsics_px[1], ci.intrinsics_px[3], 0, 0, 1;
	r_.image_width_px = ci.image_size_px[0];
	r_.image_height_px = ci.image_size_px[1];
	if (!scenario_yaml.empty()) {
		sim::Scenario sc;
		std::vector<ConfigError> errors;
		if (sim::loadScenarioString(scenario_yaml, "(recorded scenario)", sc, errors) == 0) {
			world_ = std::make_unique<WorldFrame>(Geodetic{sc.origin[0], sc.origin[1], sc.origin[2]});
			r_.scenario = sc.name;
			if (!sc.cameras.empty()) {
				for (int i = 0; i < 9; i++)
					R_s_c_true_(i / 3, i % 3) = sc.cameras[0].R_s_c[i];
				have_mount_truth_ = true;
			}
		}
	}
}

// Truth channels by their schema (bb.sim.TruthShip, ...), not their topic;
// the first camera's only, as the overlay draws on the first camera.
int TruthEvaluator::kindOf(const mcap::Message &m, const mcap::Reader &reader)
{
	const auto known = truth_kind_.find(m.channel_id);
	if (known != truth_kind_.end())
		return known->second;
	int kind = 0;
	const auto ch = reader.channels().find(m.channel_id);
	if (ch != reader.channels().end() && ch->second.message_encoding == rec::kTruthEncoding) {
		const auto sc = reader.schemas().find(ch->second.schema_id);
		const std::string name = sc == reader.schemas().end() ? std::string() : sc->second.name;
		if (name == "bb.sim.TruthShip")
			kind = kTruthShipCh;
		else if (name == "bb.sim.TruthCamera" && !have_cam_channel_)
			kind = kTruthCameraCh, have_cam_channel_ = true;
		else if (name == "bb.sim.TruthObject" && !have_obj_channel_)
			kind = kTruthObjectsCh, have_obj_channel_ = true;
	}
	truth_kind_[m.channel_id] = kind;
	return kind;
}

void TruthEvaluator::onMessage(const mcap::Message &m, const mcap::Reader &reader, const fusion::Fusion &f)
{
	const int kind = world_ ? kindOf(m, reader) : 0;
	if (kind == kTruthShipCh)
		onTruthShip(m.data.data(), m.data.size(), f);
	else if (kind == kTruthCameraCh)
		onTruthCamera(m.data.data(), m.data.size(), f);
	else if (kind == kTruthObjectsCh)
		onTruthObjects(m.data.data(), m.data.size());
}

void TruthEvaluator::setOracle(const OracleVision &o, std::function<void(const pipeline::VisionResult &)> sink)
{
	oracle_ = o;
	oracle_sink_ = std::move(sink);
	oracle_rng_ = o.seed * 0x9E3779B97F4A7C15ull + 1;
}

// Box-Muller on a splitmix64 stream: the same numbers on every machine.
double TruthEvaluator::oracleNormal()
{
	auto next = [this]() {
		uint64_t z = (oracle_rng_ += 0x9E3779B97F4A7C15ull);
		z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
		z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
		return ((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
	};
	const double u1 = std::max(next(), 1e-300), u2 = next();
	return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

int evaluateRecording(mcap::Reader &reader, FusionReplayResult *out, std::string *why, const OracleVision &oracle,
		      const std::function<void(Config &)> &adjust_config)
{
	Config cfg;
	int ret = ingest::recordedConfig(reader.metadata(), &cfg, why);
	if (ret < 0)
		return ret;
	if (adjust_config)
		adjust_config(cfg);
	std::string scenario_yaml;
	for (const auto &[name, kv] : reader.metadata())
		if (name == rec::kScenarioMetadata && kv.count("yaml"))
			scenario_yaml = kv.at("yaml");
	pipeline::Pipeline p(cfg, nullptr);
	ingest::RecordingRouter router(cfg);
	TruthEvaluator ev(cfg, scenario_yaml);
	if (oracle.enabled)
		ev.setOracle(oracle, [&p](const pipeline::VisionResult &v) { p.visionInput(v); });
	pipeline::ReplayHooks hooks;
	hooks.before = [&](const mcap::Message &m) { ev.onMessage(m, reader, p.fusion()); };
	ret = pipeline::replayRecording(reader, p, router, hooks);
	p.flush();
	FusionReplayResult &r = ev.result();
	r.has_truth = ev.hasTruth();
	r.status = p.fusion().status();
	r.imu_samples = p.stats().imu_samples;
	r.gnss_fixes = p.stats().gnss_fixes;
	r.headings = p.stats().headings;
	*out = std::move(r);
	if (ret < 0)
		*why = "read error";
	return ret;
}

void TruthEvaluator::onTruthShip(const uint8_t *data, size_t len, const fusion::Fusion &f)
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
	const fusion::PoseEstimate e = f.poseAt(t.t_mono_ns);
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
	// The true camera: the simulator's mounting (the configuration's may
	// be wrong on purpose, cameras[].config_error_deg).
	const Eigen::Matrix3d R_s_c = have_mount_truth_ ? R_s_c_true_
							: Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
								  cfg_.installation.camera.R_s_c.data()));
	const Eigen::Vector3d p_s_sc = Eigen::Map<const Eigen::Vector3d>(cfg_.installation.camera.p_s_sc_m.data());
	const Eigen::Vector3d p_s_sR_e = p_s_sR; // reference point, for the true ship origin
	const Eigen::Vector3d p_e_es = p_e_R - R_e_s * p_s_sR_e;
	const Eigen::Vector3d p_e_P = p_e_es + R_e_s * Eigen::Vector3d(2000 + p_s_sc.x(), -500, 13);
	const Eigen::Matrix3d R_e_c = R_e_s * R_s_c;
	const Eigen::Vector3d p_e_c = p_e_es + R_e_s * p_s_sc;
	// Drawn as the overlay draws a point at sea: its height above the
	// estimated sea surface (pose::seaSurfaceHeight_m).
	const Geodetic g_P = ecefToGeodetic(p_e_P);
	const Eigen::Vector3d p_e_P_drawn =
		geodeticToEcef({g_P.lat_deg, g_P.lon_deg, pose::seaSurfaceHeight_m(e, p_s_sR) + g_P.h_m});
	Eigen::Vector2d uv_t, uv_e;
	if (project(K_, R_e_c.transpose() * (p_e_P - p_e_c), &uv_t) &&
	    project(K_, e.R_e_c.transpose() * (p_e_P_drawn - e.p_e_ec_m), &uv_e))
		s.pix_2km = (uv_e - uv_t).norm();
	else
		s.pix_2km = NAN;
	if (have_mount_truth_) {
		const Eigen::AngleAxisd aa(Eigen::Matrix3d(f.mountR_s_c() * R_s_c_true_.transpose()));
		const Eigen::Vector3d sig = f.mountSigma_rad();
		for (int k = 0; k < 3; k++) {
			s.err_mount_deg[k] = rad2deg(aa.angle() * aa.axis()(k));
			s.sig_mount_deg[k] = rad2deg(sig(k));
		}
	}
	s.mode = (int)e.mode;
	s.reasons = e.reasons;
	r_.series.push_back(s);
}

void TruthEvaluator::onTruthCamera(const uint8_t *data, size_t len, const fusion::Fusion &f)
{
	sim::TruthCamera c;
	if (!sim::unpackTruth(data, len, 0, &c))
		return;
	const Eigen::Vector3d p_w(c.p_w_wc_m[0], c.p_w_wc_m[1], c.p_w_wc_m[2]);
	p_e_ec_true_ = world_->ecefFromWorld(p_w);
	R_e_c_true_ = world_->R_e_w() * fromQuat(c.q_w_c);
	cam_t_ns_ = c.t_mono_ns;
	cam_est_ = f.poseAt(c.t_mono_ns);
	const ShipConfig &ship = cfg_.installation.ship;
	sea_h_est_ = pose::seaSurfaceHeight_m(cam_est_, Eigen::Vector3d(ship.length_m / 2, 0, ship.draft_m));
	have_cam_ = true;
	if (oracle_sink_) {
		// The horizon as the detector reports it: the local down in
		// camera axes (bb/vision/horizon.h), with the oracle's noise.
		const Geodetic g = ecefToGeodetic(p_e_ec_true_);
		const Eigen::Vector3d d = R_e_c_true_.transpose() * rotationEcefFromNed(g.lat_deg, g.lon_deg).col(2);
		const double s = deg2rad(oracle_.horizon_sigma_deg);
		oracle_frame_ = pipeline::VisionResult{};
		oracle_frame_.t_ns = c.t_mono_ns;
		oracle_frame_.horizon_found = true;
		oracle_frame_.horizon_roll_rad = std::atan2(-d.x(), d.y()) + s * oracleNormal();
		oracle_frame_.horizon_pitch_rad = std::asin(std::clamp(d.z(), -1.0, 1.0)) + s * oracleNormal();
		oracle_frame_.horizon_sigma_roll_rad = s;
		oracle_frame_.horizon_sigma_pitch_rad = s;
	}
}

void TruthEvaluator::onTruthObjects(const uint8_t *data, size_t len)
{
	sim::TruthObjectsHeader h;
	if (!have_cam_ || !sim::unpackTruth(data, len, 0, &h) || h.t_mono_ns != cam_t_ns_)
		return;
	const bool oracle = oracle_sink_ && oracle_frame_.t_ns == h.t_mono_ns;
	for (uint32_t i = 0; i < h.count; i++) {
		sim::TruthObject o;
		if (!sim::unpackTruth(data, len, sizeof(h) + i * sizeof(o), &o))
			break;
		if (o.kind != sim::kTruthAid || !o.in_view)
			continue;
		if (oracle && o.unoccluded && o.range_m > 20) {
			pipeline::VisionDetection dt;
			dt.u_px = o.u_px + oracle_.sigma_px * oracleNormal();
			dt.v_px = o.v_px + oracle_.sigma_px * oracleNormal();
			dt.sigma_px = oracle_.sigma_px;
			oracle_frame_.detections.push_back(dt);
		}
		if (!cam_est_.valid)
			continue;
		// Where the overlay draws it: at the charted position, its height
		// above the sea on the estimated sea surface (a floating mark is
		// charted by position and height above the water, not by
		// ellipsoidal height). The simulator's sea is the ellipsoid.
		const Eigen::Vector3d p_c(o.p_c_m[0], o.p_c_m[1], o.p_c_m[2]);
		const Eigen::Vector3d p_e = p_e_ec_true_ + R_e_c_true_ * p_c;
		const Geodetic g = ecefToGeodetic(p_e);
		const Eigen::Vector3d p_e_drawn = geodeticToEcef({g.lat_deg, g.lon_deg, sea_h_est_ + g.h_m});
		Eigen::Vector2d uv_t, uv_e;
		if (!project(K_, p_c, &uv_t) ||
		    !project(K_, cam_est_.R_e_c.transpose() * (p_e_drawn - cam_est_.p_e_ec_m), &uv_e))
			continue;
		RegistrationSample r;
		r.t_s = (double)(h.t_mono_ns - t0_truth_ns_) * 1e-9;
		r.range_m = o.range_m;
		r.err_px = (uv_e - uv_t).norm();
		r_.registration.push_back(r);
	}
	if (oracle) {
		oracle_sink_(oracle_frame_);
		oracle_frame_.t_ns = 0;
	}
}

} // namespace bb::eval
