// SPDX-License-Identifier: MIT
// Scale factors against the datasheet and SI conversion against the model's
// motion profile, in the chip's own axes.
#include "imu_harness.h"

#include <bb/icm42688.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using bb::test::Harness;

TEST(ImuScale, MatchesDatasheetSensitivity)
{
	// Datasheet table 1/2: sensitivity scale factor in LSB/g and LSB/dps.
	const double g = 9.80665, dps = M_PI / 180;
	EXPECT_DOUBLE_EQ(g / bb_icm42688_accel_lsb_m_s2(2), 16384);
	EXPECT_DOUBLE_EQ(g / bb_icm42688_accel_lsb_m_s2(4), 8192); // 1 g at +-4 g = 8192 counts
	EXPECT_DOUBLE_EQ(g / bb_icm42688_accel_lsb_m_s2(8), 4096);
	EXPECT_DOUBLE_EQ(g / bb_icm42688_accel_lsb_m_s2(16), 2048);
	EXPECT_NEAR(dps / bb_icm42688_gyro_lsb_rad_s(2000), 16.4, 0.02);
	EXPECT_NEAR(dps / bb_icm42688_gyro_lsb_rad_s(1000), 32.8, 0.04);
	EXPECT_NEAR(dps / bb_icm42688_gyro_lsb_rad_s(500), 65.5, 0.1);
	EXPECT_NEAR(dps / bb_icm42688_gyro_lsb_rad_s(250), 131, 0.1);
	EXPECT_NEAR(dps / bb_icm42688_gyro_lsb_rad_s(125), 262, 0.2);
	EXPECT_NEAR(bb_icm42688_temp_c(0), 25.0, 1e-9);
	EXPECT_NEAR(bb_icm42688_temp_c(12), 25.0 + 12 / 2.07, 1e-9);
}

namespace {

// Distinct values per axis, so a swapped or sign-flipped axis shows up.
void axisMotion(void *, uint64_t t_ns, double a[3], double w[3])
{
	const double t = (double)t_ns * 1e-9;
	a[0] = 1.0 + 2.0 * std::sin(2 * M_PI * 0.5 * t);
	a[1] = -3.0;
	a[2] = -9.80665;
	w[0] = 0.2 * std::sin(2 * M_PI * 0.3 * t);
	w[1] = -0.4;
	w[2] = 0.6;
}

struct RangeCase {
	int accel_g, gyro_dps, odr_hz;
};

class ImuSi : public ::testing::TestWithParam<RangeCase>
{
};

} // namespace

TEST_P(ImuSi, SamplesEqualTheMotionProfile)
{
	// GIVEN a chip moving with a known profile at the given ranges
	const RangeCase rc = GetParam();
	Harness h(40, axisMotion);
	h.params.cfg.accel_range_g = rc.accel_g;
	h.params.cfg.gyro_range_dps = rc.gyro_dps;
	h.params.cfg.odr_hz = rc.odr_hz;
	ASSERT_TRUE(h.start());
	const size_t first_truth = h.model.ntruth_at_flush;
	// WHEN it runs for 3 s
	// polled at 20 ms +- half a period: reads not phase-locked to the samples
	h.runUntil(h.t_ns + 3000000000ull, 20000000ull, 500000000 / rc.odr_hz);
	ASSERT_GT(h.samples.size(), (size_t)(2.5 * rc.odr_hz));
	const double lsb_a = bb_icm42688_accel_lsb_m_s2(rc.accel_g), lsb_g = bb_icm42688_gyro_lsb_rad_s(rc.gyro_dps);
	// THEN every sample is the profile at its chip sample (matched by seq:
	// no loss here), within half a count, and its time within a period
	const size_t base = first_truth;
	const uint32_t seq0 = h.samples.front().hdr.seq;
	for (const bb_imu_sample &s : h.samples) {
		ASSERT_LT(base + (s.hdr.seq - seq0), h.model.ntruth);
		const icm_model_truth &tr = h.model.truth[base + (s.hdr.seq - seq0)];
		ASSERT_LT(std::llabs((long long)tr.t_ns - (long long)s.hdr.t_meas_ns), 1000000000 / rc.odr_hz);
		for (int i = 0; i < 3; i++) {
			EXPECT_NEAR(s.accel_m_s2[i], tr.accel_m_s2[i], 0.5 * lsb_a + 1e-5) << i;
			EXPECT_NEAR(s.gyro_rad_s[i], tr.gyro_rad_s[i], 0.5 * lsb_g + 1e-6) << i;
		}
		EXPECT_NEAR(s.temp_c, 31.0, 0.5);
		EXPECT_EQ(s.hdr.flags & BB_SAMPLE_VALID, BB_SAMPLE_VALID);
		EXPECT_EQ(s.hdr.flags & BB_SAMPLE_CLIPPED, 0);
	}
}

INSTANTIATE_TEST_SUITE_P(Ranges, ImuSi,
			 ::testing::Values(RangeCase{2, 125, 100}, RangeCase{4, 500, 200}, RangeCase{8, 1000, 500},
					   RangeCase{16, 2000, 1000}));

TEST(ImuSiClip, SaturationIsFlagged)
{
	// GIVEN 3 g of specific force on a +-2 g range
	Harness h(0, [](void *, uint64_t, double a[3], double w[3]) {
		a[0] = 3 * 9.80665;
		a[1] = a[2] = 0;
		w[0] = w[1] = w[2] = 0;
	});
	h.params.cfg.accel_range_g = 2;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 200000000ull, 20000000ull);
	ASSERT_FALSE(h.samples.empty());
	// THEN the samples say so and hold the full-scale value
	for (const bb_imu_sample &s : h.samples) {
		EXPECT_TRUE(s.hdr.flags & BB_SAMPLE_CLIPPED);
		EXPECT_NEAR(s.accel_m_s2[0], 2 * 9.80665, 0.01);
	}
}
