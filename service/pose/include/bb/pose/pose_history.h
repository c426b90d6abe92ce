// SPDX-License-Identifier: MIT
// The pose history: the estimator's states of the last seconds, each with
// the covariance it had at its own time, and the state at any time between
// them. The filter runs delay_horizon_s behind the newest IMU sample, so a
// frame is drawn either in the filter's past (this history) or ahead of it
// (the filter's prediction through its buffered IMU samples,
// Fusion::poseAt); both end as a PoseSample and go through the same
// extrinsics (bb/pose/extrinsics.h).
//
// Frames (docs/FRAMES.md): e = ECEF, i = the IMU chip's axes. The state is
// the IMU's, as the filter keeps it; the ship and camera follow with the
// installation.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <deque>

namespace bb::pose {

// Covariance of the pose part of the error state, ECEF: attitude (rad),
// velocity (m/s), position (m), in that order, as the filter's first nine
// error states.
constexpr int kPoseAtt = 0, kPoseVel = 3, kPosePos = 6;
using PoseCovariance = Eigen::Matrix<double, 9, 9>;

// The IMU's navigation state at t_ns with its covariance at t_ns.
struct PoseSample {
	uint64_t t_ns = 0;                                   // CLOCK_MONOTONIC time of validity
	Eigen::Matrix3d R_e_i = Eigen::Matrix3d::Identity(); // chip axes -> ECEF
	Eigen::Vector3d v_e_ei_m_s = Eigen::Vector3d::Zero();
	Eigen::Vector3d p_e_ei_m = Eigen::Vector3d::Zero();
	// After the measurement updates the filter made at t_ns.
	PoseCovariance P = PoseCovariance::Zero();
	// Propagated to t_ns, before those updates (= P when there were none):
	// what the filter knew just before t_ns, so that a time between the
	// previous sample and this one does not get the certainty of an update
	// that came after it.
	PoseCovariance P_prior = PoseCovariance::Zero();
};

class PoseHistory
{
public:
	// Samples older than keep_ns before the newest are dropped.
	explicit PoseHistory(uint64_t keep_ns = 2400000000ULL) : keep_ns_(keep_ns) {}

	void setKeep(uint64_t keep_ns) { keep_ns_ = keep_ns; }
	// Append the newest sample; one not newer than the newest replaces the
	// samples at and after its time (a restart of the estimator).
	void push(const PoseSample &s);
	void clear() { s_.clear(); }

	bool empty() const { return s_.empty(); }
	size_t size() const { return s_.size(); }
	const PoseSample &oldest() const { return s_.front(); }
	const PoseSample &newest() const { return s_.back(); }

	enum class Where {
		kEmpty,  // nothing stored; *out untouched
		kBefore, // older than the oldest sample: *out = the oldest, at t_ns
		kWithin, // interpolated (or a stored sample exactly)
		kAfter,  // newer than the newest: *out = the newest, at its own time (predict from it)
	};
	// The state at t_ns, with the covariance of t_ns (interpolate()).
	Where at(uint64_t t_ns, PoseSample *out) const;

private:
	std::deque<PoseSample> s_; // oldest first, strictly increasing t_ns
	uint64_t keep_ns_;
};

// The state at t_ns between a and b (a.t_ns <= t_ns <= b.t_ns, a.t_ns <
// b.t_ns): position and velocity linear, attitude by slerp, both exact at
// the ends. Covariance (1 - w) a.P + w b.P_prior with w the fraction of the
// interval, and b.P at b itself; see pose_history.cpp for why.
PoseSample interpolate(const PoseSample &a, const PoseSample &b, uint64_t t_ns);

} // namespace bb::pose
