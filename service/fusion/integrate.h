// SPDX-License-Identifier: MIT
// Internal to bb_fusion: the filter's step from one IMU sample to the next,
// shared by the delayed filter (delay_queue.cpp) and the prediction to a
// frame's time (pose.cpp), so that both integrate a gap the same way.
#pragma once

#include "fusion_util.h"

#include <bb/fusion/nav_state.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace bb::fusion {

// Integrate from s.t_ns to t1_ns, from the readings (acc0, gyr0) at s.t_ns to
// (acc1, gyr1) at t1_ns, each step with the readings interpolated to its
// middle, and propagate the covariance with predict(s, inc) after each
// mechanization. Across a gap (longer than gap_s) in steps of at most 10 ms;
// after each inner step `between` is called so that measurements of the gap
// are fused at their time. Returns the number of steps.
template <class Predict, class Between>
int integrate(NavState &s, GravityModel &g, double gap_s, const Eigen::Vector3d &acc0, const Eigen::Vector3d &gyr0,
	      const Eigen::Vector3d &acc1, const Eigen::Vector3d &gyr1, uint64_t t1_ns, Predict predict, Between between)
{
	const double dt = sec(t1_ns, s.t_ns);
	if (dt <= 0)
		return 0;
	const int steps = dt > gap_s ? (int)std::ceil(dt / 0.01) : 1;
	const uint64_t t0 = s.t_ns;
	for (int k = 1; k <= steps; k++) {
		const double a = (double)k / steps;
		// The readings at the middle of the step: a chip's sample is the
		// rate at its time stamp, and integrating the step that ends at it
		// with its value alone put the attitude half a sample period late
		// (2.5 ms at 200 Hz: 0.026 degrees when rolling 10 degrees in 6 s,
		// six times the filter's roll sigma; the envelope's roll10-6s cell).
		const double m = (k - 0.5) / steps;
		const Eigen::Vector3d acc = (1 - m) * acc0 + m * acc1;
		const Eigen::Vector3d gyr = (1 - m) * gyr0 + m * gyr1;
		const ImuIncrement inc = mechanize(s, acc, gyr, dt / steps, g);
		s.t_ns = k == steps ? t1_ns : t0 + (uint64_t)std::llround(a * dt * 1e9);
		predict(s, inc);
		if (k < steps)
			between(s.t_ns);
	}
	return steps;
}

} // namespace bb::fusion
