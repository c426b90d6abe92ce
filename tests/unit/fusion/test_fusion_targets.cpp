// SPDX-License-Identifier: MIT
// The filter against the simulator's truth on the dissertation's sensor sets
// (issue targets: set 1 roll/pitch RMS <= 0.05 deg, heading <= 0.1 deg,
// horizontal <= 1 m, <= 5 px at 2 km; set 2 roll/pitch <= 0.3 deg, heading
// <= 0.5 deg, <= 20 px). "Settled": after the first 60 s.
#include "fusion_sim_util.h"

#include <gtest/gtest.h>

using namespace bb;
using namespace bb::test;

namespace {

constexpr double kSettle = 60;

void report(const app::FusionReplayResult &r, const char *what)
{
	std::printf("%s: roll %.4f pitch %.4f heading %.4f deg RMS, horizontal %.3f m RMS, 2 km %.2f px RMS "
		    "%.2f px max (settled)\n",
		    what, rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_roll_deg; })),
		    rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_pitch_deg; })),
		    rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_heading_deg; })),
		    rms(values(r, kSettle, 1e9, horiz)), rms(values(r, kSettle, 1e9, [](auto &x) { return x.pix_2km; })),
		    maxAbs(values(r, kSettle, 1e9, [](auto &x) { return x.pix_2km; })));
}

} // namespace

TEST(FusionTargets, Set1)
{
	const app::FusionReplayResult r =
		runVoyageYaml(readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/paranagua-sim.yaml"), "set1");
	report(r, "set 1");
	ASSERT_GT(r.series.size(), 2500u);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_roll_deg; })), 0.05);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_pitch_deg; })), 0.05);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_heading_deg; })), 0.1);
	EXPECT_LE(rms(values(r, kSettle, 1e9, horiz)), 1.0);
	EXPECT_LE(maxAbs(values(r, kSettle, 1e9, [](auto &x) { return x.pix_2km; })), 5.0);
	// The buoys in view, projected with the fused and with the true camera.
	ASSERT_FALSE(r.registration.empty());
	std::vector<double> px;
	for (const app::RegistrationSample &g : r.registration)
		if (g.t_s >= kSettle)
			px.push_back(g.err_px);
	EXPECT_LE(rms(px), 5.0);
	EXPECT_EQ(r.status.mode, fusion::FusionMode::kAligned) << fusion::reasonsText(r.status.reasons);
	EXPECT_EQ(r.status.gnss.late + r.status.heading.late, 0u);
}

TEST(FusionTargets, Set2)
{
	const app::FusionReplayResult r = runVoyageYaml(
		readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/paranagua-sim-set2.yaml"), "set2");
	report(r, "set 2");
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_roll_deg; })), 0.3);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_pitch_deg; })), 0.3);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.err_heading_deg; })), 0.5);
	EXPECT_LE(rms(values(r, kSettle, 1e9, [](auto &x) { return x.pix_2km; })), 20.0);
}
