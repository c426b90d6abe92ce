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

// The targets are for the sensors, not for one noise realisation:
// a 300 s voyage holds only five correlation times of the GNSS error, and
// one run's RMS scatters by tens of percent. So each set runs over several
// seeds and the mean of the per-run RMS is held to the target.
#ifdef BB_TEST_SLOW_BUILD
constexpr int kSeeds = 2;
#else
constexpr int kSeeds = 6;
#endif

struct Rms {
	double roll = 0, pitch = 0, heading = 0, horizontal = 0, px2km = 0, px2km_max = 0, buoys = 0;
};

Rms meanOverSeeds(const char *file, const char *what, int first_seed)
{
	const std::string yaml = readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/" + file);
	Rms m;
	for (int k = 0; k < kSeeds; k++) {
		const eval::FusionReplayResult r = runVoyageYaml(yaml, what, first_seed + k);
		Rms x;
		x.roll = rms(values(r, kSettle, 1e9, [](auto &v) { return v.err_roll_deg; }));
		x.pitch = rms(values(r, kSettle, 1e9, [](auto &v) { return v.err_pitch_deg; }));
		x.heading = rms(values(r, kSettle, 1e9, [](auto &v) { return v.err_heading_deg; }));
		x.horizontal = rms(values(r, kSettle, 1e9, horiz));
		x.px2km = rms(values(r, kSettle, 1e9, [](auto &v) { return v.pix_2km; }));
		x.px2km_max = maxAbs(values(r, kSettle, 1e9, [](auto &v) { return v.pix_2km; }));
		std::vector<double> px;
		for (const eval::RegistrationSample &g : r.registration)
			if (g.t_s >= kSettle)
				px.push_back(g.err_px);
		x.buoys = rms(px);
		std::printf("%s seed %d: roll %.4f pitch %.4f heading %.4f deg, horizontal %.3f m, 2 km %.2f px RMS "
			    "%.2f max, buoys %.2f px\n",
			    what, first_seed + k, x.roll, x.pitch, x.heading, x.horizontal, x.px2km, x.px2km_max, x.buoys);
		EXPECT_GT(r.series.size(), 2500u);
		EXPECT_EQ(r.status.gnss.late + r.status.heading.late, 0u);
		m.roll += x.roll / kSeeds;
		m.pitch += x.pitch / kSeeds;
		m.heading += x.heading / kSeeds;
		m.horizontal += x.horizontal / kSeeds;
		m.px2km += x.px2km / kSeeds;
		m.px2km_max = std::max(m.px2km_max, x.px2km_max);
		m.buoys += x.buoys / kSeeds;
	}
	std::printf("%s, mean of %d seeds: roll %.4f pitch %.4f heading %.4f deg, horizontal %.3f m, 2 km %.2f px RMS "
		    "(worst %.2f), buoys %.2f px\n",
		    what, kSeeds, m.roll, m.pitch, m.heading, m.horizontal, m.px2km, m.px2km_max, m.buoys);
	return m;
}

} // namespace

TEST(FusionTargets, Set1)
{
	const Rms m = meanOverSeeds("paranagua-sim.yaml", "set 1", 6);
	EXPECT_LE(m.roll, 0.05);
	EXPECT_LE(m.pitch, 0.05);
	EXPECT_LE(m.heading, 0.1);
	EXPECT_LE(m.horizontal, 1.0);
	EXPECT_LE(m.px2km_max, 5.0); // the dissertation's 5 px at 2 km, every frame of every run
	EXPECT_LE(m.buoys, 5.0);
}

TEST(FusionTargets, Set2)
{
	const Rms m = meanOverSeeds("paranagua-sim-set2.yaml", "set 2", 6);
	EXPECT_LE(m.roll, 0.3);
	EXPECT_LE(m.pitch, 0.3);
	EXPECT_LE(m.heading, 0.5);
	EXPECT_LE(m.px2km, 20.0);
}
