// SPDX-License-Identifier: MIT
// The pose history and the interpolation between its samples.
//
// Which covariance a time between two samples gets. The filter propagates
// its covariance from one IMU sample to the next (a few ms) and fuses the
// measurements that became valid in that interval at its end, so between
// samples a (time t_a) and b (t_b) its covariance is a.P growing by the
// process noise towards b.P_prior, and drops to b.P only at t_b, where the
// updates are made. Over one IMU interval the growth is linear to first
// order (Phi = I + F dt), so the blend (1 - w) a.P + w b.P_prior is the
// covariance the filter had at that time; it is positive semi-definite (a
// convex combination), continuous from the left, and exact at both ends.
// Neither of the simpler choices is right at a GNSS or heading update:
// b.P ("the later") gives a frame before the update the certainty of the
// update, the current P (what poseAt reported before the pose module) gives
// every past frame the certainty of all updates since; a.P ("the earlier")
// only misses the process noise of a fraction of one interval.
#include <bb/pose/pose_history.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace bb::pose {

namespace {

double sec(uint64_t a_ns, uint64_t b_ns) { return ((double)a_ns - (double)b_ns) * 1e-9; }

} // namespace

void PoseHistory::push(const PoseSample &s)
{
	while (!s_.empty() && s_.back().t_ns >= s.t_ns)
		s_.pop_back();
	s_.push_back(s);
	while (!s_.empty() && s_.front().t_ns + keep_ns_ < s.t_ns)
		s_.pop_front();
}

PoseHistory::Where PoseHistory::at(uint64_t t_ns, PoseSample *out) const
{
	if (s_.empty())
		return Where::kEmpty;
	if (t_ns < s_.front().t_ns) {
		*out = s_.front();
		out->t_ns = t_ns;
		return Where::kBefore;
	}
	if (t_ns > s_.back().t_ns) {
		*out = s_.back();
		return Where::kAfter;
	}
	auto it = std::lower_bound(s_.begin(), s_.end(), t_ns,
				   [](const PoseSample &s, uint64_t t) { return s.t_ns < t; });
	if (it == s_.begin() || it->t_ns == t_ns) {
		*out = *it;
		return Where::kWithin;
	}
	*out = interpolate(*(it - 1), *it, t_ns);
	return Where::kWithin;
}

PoseSample interpolate(const PoseSample &a, const PoseSample &b, uint64_t t_ns)
{
	if (t_ns >= b.t_ns)
		return b;
	PoseSample m = a;
	m.t_ns = t_ns;
	if (t_ns <= a.t_ns)
		return m;
	const double w = sec(t_ns, a.t_ns) / sec(b.t_ns, a.t_ns);
	m.p_e_ei_m = (1 - w) * a.p_e_ei_m + w * b.p_e_ei_m;
	m.v_e_ei_m_s = (1 - w) * a.v_e_ei_m_s + w * b.v_e_ei_m_s;
	m.R_e_i = Eigen::Quaterniond(a.R_e_i).slerp(w, Eigen::Quaterniond(b.R_e_i)).toRotationMatrix();
	m.P = (1 - w) * a.P + w * b.P_prior;
	m.P_prior = m.P; // no update between a and b's time
	return m;
}

} // namespace bb::pose
