// SPDX-License-Identifier: MIT
// The output: the ship's and camera's pose at any time. In the filter's
// past from the pose history (bb_pose: the stored states with the
// covariance of their time, interpolated); ahead of the delayed filter (the
// renderer's usual case) predicted through the buffered IMU samples with the
// filter's own mechanization and error model, so that the covariance grows
// as the filter's would. Both go through the pose module's extrinsics.
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "integrate.h"

#include <Eigen/Core>

#include <optional>

static_assert(bb::fusion::kAtt == bb::pose::kPoseAtt && bb::fusion::kVel == bb::pose::kPoseVel &&
		      bb::fusion::kPos == bb::pose::kPosePos,
	      "the pose covariance is the top-left 9x9 block of the filter's");

namespace bb::fusion {

pose::PoseSample Fusion::sampleOf(const NavState &s, const Covariance &P, const pose::PoseCovariance &P_prior)
{
	pose::PoseSample x;
	x.t_ns = s.t_ns;
	x.R_e_i = s.R_e_i;
	x.v_e_ei_m_s = s.v_e_ei_m_s;
	x.p_e_ei_m = s.p_e_ei_m;
	x.P = P.topLeftCorner<9, 9>();
	x.P_prior = P_prior;
	return x;
}

void Fusion::pushHistory(const pose::PoseCovariance &P_prior)
{
	history_.push(sampleOf(x_, kf_.P, P_prior));
}

PoseEstimate Fusion::poseAt(uint64_t t_ns) const
{
	if (imu_less_ || !aligned_)
		return imuLessPose(t_ns);
	pose::PoseSample x;
	bool valid = true;
	uint64_t extrapolated_ns = 0;
	if (t_ns <= x_.t_ns) {
		// In the past of the filter: the history, with the covariance the
		// filter had at t_ns.
		const pose::PoseHistory::Where w = history_.at(t_ns, &x);
		if (w == pose::PoseHistory::Where::kEmpty || w == pose::PoseHistory::Where::kAfter)
			x = sampleOf(x_, kf_.P, kf_.P.topLeftCorner<9, 9>());
		// Older than what we keep (or nothing kept): a pose, but not valid.
		valid = w == pose::PoseHistory::Where::kWithin || w == pose::PoseHistory::Where::kAfter;
		x.t_ns = t_ns;
	} else {
		// Ahead of the filter: predict through the buffered IMU samples.
		NavState s = x_;
		ErrorStateFilter kf = kf_;
		GravityModel grav = gravity_;
		Eigen::Vector3d acc = last_accel_, gyr = last_gyro_;
		for (const bb_imu_sample &k : imu_queue_) {
			if (k.hdr.t_meas_ns > t_ns)
				break;
			const Eigen::Vector3d a1 = vec(k.accel_m_s2), g1 = vec(k.gyro_rad_s);
			const double dt = sec(k.hdr.t_meas_ns, s.t_ns);
			const bool gap = dt > p_.imu_gap_s;
			std::optional<GapGrowth> growth; // only across a gap: not per sample
			if (gap)
				growth.emplace(motion_, dt);
			integrate(
				s, grav, p_.imu_gap_s, acc, gyr, a1, g1, k.hdr.t_meas_ns,
				[&](const NavState &n, const ImuIncrement &inc) {
					kf.predict(n, inc, p_.noise);
					if (growth)
						growth->step(kf.P, n.R_e_i, inc.dt_s);
				},
				[](uint64_t) {});
			acc = a1;
			gyr = g1;
		}
		if (t_ns > s.t_ns) {
			// Past the newest sample: hold its readings (a frame a few ms
			// newer than the IMU). Said in extrapolated_ns.
			const double dt = sec(t_ns, s.t_ns);
			const ImuIncrement inc = mechanize(s, acc, gyr, dt, grav);
			s.t_ns = t_ns;
			kf.predict(s, inc, p_.noise);
		}
		x = sampleOf(s, kf.P, kf.P.topLeftCorner<9, 9>());
		x.t_ns = t_ns;
		extrapolated_ns = t_ns > newest_imu_ns_ ? t_ns - newest_imu_ns_ : 0;
	}
	PoseEstimate e = pose::poseFromSample(x, extrinsics());
	e.valid = valid;
	e.extrapolated_ns = extrapolated_ns;
	e.mode = status_.mode;
	e.reasons = status_.reasons;
	return e;
}

} // namespace bb::fusion
