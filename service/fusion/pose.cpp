// SPDX-License-Identifier: MIT
// The output: the ship's and camera's pose at any time, from the filter's
// stored states (the past), or predicted through the buffered IMU samples
// (ahead of the delayed filter: the renderer's usual case).
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "integrate.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

PoseEstimate Fusion::fromState(const NavState &s, const Covariance &P, uint64_t t_ns) const
{
	PoseEstimate e;
	e.valid = true;
	e.has_tilt = true;
	e.t_ns = t_ns;
	e.mode = status_.mode;
	e.reasons = status_.reasons;
	e.R_e_s = s.R_e_i * R_i_s_;
	e.p_e_es_m = s.p_e_ei_m - e.R_e_s * p_.p_s_si_m;
	e.v_e_es_m_s = s.v_e_ei_m_s;
	e.R_e_c = e.R_e_s * p_.R_s_c;
	e.p_e_ec_m = e.p_e_es_m + e.R_e_s * p_.p_s_sc_m;
	const Geodetic g = ecefToGeodetic(s.p_e_ei_m);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	const Eigen::Matrix3d R_n_b = R_e_n.transpose() * e.R_e_s * rotationShipFromBody();
	const EulerZyx eu = eulerZyxFromRotation(R_n_b);
	e.roll_deg = rad2deg(eu.roll_rad);
	e.pitch_deg = rad2deg(eu.pitch_rad);
	e.heading_deg = rad2deg(wrapTwoPi(eu.yaw_rad));
	e.P_att_e = P.block<3, 3>(kAtt, kAtt);
	e.P_pos_e = P.block<3, 3>(kPos, kPos);
	const Eigen::Matrix3d Pa = R_e_n.transpose() * e.P_att_e * R_e_n;
	const Eigen::Matrix3d Pp = R_e_n.transpose() * e.P_pos_e * R_e_n;
	for (int k = 0; k < 3; k++) {
		e.sigma_att_ned_deg(k) = rad2deg(std::sqrt(std::max(Pa(k, k), 0.0)));
		e.sigma_pos_ned_m(k) = std::sqrt(std::max(Pp(k, k), 0.0));
	}
	return e;
}

PoseEstimate Fusion::poseAt(uint64_t t_ns) const
{
	if (imu_less_ || !aligned_)
		return imuLessPose(t_ns);
	if (t_ns <= x_.t_ns) {
		// In the past of the filter: interpolate its stored states.
		if (history_.empty() || t_ns < history_.front().t_ns) {
			PoseEstimate e = fromState(history_.empty() ? x_ : history_.front(), kf_.P, t_ns);
			e.valid = false; // older than what we keep
			return e;
		}
		auto it = std::lower_bound(history_.begin(), history_.end(), t_ns,
					   [](const NavState &s, uint64_t t) { return s.t_ns < t; });
		if (it == history_.begin() || it->t_ns == t_ns)
			return fromState(*it, kf_.P, t_ns);
		const NavState &b = *it, &a = *(it - 1);
		const double w = sec(t_ns, a.t_ns) / sec(b.t_ns, a.t_ns);
		NavState m = a;
		m.t_ns = t_ns;
		m.p_e_ei_m = (1 - w) * a.p_e_ei_m + w * b.p_e_ei_m;
		m.v_e_ei_m_s = (1 - w) * a.v_e_ei_m_s + w * b.v_e_ei_m_s;
		m.R_e_i = Eigen::Quaterniond(a.R_e_i).slerp(w, Eigen::Quaterniond(b.R_e_i)).toRotationMatrix();
		return fromState(m, kf_.P, t_ns);
	}
	// Ahead of the filter: predict through the buffered IMU samples.
	NavState s = x_;
	ErrorStateFilter kf = kf_;
	GravityModel grav = gravity_;
	Eigen::Vector3d acc = last_accel_, gyr = last_gyro_;
	for (const bb_imu_sample &k : imu_queue_) {
		if (k.hdr.t_meas_ns > t_ns)
			break;
		const Eigen::Vector3d a1 = vec(k.accel_m_s2), g1 = vec(k.gyro_rad_s);
		integrate(
			s, grav, p_.imu_gap_s, acc, gyr, a1, g1, k.hdr.t_meas_ns,
			[&](const NavState &x, const ImuIncrement &inc) { kf.predict(x, inc, p_.noise); }, [](uint64_t) {});
		acc = a1;
		gyr = g1;
	}
	PoseEstimate e;
	if (t_ns > s.t_ns) {
		// Past the newest sample: hold its readings (a frame a few ms newer
		// than the IMU). Said in extrapolated_ns.
		const double dt = sec(t_ns, s.t_ns);
		const ImuIncrement inc = mechanize(s, acc, gyr, dt, grav);
		s.t_ns = t_ns;
		kf.predict(s, inc, p_.noise);
	}
	e = fromState(s, kf.P, t_ns);
	e.extrapolated_ns = t_ns > newest_imu_ns_ ? t_ns - newest_imu_ns_ : 0;
	return e;
}

} // namespace bb::fusion
