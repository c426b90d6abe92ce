// SPDX-License-Identifier: MIT
// What an IMU gap's interpolated readings may miss. Across a gap the filter
// integrates readings interpolated linearly between the samples on either
// side (integrate.h); what the ship did in between is unknown by the
// curvature of its motion, and that is what the covariance must grow by
// (delay_queue.cpp, pose.cpp).
//
// Tracked over the last seconds (exponentially weighted, 10 s): the spread
// about the mean of the angular rate (chip axes) and of its derivative, and
// of the kinematic acceleration (ECEF, gravity removed: the velocity's, not
// the accelerometers', which in a seaway vary mostly with the tilt that the
// attitude's growth already covers). A motion of angular frequency W
// deviates from a straight line over a gap g by up to W^2 x g^2 / 8, where
// x is its spread; W is estimated as the ratio of the spreads of the rate's
// derivative and the rate (sensor noise makes it larger: conservative), and
// the deviation is never taken as more than the spread itself. Rolling 2
// degrees in 12 s, a 3 s gap gives 0.46 degrees of roll sigma (the
// interpolation was 0.41 off in the simulator), a 0.5 s gap 0.002.
#pragma once

#include <bb/fusion/error_state.h>

#include <Eigen/Core>

#include <algorithm>

namespace bb::fusion {

class MotionSpread
{
public:
	static constexpr double kWindow_s = 10.0;
	static constexpr double kRateSmoothing_s = 0.05;

	void add(const Eigen::Vector3d &accel_e_m_s2, const Eigen::Vector3d &gyro_rad_s, double dt_s)
	{
		if (n_++ == 0) {
			mean_a_ = accel_e_m_s2;
			mean_g_ = smooth_g_ = gyro_rad_s;
			return;
		}
		const double a = std::min(dt_s / kWindow_s, 1.0);
		step(accel_e_m_s2, a, &mean_a_, &var_a_);
		step(gyro_rad_s, a, &mean_g_, &var_g_);
		const Eigen::Vector3d prev = smooth_g_;
		smooth_g_ += std::min(dt_s / kRateSmoothing_s, 1.0) * (gyro_rad_s - smooth_g_);
		step((smooth_g_ - prev) / dt_s, a, &mean_dg_, &var_dg_);
	}

	// The 1-sigma deviation from the interpolation over a gap of gap_s:
	// angular rate per chip axis, kinematic acceleration per ECEF axis.
	Eigen::Vector3d gapRateSigma(double gap_s) const
	{
		Eigen::Vector3d s;
		for (int i = 0; i < 3; i++)
			s[i] = deviation(var_g_[i], w2(i), gap_s);
		return s;
	}
	Eigen::Vector3d gapAccelSigma(double gap_s) const
	{
		const double w2max = std::max({w2(0), w2(1), w2(2)});
		Eigen::Vector3d s;
		for (int i = 0; i < 3; i++)
			s[i] = deviation(var_a_[i], w2max, gap_s);
		return s;
	}

private:
	static void step(const Eigen::Vector3d &x, double a, Eigen::Vector3d *mean, Eigen::Vector3d *var)
	{
		const Eigen::Vector3d d = x - *mean;
		*mean += a * d;
		*var = (1 - a) * (*var + a * d.cwiseProduct(d));
	}
	// The squared angular frequency of the motion about chip axis i.
	double w2(int i) const { return var_g_[i] > 0 ? var_dg_[i] / var_g_[i] : 0.0; }
	static double deviation(double var, double w2, double gap_s)
	{
		const double s = std::sqrt(var);
		return std::min(s, w2 * s * gap_s * gap_s / 8.0);
	}

	long n_ = 0;
	Eigen::Vector3d mean_a_ = Eigen::Vector3d::Zero(), var_a_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d mean_g_ = Eigen::Vector3d::Zero(), var_g_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d smooth_g_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d mean_dg_ = Eigen::Vector3d::Zero(), var_dg_ = Eigen::Vector3d::Zero();
};

// The growth of one gap, worked out once when it is found: after step k
// (1, 2, ...) of dt_s the attitude and velocity errors of the interpolated
// readings grow linearly with the time since the gap began (the rate is off
// by about the same amount throughout, not by fresh white noise each step),
// so step k adds (2k - 1) dt^2 times the deviation's variance: k^2 dt^2 in
// all after k steps.
class GapGrowth
{
public:
	GapGrowth(const MotionSpread &m, double gap_s)
		: rate_var_(m.gapRateSigma(gap_s).cwiseAbs2()), accel_var_(m.gapAccelSigma(gap_s).cwiseAbs2())
	{
	}

	void step(Covariance &P, const Eigen::Matrix3d &R_e_i, double dt_s)
	{
		const double f = (2.0 * ++k_ - 1.0) * dt_s * dt_s;
		P.block<3, 3>(kAtt, kAtt) += f * R_e_i * rate_var_.asDiagonal() * R_e_i.transpose();
		P.block<3, 3>(kVel, kVel) += f * accel_var_.asDiagonal();
	}

private:
	Eigen::Vector3d rate_var_, accel_var_;
	int k_ = 0;
};

} // namespace bb::fusion
