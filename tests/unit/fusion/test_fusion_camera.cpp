// SPDX-License-Identifier: MIT
// The camera as a sensor (docs/FUSION.md, "The camera as a sensor"): the
// sample voyage replayed through the box's path with the dissertation's
// idealised camera (§7.3.2: detections and horizon from the simulator's
// truth with noise; eval::OracleVision), the installation's camera
// mounting wrong by a degree. Measured: the mounting's estimate against
// the simulator's, the buoys' registration, its honesty; and that without
// camera aiding the same error stays (the test can fail).
#include "fusion_sim_util.h"

#include <bb/core/frames.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

namespace {

using bb::eval::FusionReplayResult;

struct CameraRun {
	FusionReplayResult r;
	double first_s = NAN; // of the first sample with a mounting sigma below its prior
};

// The sample voyage with the mounting's error in its recorded installation,
// replayed with the oracle camera (or none).
CameraRun runSample(const char *error_deg, bool aiding, bool set2 = false, int seed = -1)
{
	std::string yaml = bb::test::readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/sample-voyage.yaml");
	yaml = std::regex_replace(yaml, std::regex("    jpeg_quality: 85\n"),
				  std::string("    jpeg_quality: 85\n    config_error_deg: ") + error_deg + "\n");
	if (set2) {
		// The dissertation's parameter set 2 (spec 4.3): IMU set 2, GNSS
		// 10 m, heading 5 degrees.
		yaml = std::regex_replace(yaml, std::regex("  noise: set1\n"), "  noise: set2\n");
		yaml = std::regex_replace(yaml, std::regex("  horizontal_sigma_m: 1.0\n"), "  horizontal_sigma_m: 10.0\n");
		yaml = std::regex_replace(yaml, std::regex("  sigma_deg: 1.0\n"), "  sigma_deg: 5.0\n");
	}
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::sim::loadScenarioString(yaml, "sample-voyage", s, errors), 0)
		<< (errors.empty() ? "" : errors[0].format());
	if (seed >= 0)
		s.seed = (uint64_t)seed;
	const std::string out = "/tmp/bb-fusion-camera-" + std::to_string(getpid()) + ".mcap";
	bb::sim::SimOptions o;
	o.out_path = out;
	o.scenario_text = yaml;
	o.scenario_path = "sample-voyage";
	o.render = false;
	bb::sim::SimStats st;
	std::ostringstream log;
	EXPECT_EQ(bb::sim::runSimulation(s, o, &st, log), 0) << log.str();
	bb::mcap::Reader reader;
	CameraRun run;
	if (reader.open(out) < 0) {
		ADD_FAILURE() << "cannot open " << out;
		return run;
	}
	bb::eval::OracleVision oracle;
	oracle.enabled = aiding;
	oracle.sigma_px = 0.5;
	oracle.horizon_sigma_deg = 0.05;
	std::string why;
	EXPECT_EQ(bb::eval::evaluateRecording(reader, &run.r, &why, oracle,
					      [aiding](bb::Config &c) {
						      c.fusion.camera.enabled = aiding;
						      c.vision.enabled = aiding;
						      // The simulator's aids are where the chart has
						      // them; their height is the box's default.
						      c.vision.mark_position_sigma_m = 0.3;
					      }),
		  0)
		<< why;
	unlink(out.c_str());
	for (const auto &x : run.r.series)
		if (std::isnan(run.first_s) && x.sig_mount_deg[2] > 0 && x.sig_mount_deg[2] < 1.9) {
			run.first_s = x.t_s;
			break;
		}
	return run;
}

std::vector<double> buoysAfter(const FusionReplayResult &r, double t0_s)
{
	std::vector<double> px;
	for (const auto &g : r.registration)
		if (g.t_s >= t0_s)
			px.push_back(g.err_px);
	return px;
}

} // namespace

