// SPDX-License-Identifier: MIT
// The fusion filter measured against the simulator's ground truth: while a
// recording replays through the Pipeline (the box's own path), the truth
// records are compared with the filter's pose at their time: attitude and
// position errors with the filter's own sigmas, NEES, and the registration
// error of the buoys in view (pixels at the camera's resolution, perfect
// camera model: only the pose is wrong). `replay --report` and the fusion
// tests use it; the box's binary does not need it.
#pragma once

#include <bb/config/config_types.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion.h>
#include <bb/log/mcap_format.h>
#include <bb/pipeline/vision_input.h>

#include <Eigen/Core>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bb::mcap {
class Reader;
}

namespace bb::eval {

// One evaluation of the filter output against the truth.
struct FusionErrorSample {
	double t_s = 0;                       // since the first truth record
	double err_roll_deg = 0, err_pitch_deg = 0, err_heading_deg = 0;
	double sig_roll_deg = 0, sig_pitch_deg = 0, sig_heading_deg = 0;
	double err_n_m = 0, err_e_m = 0, err_d_m = 0;
	double sig_n_m = 0, sig_e_m = 0, sig_d_m = 0;
	double nees_att = 0, nees_pos = 0;
	double pix_2km = 0;                   // registration error of a point 2 km ahead
	// The camera's mounting as the filter has it against the simulator's
	// (rotation vector of R_est R_true^T, ship axes x, y, z) and its sigma.
	double err_mount_deg[3] = {0, 0, 0};
	double sig_mount_deg[3] = {0, 0, 0};
	int mode = 0;
	uint32_t reasons = 0;
};

// The dissertation's idealised camera (§7.3.2): detections and the horizon
// from the simulator's truth with noise, instead of the detectors on
// rendered frames, so that the filter's use of them is measured alone and
// fast (no frames needed).
struct OracleVision {
	bool enabled = false;
	double sigma_px = 0.5;          // of each detection's centre
	double horizon_sigma_deg = 0.05; // of the horizon's roll and pitch
	uint64_t seed = 1;
};

// The registration error of one charted object in one frame.
struct RegistrationSample {
	double t_s = 0;
	double range_m = 0;
	double err_px = 0;
};

struct FusionReplayResult {
	bool has_truth = false;
	std::vector<FusionErrorSample> series;       // at 10 Hz of truth time
	std::vector<RegistrationSample> registration; // per frame and object in view
	fusion::FusionStatus status;
	uint64_t imu_samples = 0, gnss_fixes = 0, headings = 0;
	double image_width_px = 0, image_height_px = 0;
	std::string scenario;
};

class TruthEvaluator
{
public:
	// cfg: the recording's configuration (installation, camera); the
	// scenario (bb.sim.scenario metadata) gives the world origin. Without
	// a scenario there is nothing to compare with (hasTruth() false).
	TruthEvaluator(const Config &cfg, const std::string &scenario_yaml);
	// With an oracle: each frame's truth becomes a VisionResult for @sink
	// (the pipeline's visionInput()).
	void setOracle(const OracleVision &o, std::function<void(const pipeline::VisionResult &)> sink);
	// A message of the recording, with the filter as it stands when the
	// message is read (file order = the order the box would have seen).
	void onMessage(const mcap::Message &m, const mcap::Reader &reader, const fusion::Fusion &f);
	bool hasTruth() const { return world_ && !truth_kind_.empty(); }
	FusionReplayResult &result() { return r_; }

private:
	int kindOf(const mcap::Message &m, const mcap::Reader &reader);
	void onTruthShip(const uint8_t *data, size_t len, const fusion::Fusion &f);
	void onTruthCamera(const uint8_t *data, size_t len, const fusion::Fusion &f);
	void onTruthObjects(const uint8_t *data, size_t len);

	Config cfg_;
	std::unique_ptr<WorldFrame> world_;
	std::map<uint16_t, int> truth_kind_; // by channel id; 0: not truth
	bool have_cam_channel_ = false, have_obj_channel_ = false;
	FusionReplayResult r_;
	uint64_t t0_truth_ns_ = 0;
	uint64_t next_eval_ns_ = 0;
	Eigen::Matrix3d K_ = Eigen::Matrix3d::Identity();
	// The camera truth of the current frame, for its objects.
	bool have_cam_ = false;
	uint64_t cam_t_ns_ = 0;
	Eigen::Matrix3d R_e_c_true_ = Eigen::Matrix3d::Identity();
	Eigen::Vector3d p_e_ec_true_ = Eigen::Vector3d::Zero();
	fusion::PoseEstimate cam_est_;
	double sea_h_est_ = 0;     // the estimated sea surface, as the pipeline computes it
	Eigen::Matrix3d R_s_c_true_ = Eigen::Matrix3d::Identity(); // the simulated camera's mounting
	bool have_mount_truth_ = false;
	OracleVision oracle_;
	std::function<void(const pipeline::VisionResult &)> oracle_sink_;
	uint64_t oracle_rng_ = 0;
	double oracleNormal();
	pipeline::VisionResult oracle_frame_;
};

// Replays a recording through the Pipeline (no renderer) and evaluates it:
// what `replay --report` and the fusion tests run. Returns 0, or -errno
// with *why (no usable configuration, a read error).
int evaluateRecording(mcap::Reader &reader, FusionReplayResult *out, std::string *why,
		      const OracleVision &oracle = OracleVision{},
		      const std::function<void(Config &)> &adjust_config = {});

// Summary statistics of a series, for the report and the tests.
struct ErrorStats {
	double rms = 0, p95 = 0, max = 0;
	size_t n = 0;
};
ErrorStats errorStats(const std::vector<double> &v);

} // namespace bb::eval
