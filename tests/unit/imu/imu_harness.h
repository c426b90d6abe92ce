// SPDX-License-Identifier: MIT
// Test harness: the driver on the register model, with the test's clock.
#pragma once

#include "icm42688_model.h"

#include <bb/imu.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace bb::test {

// A gentle ship-like motion: roll/pitch oscillation plus gravity, in chip axes.
inline void shipMotion(void *, uint64_t t_ns, double a[3], double w[3])
{
	const double t = (double)t_ns * 1e-9;
	a[0] = 0.8 * std::sin(2 * M_PI * 0.1 * t);
	a[1] = -0.5 * std::cos(2 * M_PI * 0.13 * t);
	a[2] = -9.80665 + 0.3 * std::sin(2 * M_PI * 0.7 * t);
	w[0] = 0.05 * std::cos(2 * M_PI * 0.1 * t);
	w[1] = 0.03 * std::sin(2 * M_PI * 0.13 * t);
	w[2] = 0.01;
}

struct Harness {
	icm_model model{};
	bb_i2c_bus bus{};
	bb_imu *imu = nullptr;
	bb_imu_params params{};
	std::vector<bb_imu_sample> samples;
	std::vector<bb_imu_burst> bursts;
	std::vector<int> errors;
	uint64_t t_ns = 0;

	explicit Harness(double ppm = 40, icm_model_motion_fn motion = shipMotion)
	{
		icm_model_init(&model, ppm, motion, nullptr);
		icm_model_bus(&model, &bus);
		bb_imu_params_default(&params);
	}
	~Harness()
	{
		bb_imu_close(imu);
		icm_model_free(&model);
	}
	int open() { return bb_imu_open(&imu, &bus, 0x68, &bb_imu_chip_icm42688, &params); }

	// One poll at t (the model runs up to t first).
	int pollAt(uint64_t t)
	{
		bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
		static bb_imu_burst raw;
		t_ns = t;
		icm_model_advance(&model, t);
		int n = bb_imu_poll(imu, t, out, BB_IMU_MAX_BURST_SAMPLES, &raw);
		if (n < 0)
			errors.push_back(n);
		for (int i = 0; i < n; i++)
			samples.push_back(out[i]);
		if (raw.len)
			bursts.push_back(raw);
		return n;
	}
	// Poll every period_ns until t_end (polling earlier when the driver asks).
	void runUntil(uint64_t t_end, uint64_t period_ns, int64_t jitter_ns = 0, uint32_t seed = 1)
	{
		uint64_t next = t_ns + period_ns;
		while (next <= t_end) {
			uint64_t t = next;
			if (jitter_ns) {
				seed = seed * 1664525u + 1013904223u;
				t += (uint64_t)((int64_t)(seed >> 8) % (2 * jitter_ns + 1) - jitter_ns);
			}
			const uint64_t want = bb_imu_next_poll_ns(imu);
			if (bb_imu_get_state(imu) != BB_IMU_OK && want > t_ns && want < t) {
				pollAt(want);
				continue;
			}
			pollAt(t);
			next += period_ns;
		}
	}
	// Start-up: poll at every "not before" until running.
	bool start(uint64_t t0 = 1000000000ull)
	{
		if (open())
			return false;
		pollAt(t0);
		for (int i = 0; i < 200 && bb_imu_get_state(imu) != BB_IMU_OK; i++)
			pollAt(std::max(bb_imu_next_poll_ns(imu), t_ns + 1000));
		return bb_imu_get_state(imu) == BB_IMU_OK;
	}
};

} // namespace bb::test
