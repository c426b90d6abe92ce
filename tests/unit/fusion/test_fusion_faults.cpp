// SPDX-License-Identifier: MIT
// Fault injection from the simulator: what the filter does when a sensor
// lies, stops or thins out. Each test checks the output stays right (or says
// it is not) and that the fault is counted and shown in the status.
#include "fusion_sim_util.h"

#include <bb/fusion/fusion.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace bb;
using namespace bb::test;

namespace {

bool anyReason(const eval::FusionReplayResult &r, double from_s, double to_s, uint32_t reason)
{
	for (const eval::FusionErrorSample &x : r.series)
		if (x.t_s >= from_s && x.t_s < to_s && (x.reasons & reason))
			return true;
	return false;
}

const eval::FusionErrorSample &at(const eval::FusionReplayResult &r, double t_s)
{
	auto it = std::lower_bound(r.series.begin(), r.series.end(), t_s,
				   [](const eval::FusionErrorSample &x, double t) { return x.t_s < t; });
	return it == r.series.end() ? r.series.back() : *it;
}

} // namespace

TEST(FusionFaults, GnssOutage60s)
{
	VoyageSpec v;
	v.duration_s = 240;
	v.gnss_extra = "  outages: [{start_s: 100, duration_s: 60}]\n";
	const eval::FusionReplayResult r = runVoyage(v, "outage");
	// Coasting on the IMU: the error stays inside the (growing) 3 sigma.
	const eval::FusionErrorSample &end = at(r, 159.5), &before = at(r, 99);
	std::printf("outage: horizontal error %.2f m, sigma %.2f/%.2f m after 60 s (before: %.2f m)\n", horiz(end),
		    end.sig_n_m, end.sig_e_m, before.sig_n_m);
	EXPECT_GT(end.sig_n_m, 1.5 * before.sig_n_m);
	EXPECT_LT(std::fabs(end.err_n_m), 3 * end.sig_n_m);
	EXPECT_LT(std::fabs(end.err_e_m), 3 * end.sig_e_m);
	EXPECT_LT(horiz(end), 20.0);
	EXPECT_TRUE(anyReason(r, 105, 160, fusion::kReasonNoGnss));
	EXPECT_FALSE(anyReason(r, 180, 240, fusion::kReasonNoGnss));
	// Attitude does not suffer from the outage.
	EXPECT_LE(maxAbs(values(r, 100, 240, [](auto &x) { return x.err_heading_deg; })), 0.3);
	EXPECT_LE(rms(values(r, 200, 240, horiz)), 1.5);
}

TEST(FusionFaults, GnssJump100m5sIsRejected)
{
	VoyageSpec v;
	v.duration_s = 200;
	v.gnss_extra = "  jumps: [{start_s: 120, duration_s: 5, east_m: 100, north_m: 0}]\n";
	const eval::FusionReplayResult r = runVoyage(v, "jump");
	std::printf("jump: %llu fixes rejected, max horizontal error %.2f m during the jump\n",
		    (unsigned long long)r.status.gnss.rejected,
		    maxAbs(values(r, 119, 130, horiz)));
	EXPECT_GE(r.status.gnss.rejected, 20u); // 5 s at 5 Hz
	EXPECT_EQ(r.status.gnss_resets, 0u);
	EXPECT_LT(maxAbs(values(r, 119, 135, horiz)), 3.0);
	// The jump parts from the inertial motion: GNSS SUSPECT while it lasts
	// and until the fixes agree again (consistency_recover_s), then fused.
	EXPECT_GE(r.status.gnss_suspect_events, 1u);
	EXPECT_TRUE(anyReason(r, 121, 126, fusion::kReasonGnssSuspect));
	EXPECT_FALSE(anyReason(r, 140, 200, fusion::kReasonGnssRejected | fusion::kReasonGnssSuspect));

}

