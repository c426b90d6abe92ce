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
	il_sigma_down_m_ = verticalSigma(f, il_sigma_pos_m_);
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

void Fusion::imuLessAttitude(const bb_attitude &a)
{
	const double z[2] = {a.roll_rad, a.pitch_rad};
	const double s[2] = {attitudeSigma(a, a.sigma_roll_rad), attitudeSigma(a, a.sigma_pitch_rad)};
	for (int i = 0; i < 2; i++) {
		std::deque<TiltReading> &q = il_tilt_[i];
		if (!std::isfinite(z[i]))
			continue;
		if (!q.empty() && a.hdr.t_meas_ns <= q.back().t_ns)
			q.clear(); // out of order: start again rather than interpolate backwards
		q.push_back({a.hdr.t_meas_ns, z[i], s[i]});
		// A quarter of a second of readings: enough for the rate between them.
		while (q.size() > 2 && sec(q.back().t_ns, q[1].t_ns) >= 0.25)
			q.pop_front();
	}
}

bool Fusion::imuLessTilt(int axis, uint64_t t_ns, double *angle_rad, double *sigma_rad) const
{
	const std::deque<TiltReading> &q = il_tilt_[axis];
	if (q.empty())
		return false;
	const TiltReading &b = q.back();
	const double age = sec(t_ns, b.t_ns);
	if (std::fabs(age) > p_.attitude_timeout_s)
		return false;
	if (q.size() < 2) {
		*angle_rad = b.angle_rad;
		*sigma_rad = b.sigma_rad;
		return true;
	}
	// Between two readings: interpolate. After the newest (a frame exposed
	// after the sensor's last reading came in): carry it on at the rate of
	// the last quarter second, and count what that rate may be off by (the
	// rate itself from noisy readings, the curve of the roll) in the sigma.
	for (size_t i = q.size() - 1; i > 0; i--) {
		const TiltReading &r0 = q[i - 1], &r1 = q[i];
		if (t_ns >= r0.t_ns && t_ns <= r1.t_ns) {
			const double f = sec(t_ns, r0.t_ns) / std::max(sec(r1.t_ns, r0.t_ns), 1e-9);
			*angle_rad = r0.angle_rad + f * (r1.angle_rad - r0.angle_rad);
			*sigma_rad = std::max(r0.sigma_rad, r1.sigma_rad);
			return true;
		}
	}
	const TiltReading &a = q.front();
	const double span = std::max(sec(b.t_ns, a.t_ns), 1e-3);
	const double rate = (b.angle_rad - a.angle_rad) / span;
	const double dt = std::clamp(age, -span, p_.attitude_timeout_s);
	*angle_rad = b.angle_rad + rate * dt;
	// The secant's rate is off the tangent's by the roll's curvature times
	// half the span: 0.15 of the rate for roll periods down to 5 s.
	*sigma_rad = b.sigma_rad + std::fabs(dt) * (0.15 * std::fabs(rate) + b.sigma_rad / span);
	return true;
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
	// Roll and pitch from the ship's motion sensor while it is young; zero
	// with a large sigma without one.
	double tilt_sigma[2] = {p_.imu_less_tilt_sigma_rad, p_.imu_less_tilt_sigma_rad};
	const bool have_roll = imuLessTilt(0, t_ns, &eu.roll_rad, &tilt_sigma[0]);
	const bool have_pitch = imuLessTilt(1, t_ns, &eu.pitch_rad, &tilt_sigma[1]);
	if (!have_roll) {
		eu.roll_rad = 0;
		tilt_sigma[0] = p_.imu_less_tilt_sigma_rad;
	}
	if (!have_pitch) {
		eu.pitch_rad = 0;
		tilt_sigma[1] = p_.imu_less_tilt_sigma_rad;
	}
	const Eigen::Matrix3d R_n_b = rotationFromEulerZyx(eu);
	e.valid = true;
	e.has_tilt = have_roll && have_pitch;
	e.R_e_s = R_e_n * R_n_b * rotationShipFromBody().transpose();
	e.p_e_es_m = p_a - e.R_e_s * p_.p_s_sa_m;
	e.v_e_es_m_s = il_v_e_m_s_;
	pose::applyCamera(extrinsics(), &e);
	e.roll_deg = rad2deg(eu.roll_rad);
	e.pitch_deg = rad2deg(eu.pitch_rad);
	e.heading_deg = rad2deg(eu.yaw_rad);
	const double sh = il_sigma_heading_rad_ + std::fabs(dt_h) * deg2rad(0.1);
	// Roll and pitch errors are about the ship's own axes: turn them into
	// north, east, down by the heading (small tilts).
	const double cy = std::cos(eu.yaw_rad), sy = std::sin(eu.yaw_rad);
	Eigen::Matrix3d T;
	T << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
	const Eigen::Matrix3d P_att_n =
		T * Eigen::Vector3d(tilt_sigma[0] * tilt_sigma[0], tilt_sigma[1] * tilt_sigma[1], sh * sh).asDiagonal() *
		T.transpose();
	e.sigma_att_ned_deg = P_att_n.diagonal().cwiseSqrt() * (180.0 / kPi);
	e.P_att_e = R_e_n * P_att_n * R_e_n.transpose();
	const double sp = il_sigma_pos_m_ + std::fabs(dt_p) * 0.2;
	const Eigen::Vector3d s_fix(sp, sp, il_sigma_down_m_ + std::fabs(dt_p) * 0.2);
	// The ship's points are placed from the antenna through the attitude:
	// its error swings them by the lever arm (the IMU's place here, whose
	// position the pose carries; 2 degrees of unknown roll at 25 m is 0.9 m).
	const Eigen::Vector3d lever_n = R_e_n.transpose() * e.R_e_s * (p_.p_s_si_m - p_.p_s_sa_m);
	const Eigen::Matrix3d S = skew(lever_n);
	const Eigen::Matrix3d P_pos_n = Eigen::Matrix3d(s_fix.array().square().matrix().asDiagonal()) + S * P_att_n * S.transpose();
	e.sigma_pos_ned_m = P_pos_n.diagonal().cwiseSqrt();
	e.P_pos_e = R_e_n * P_pos_n * R_e_n.transpose();
	return e;
}

} // namespace bb::fusion
