// SPDX-License-Identifier: MIT
// Replay a recording through the real input code (NMEA framer and decoders,
// GNSS epoch assembly, IMU FIFO conversion) into the fusion filter, and,
// when the recording is simulated, measure the filter against the ground
// truth: attitude and position errors with the filter's own sigmas, NEES,
// and the registration error of the buoys in view (pixels at the camera's
// resolution, perfect camera model: only the pose is wrong).
#pragma once

#include <bb/config/config_types.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion.h>
#include <bb/ingest/nmea_sampler.h>
#include <bb/imu_timestamper.h>
#include <bb/log/mcap_reader.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bb::app {

// One evaluation of the filter output against the truth.
struct FusionErrorSample {
	double t_s = 0;                       // since the first truth record
	double err_roll_deg = 0, err_pitch_deg = 0, err_heading_deg = 0;
	double sig_roll_deg = 0, sig_pitch_deg = 0, sig_heading_deg = 0;
	double err_n_m = 0, err_e_m = 0, err_d_m = 0;
	double sig_n_m = 0, sig_e_m = 0, sig_d_m = 0;
	double nees_att = 0, nees_pos = 0;
	double pix_2km = 0;                   // registration error of a point 2 km ahead
	int mode = 0;
	uint32_t reasons = 0;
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

class FusionReplay
{
public:
	// Set up from the recording's bb.config (and bb.sim.scenario) metadata.
	// Returns false with *why when the recording has no configuration.
	bool init(const mcap::Reader &reader, std::string *why);
	void onMessage(const mcap::Message &m);
	FusionReplayResult finish();

	const fusion::Fusion &fusion() const { return *fusion_; }

private:
	void onTruthShip(const uint8_t *data, size_t len);
	void onTruthCamera(const uint8_t *data, size_t len);
	void onTruthObjects(const uint8_t *data, size_t len);

	Config cfg_;
	std::unique_ptr<fusion::Fusion> fusion_;
	std::unique_ptr<WorldFrame> world_;
	ingest::SampleSink sink_;
	std::map<uint16_t, ingest::NmeaSampler> nmea_;       // by channel id
	std::map<uint16_t, bb_imu_timestamper> imu_;         // by channel id
	std::map<uint16_t, int> truth_kind_;                 // by channel id
	std::vector<bb_imu_sample> imu_buf_;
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
};

// Summary statistics of a series, for the report and the tests.
struct ErrorStats {
	double rms = 0, p95 = 0, max = 0;
	size_t n = 0;
};
ErrorStats errorStats(const std::vector<double> &v);

} // namespace bb::app