TEST(FusionFaults, FrozenHeadingSensorIsDetected)
{
	VoyageSpec v;
	v.duration_s = 200;
	// A 45 degree turn to port from about 90 s; the compass freezes in it.
	v.route = "    - {east_m: -200, north_m: 592.3, speed_kn: 12}\n"
		  "    - {east_m: 400, north_m: 592.3, speed_kn: 12}\n"
		  "    - {east_m: 1400, north_m: 1592.3, speed_kn: 12}\n";
	v.heading_extra = "  freezes: [{start_s: 100, duration_s: 20}]\n";
	const eval::FusionReplayResult r = runVoyage(v, "freeze");
	std::printf("freeze: %llu headings rejected as frozen; max heading error %.3f deg in the freeze\n",
		    (unsigned long long)r.status.heading.frozen,
		    maxAbs(values(r, 100, 125, [](auto &x) { return x.err_heading_deg; })));
	EXPECT_GT(r.status.heading.frozen, 100u);
	EXPECT_TRUE(anyReason(r, 100, 122, fusion::kReasonHeadingFrozen));
	EXPECT_LT(maxAbs(values(r, 100, 200, [](auto &x) { return x.err_heading_deg; })), 0.5);
}

TEST(FusionFaults, ImuGap1s)
{
	VoyageSpec v;
	v.duration_s = 200;
	v.imu_extra = "  gaps: [{start_s: 120, duration_s: 1}]\n";
	const eval::FusionReplayResult r = runVoyage(v, "imugap");
	EXPECT_GE(r.status.imu_gaps, 1u);
	EXPECT_TRUE(anyReason(r, 120, 123, fusion::kReasonImuGap));
	// Half a second into the gap the IMU counts as lost: roll and pitch
	// are then unknown, and the output says so with its sigma.
	EXPECT_TRUE(anyReason(r, 120.5, 121, fusion::kReasonNoImu));
	for (const eval::FusionErrorSample &x : r.series) {
		if (x.t_s < 119 || x.t_s > 123)
			continue;
		EXPECT_LT(std::fabs(x.err_roll_deg), 3 * x.sig_roll_deg) << x.t_s;
		EXPECT_LT(std::fabs(x.err_heading_deg), 3 * x.sig_heading_deg + 0.05) << x.t_s;
	}
	// The filter integrated across the gap (no new alignment): right away
	// as good as before.
	EXPECT_LT(maxAbs(values(r, 121.2, 200, [](auto &x) { return x.err_roll_deg; })), 0.05);
	EXPECT_LT(maxAbs(values(r, 121.2, 200, [](auto &x) { return x.err_heading_deg; })), 0.3);
	EXPECT_LT(maxAbs(values(r, 121.2, 200, horiz)), 3.0);
}

TEST(FusionFaults, HeadingAt1Hz)
{
	VoyageSpec v;
	v.heading_rate_hz = 1;
	const eval::FusionReplayResult r = runVoyage(v, "hdg1hz");
	const double h = rms(values(r, 60, 1e9, [](auto &x) { return x.err_heading_deg; }));
	std::printf("heading at 1 Hz: %.3f deg RMS\n", h);
	EXPECT_LT(h, 0.3);
	EXPECT_EQ(r.status.mode, fusion::FusionMode::kAligned) << fusion::reasonsText(r.status.reasons);
}

TEST(FusionFaults, NoImu)
{
	VoyageSpec v;
	v.duration_s = 120;
	v.imu_enabled = false;
	const eval::FusionReplayResult r = runVoyage(v, "noimu");
	ASSERT_GT(r.series.size(), 1000u);
	EXPECT_EQ(r.status.mode, fusion::FusionMode::kDegraded);
	EXPECT_TRUE(r.status.reasons & fusion::kReasonNoImu);
	// Heading from the compass alone (1 degree noise), position from GNSS.
	EXPECT_LT(rms(values(r, 10, 1e9, [](auto &x) { return x.err_heading_deg; })), 1.5);
	EXPECT_LT(rms(values(r, 10, 1e9, horiz)), 3.0);
	// And it says that roll and pitch are unknown: 2 degrees 1-sigma.
	EXPECT_GT(r.series.back().sig_roll_deg, 1.0);
}
