// SPDX-License-Identifier: MIT
// The delay queue (PX4 EKF2's delayed-state fusion, docs/FUSION.md, 3): the
// filter runs a horizon behind the newest IMU sample, measurements wait
// ordered by their time of validity and are fused when the filter reaches
// that time, and the filter's states, with their covariance, go into the
// pose history for poseAt() in the past. The horizon is not a constant: it
// follows the delays the measurements really arrive with (a 4800 Bd line
// carries a 1 Hz GNSS epoch in 0.6 s), between delay_horizon_s and
// delay_horizon_max_s.
#include <bb/fusion/fusion.h>

#include "error_model.h"
#include "fusion_util.h"
#include "integrate.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace bb::fusion {

namespace {

// The rate around a measurement: up to this many readings on either side,
// within this time (25 ms at 200 Hz).
constexpr int kRateHalfWindow = 5;
constexpr double kRateWindow_s = 0.03;

} // namespace

void Fusion::queueImu(const bb_imu_sample &s)
{
	imu_queue_.push_back(s);
	const uint64_t horizon_ns = (uint64_t)(horizon_s_ * 1e9);
	while (!imu_queue_.empty() && imu_queue_.front().hdr.t_meas_ns + horizon_ns <= newest_imu_ns_) {
		const bb_imu_sample k = imu_queue_.front();
		imu_queue_.pop_front();
		processImu(k);
	}
}

void Fusion::noteDelay(uint64_t t_meas_ns)
{
	// The delay of this measurement behind the IMU, the time the filter
	// must wait for it; the horizon is the largest of the last 60 s with
	// a margin for the jitter of reads (10 % and 50 ms).
	if (newest_imu_ns_ <= t_meas_ns)
		return;
	const double d = sec(newest_imu_ns_, t_meas_ns);
	while (!delays_.empty() && delays_.back().second <= d)
		delays_.pop_back();
	delays_.emplace_back(newest_imu_ns_, d);
	while (delays_.front().first + 60000000000ULL < newest_imu_ns_)
		delays_.pop_front();
	horizon_s_ = std::clamp(delays_.front().second * 1.1 + 0.05, p_.delay_horizon_s, p_.delay_horizon_max_s);
}

void Fusion::queueMeasurement(uint64_t t_ns, const Pending &pd, SensorCounters &c)
{
	noteDelay(t_ns);
	// Older than the filter: its time has passed, it can no longer be fused
	// where it was true. The horizon has grown for the next one (unless
	// this one is later than the largest horizon).
	if (aligned_ && t_ns < x_.t_ns) {
		c.late++;
		if (pd.kind == Pending::kGnss)
			last_gnss_late_ns_ = newest_ns_;
		return;
	}
	pending_.emplace(t_ns, pd);
}

void Fusion::dropUnbridgeable()
{
	// The IMU is away: keep what may still be fused across a short gap,
	// not more.
	const uint64_t keep_ns = (uint64_t)((p_.imu_bridge_s + horizon_s_) * 1e9);
	while (!pending_.empty() && pending_.begin()->first + keep_ns < newest_ns_)
		pending_.erase(pending_.begin());
}

