// SPDX-License-Identifier: MIT
// The estimate without an IMU (none configured, or silent): position and
// velocity from the last fix, heading from the heading sensor with its rate
// of turn, roll and pitch zero with a large sigma (docs/FUSION.md, 4). Kept
// up to date whether or not the IMU runs, so that it can take over at once.
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "gnss_fix.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

void Fusion::imuLessGnss(const bb_gnss_fix &f)
{
	const double h = std::isnan(ellipsoidHeight(f)) ? 0.0 : ellipsoidHeight(f);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(f.lat_deg, f.lon_deg);
	il_p_e_ea_m_ = geodeticToEcef({f.lat_deg, f.lon_deg, h});
	Eigen::Vector3d v_n = Eigen::Vector3d::Zero();
	if (!std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1]))
		v_n << f.vel_ned_m_s[0], f.vel_ned_m_s[1], 0.0;
	il_v_e_m_s_ = R_e_n * v_n;
	il_sigma_pos_m_ = horizontalSigma(f, p_.gnss_uere_m);
	il_pos_t_ns_ = f.hdr.t_meas_ns;
	il_have_pos_ = true;
	if (imu_less_) {
		last_gnss_fused_ns_ = f.hdr.t_meas_ns;
		status_.gnss.fused++;
	}
}

void Fusion::imuLessHeading(const bb_heading &h)
{
	double psi;
	if (!trueHeading(h, &psi))
		return;
	if (il_have_heading_ && h.hdr.t_meas_ns > il_heading_t_ns_) {
		const double dt = sec(h.hdr.t_meas_ns, il_heading_t_ns_);
		const double rot = std::isnan(h.rot_rad_s) ? wrapPi(psi - il_heading_rad_) / dt : (double)h.rot_rad_s;
		if (dt < 2.0) // smooth the rate over about a second
			il_rot_rad_s_ += std::min(1.0, dt) * (rot - il_rot_rad_s_);
		else
			il_rot_rad_s_ = 0;
	}
	il_heading_rad_ = psi;
	il_heading_t_ns_ = h.hdr.t_meas_ns;
	il_sigma_heading_rad_ = headingSigma(h);
	il_have_heading_ = true;
	if (imu_less_) {
		last_heading_fused_ns_ = h.hdr.t_meas_ns;
		status_.heading.fused++;
	}
}

PoseEstimate Fusion::imuLessPose(uint64_t t_ns) const
{
	PoseEstimate e;
	e.t_ns = t_ns;
	e.mode = status_.mode;
	e.reasons = status_.reasons;
	if (!il_have_pos_ || !il_have_heading_)
		return e;
	const double dt_p = sec(t_ns, il_pos_t_ns_), dt_h = sec(t_ns, il_heading_t_ns_);
	// Without an IMU nothing carries the pose across a lost sensor: an old
	// fix or heading gives no pose at all (FAILED), never a stale one.
	if (dt_p > p_.gnss_timeout_s || dt_h > headingTimeout())
		return e;
	const Eigen::Vector3d p_a = il_p_e_ea_m_ + il_v_e_m_s_ * dt_p;
	const Geodetic g = ecefToGeodetic(p_a);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	EulerZyx eu;
	eu.yaw_rad = wrapTwoPi(il_heading_rad_ + il_rot_rad_s_ * std::clamp(dt_h, -1.0, 1.0));
	const Eigen::Matrix3d R_n_b = rotationFromEulerZyx(eu);
	e.valid = true;
	e.has_tilt = false;
	e.R_e_s = R_e_n * R_n_b * rotationShipFromBody().transpose();
	e.p_e_es_m = p_a - e.R_e_s * p_.p_s_sa_m;
	e.v_e_es_m_s = il_v_e_m_s_;
	pose::applyCamera(extrinsics_, &e);
	e.roll_deg = 0;
	e.pitch_deg = 0;
	e.heading_deg = rad2deg(eu.yaw_rad);
	const double st = p_.imu_less_tilt_sigma_rad;
	const double sh = il_sigma_heading_rad_ + std::fabs(dt_h) * deg2rad(0.1);
	e.sigma_att_ned_deg = Eigen::Vector3d(rad2deg(st), rad2deg(st), rad2deg(sh));
	e.P_att_e = R_e_n * Eigen::Vector3d(st * st, st * st, sh * sh).asDiagonal() * R_e_n.transpose();
	const double sp = il_sigma_pos_m_ + std::fabs(dt_p) * 0.2;
	e.sigma_pos_ned_m = Eigen::Vector3d(sp, sp, 1.5 * sp);
	e.P_pos_e = R_e_n * e.sigma_pos_ned_m.array().square().matrix().asDiagonal() * R_e_n.transpose();
	return e;
}

} // namespace bb::fusion
