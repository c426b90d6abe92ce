// SPDX-License-Identifier: MIT
// Consistency: over 20 seeds, the normalised estimation error squared of the
// attitude and of the position stays inside the 95 % chi-square bounds. The
// renderer fades symbols on the filter's sigma, so the sigma must be honest.
#include "fusion_sim_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace bb;
using namespace bb::test;

namespace {

// Quantile of chi2(k) (Wilson-Hilferty; within 0.5 % of the table for k >= 10).
double chi2Quantile(double k, double z)
{
	const double a = 2.0 / (9.0 * k);
	return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

} // namespace

TEST(FusionConsistency, Nees20Seeds)
{
	// Under the sanitizers and QEMU a smaller sample (the statistics are
	// the host build's; there the point is that the code runs clean).
#ifdef BB_TEST_SLOW_BUILD
	constexpr int kRuns = 4;
	constexpr double kDuration = 120;
#else
	constexpr int kRuns = 20;
	constexpr double kDuration = 180;
#endif
	constexpr double kSettle = 60;
	// chi2(3 * runs) 2.5 % and 97.5 % quantiles, divided by the runs (20
	// runs: 40.48 and 83.30 in the tables).
	const double kLo = chi2Quantile(3.0 * kRuns, -1.96) / kRuns, kHi = chi2Quantile(3.0 * kRuns, 1.96) / kRuns;
	std::map<long, std::pair<double, double>> sum; // by 0.1 s tick: (attitude, position)
	std::map<long, int> count;
	for (int k = 0; k < kRuns; k++) {
		VoyageSpec v;
		v.seed = 100 + k;
		v.duration_s = kDuration;
		const eval::FusionReplayResult r = runVoyage(v, "nees" + std::to_string(k));
		for (const eval::FusionErrorSample &x : r.series) {
			if (x.t_s < kSettle || !std::isfinite(x.nees_att) || !std::isfinite(x.nees_pos))
				continue;
			const long tick = std::lround(x.t_s * 10);
			sum[tick].first += x.nees_att;
			sum[tick].second += x.nees_pos;
			count[tick]++;
		}
	}
	int n = 0, att_in = 0, pos_in = 0;
	double att_mean = 0, pos_mean = 0;
	for (const auto &[tick, s] : sum) {
		if (count[tick] != kRuns)
			continue;
		const double a = s.first / kRuns, p = s.second / kRuns;
		att_in += a >= kLo && a <= kHi;
		pos_in += p >= kLo && p <= kHi;
		att_mean += a;
		pos_mean += p;
		n++;
	}
	ASSERT_GT(n, 500);
	att_mean /= n;
	pos_mean /= n;
	std::printf("NEES over %d runs: attitude mean %.2f (%.0f %% of epochs in [%.2f, %.2f]), position mean %.2f "
		    "(%.0f %%)\n",
		    kRuns, att_mean, 100.0 * att_in / n, kLo, kHi, pos_mean, 100.0 * pos_in / n);
	EXPECT_GE(att_mean, kLo);
	EXPECT_LE(att_mean, kHi);
	EXPECT_GE(pos_mean, kLo);
	EXPECT_LE(pos_mean, kHi);
	// Epochs are correlated over tens of seconds, so the share inside the
	// bounds scatters around 95 % from one set of seeds to the next.
	EXPECT_GE(att_in, n * 0.75);
	EXPECT_GE(pos_in, n * 0.75);
}
