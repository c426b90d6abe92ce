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

// Integrate from s.t_ns to t1_ns, ending with the readings (acc1, gyr1), and
// propagate the covariance with predict(s, inc) after each mechanization.
// Across a gap (longer than gap_s) in steps of at most 10 ms with readings
// interpolated from the previous ones (acc0, gyr0); after each inner step
// `between` is called so that measurements of the gap are fused at their
// time. Returns the number of steps.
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
		const Eigen::Vector3d acc = steps == 1 ? acc1 : Eigen::Vector3d((1 - a) * acc0 + a * acc1);
		const Eigen::Vector3d gyr = steps == 1 ? gyr1 : Eigen::Vector3d((1 - a) * gyr0 + a * gyr1);
		const ImuIncrement inc = mechanize(s, acc, gyr, dt / steps, g);
		s.t_ns = k == steps ? t1_ns : t0 + (uint64_t)std::llround(a * dt * 1e9);
		predict(s, inc);
		if (k < steps)
			between(s.t_ns);
	}
	return steps;
}

} // namespace bb::fusion