TEST(FusionCamera, MountingYawErrorIsEstimatedAndTheBuoysRegister)
{
	// 1 degree of yaw in the installation: every symbol 17 px off at
	// f = 1000 px.
	const CameraRun with = runSample("[0, 0, 1.0]", true);
	const CameraRun without = runSample("[0, 0, 1.0]", false);
	ASSERT_TRUE(with.r.has_truth);
	ASSERT_FALSE(std::isnan(with.first_s)) << "the camera never updated the mounting";
	const auto &end = with.r.series.back();
	std::printf("mounting error at %.0f s: roll %.3f pitch %.3f yaw %.3f deg (sigma %.3f %.3f %.3f); "
		    "camera marks fused %llu of %llu, horizon %llu of %llu\n",
		    end.t_s, end.err_mount_deg[0], end.err_mount_deg[1], end.err_mount_deg[2], end.sig_mount_deg[0],
		    end.sig_mount_deg[1], end.sig_mount_deg[2], (unsigned long long)with.r.status.camera_marks.fused,
		    (unsigned long long)with.r.status.camera_marks.received,
		    (unsigned long long)with.r.status.horizon.fused, (unsigned long long)with.r.status.horizon.received);
	// Within 0.1 degree by two minutes after the first camera update, and
	// honest: inside 3 sigma on every axis at every sample after 30 s.
	int outside = 0, n = 0;
	double worst_yaw_late = 0;
	for (const auto &x : with.r.series) {
		if (x.t_s < with.first_s + 30)
			continue;
		n++;
		for (int k = 0; k < 3; k++)
			outside += std::fabs(x.err_mount_deg[k]) > 3 * x.sig_mount_deg[k];
		if (x.t_s >= with.first_s + 100)
			worst_yaw_late = std::max(worst_yaw_late, std::fabs(x.err_mount_deg[2]));
	}
	std::printf("mounting: %d of %d axis-samples outside 3 sigma; |yaw error| after %.0f s: max %.3f deg\n",
		    outside, 3 * n, with.first_s + 100, worst_yaw_late);
	EXPECT_GT(n, 100);
	EXPECT_LE(outside, 3 * n / 100) << "the mounting's sigma is not honest";
	EXPECT_LE(worst_yaw_late, 0.1);
	EXPECT_LE(std::fabs(end.err_mount_deg[2]), 0.1);

	const bb::eval::ErrorStats b = bb::eval::errorStats(buoysAfter(with.r, 60));
	const bb::eval::ErrorStats b0 = bb::eval::errorStats(buoysAfter(without.r, 60));
	std::printf("buoys in view after 60 s: with the camera %.2f px RMS, %.2f max (%zu); without %.2f RMS, %.2f max\n",
		    b.rms, b.max, b.n, b0.rms, b0.max);
	EXPECT_LE(b.rms, 2.0);
	EXPECT_LE(b.max, 6.0);
	// Without aiding the degree stays where the installer left it.
	EXPECT_GT(b0.rms, 10.0);
	EXPECT_EQ(without.r.status.camera_marks.fused, 0u);
}

TEST(FusionCamera, SetTwoSensorsTheTwoKilometrePoint)
{
	// Set 2 (GNSS 10 m, heading 5 degrees, the consumer IMU), the mounting
	// as installed: the 2 km point after 60 s, over three seeds, with the
	// camera against without. Worst seed reported as well as the mean.
	double worst_with = 0, worst_without = 0, sum_with = 0, sum_without = 0;
	for (int seed = 1; seed <= 3; seed++) {
		const CameraRun with = runSample("[0, 0, 0]", true, true, seed);
		const CameraRun without = runSample("[0, 0, 0]", false, true, seed);
		std::vector<double> a, b;
		for (const auto &x : with.r.series)
			if (x.t_s >= 60 && std::isfinite(x.pix_2km))
				a.push_back(x.pix_2km);
		for (const auto &x : without.r.series)
			if (x.t_s >= 60 && std::isfinite(x.pix_2km))
				b.push_back(x.pix_2km);
		const bb::eval::ErrorStats sa = bb::eval::errorStats(a), sb = bb::eval::errorStats(b);
		std::printf("set 2, seed %d: 2 km point %.2f px RMS, %.2f max with the camera; %.2f RMS, %.2f max without\n",
			    seed, sa.rms, sa.max, sb.rms, sb.max);
		worst_with = std::max(worst_with, sa.max);
		worst_without = std::max(worst_without, sb.max);
		sum_with += sa.rms / 3;
		sum_without += sb.rms / 3;
	}
	std::printf("set 2: mean RMS %.2f px with, %.2f without; worst max %.2f with, %.2f without\n", sum_with,
		    sum_without, worst_with, worst_without);
	EXPECT_LE(worst_with, 8.0);
	EXPECT_LT(sum_with, sum_without);
}