void Fusion::processImu(const bb_imu_sample &s)
{
	const Eigen::Vector3d accel = vec(s.accel_m_s2), gyro = vec(s.gyro_rad_s);
	if (!aligned_) {
		if (tryAlign(s)) {
			last_accel_ = accel;
			last_gyro_ = gyro;
		}
		return;
	}
	const double dt = sec(s.hdr.t_meas_ns, x_.t_ns);
	if (dt <= 0)
		return;
	const bool gap = dt > p_.imu_gap_s;
	if (gap) {
		status_.imu_gaps++;
		last_imu_gap_ns_ = s.hdr.t_meas_ns;
	} else {
		imu_period_s_ = dt;
	}
	const Eigen::Vector3d v0 = x_.v_e_ei_m_s;
	std::optional<GapGrowth> growth; // only across a gap: not per sample
	if (gap)
		growth.emplace(motion_, dt);
	integrate(
		x_, gravity_, p_.imu_gap_s, last_accel_, last_gyro_, accel, gyro, s.hdr.t_meas_ns,
		[&](const NavState &x, const ImuIncrement &inc) {
			kf_.predict(x, inc, p_.noise);
			if (growth)
				growth->step(kf_.P, x.R_e_i, inc.dt_s);
		},
		[this](uint64_t t) { fuseDue(t); });
	if (!gap)
		motion_.add((x_.v_e_ei_m_s - v0) / dt, gyro, dt);
	stepCoasts(accel, gyro, s.hdr.t_meas_ns, gap);
	// About the local down: the geocentric one is within 0.2 degrees of it.
	yaw_by_gyro_rad_ -= (x_.R_e_i * (gyro - x_.b_g_rad_s)).dot(x_.p_e_ei_m.normalized()) * dt;
	gnss_err_e_m_ *= gnssErrorDecay(dt, p_.noise.gnss_error_correlation_s);
	last_accel_ = accel;
	last_gyro_ = gyro;
	recent_gyro_.emplace_back(s.hdr.t_meas_ns, gyro);
	while (recent_gyro_.size() > (size_t)kRateHalfWindow + 1)
		recent_gyro_.pop_front();
	status_.imu.fused++;
	// The covariance at the sample's time before the updates made there:
	// a frame between the previous sample and this one must not get the
	// certainty of a fix that became valid after it (bb/pose/pose_history.h).
	const pose::PoseCovariance P_prior = kf_.P.topLeftCorner<9, 9>();
	fuseDue(x_.t_ns);
	pushHistory(P_prior);
}

Eigen::Vector3d Fusion::rateAround(uint64_t t_ns, int *n) const
{
	// The mean of the newest reading at or before t_ns and as many on
	// either side of it (the later ones from the queue ahead of the
	// filter), within kRateWindow_s: centred, so no lag when the ship
	// rolls, and with the noise of one sample divided by the count.
	const uint64_t w_ns = (uint64_t)(kRateWindow_s * 1e9);
	std::array<Eigen::Vector3d, kRateHalfWindow + 1> before;
	int nb = 0;
	for (auto it = recent_gyro_.rbegin(); it != recent_gyro_.rend() && nb <= kRateHalfWindow; ++it)
		if (it->first <= t_ns && t_ns - it->first <= w_ns)
			before[nb++] = it->second;
	if (nb == 0) {
		// In an IMU gap: no rate is known there.
		*n = 0;
		return last_gyro_;
	}
	Eigen::Vector3d sum = before[0];
	int na = 0;
	for (const bb_imu_sample &q : imu_queue_) {
		if (q.hdr.t_meas_ns <= t_ns)
			continue;
		if (q.hdr.t_meas_ns - t_ns > w_ns || na >= nb - 1)
			break;
		sum += vec(q.gyro_rad_s) + before[++na];
	}
	*n = 2 * na + 1;
	return sum / (double)*n;
}

double Fusion::meanRateVariance(int n) const
{
	const double q = p_.noise.gyro_white_rad_s_rthz;
	return q * q / imu_period_s_ / std::max(n, 1);
}

void Fusion::fuseDue(uint64_t t_ns)
{
	while (!pending_.empty() && pending_.begin()->first <= t_ns) {
		const Pending pd = pending_.begin()->second;
		pending_.erase(pending_.begin());
		if (pd.kind == Pending::kGnss)
			fuseGnss(pd.gnss);
		else if (pd.kind == Pending::kHeading)
			fuseHeading(pd.heading);
		else if (pd.kind == Pending::kWater)
			fuseWaterSpeed(pd.water);
		else if (pd.kind == Pending::kRot)
			fuseRateOfTurn(pd.rot);
		else if (pd.kind == Pending::kMark)
			fuseCameraMark(pd.mark);
		else if (pd.kind == Pending::kHorizon)
			fuseHorizon(pd.horizon);
		else
			fuseAttitude(pd.attitude);
	}
}

} // namespace bb::fusion
