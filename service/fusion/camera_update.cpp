// SPDX-License-Identifier: MIT
// The camera as a sensor (docs/FUSION.md, "The camera as a sensor"; the
// dissertation's §7.3 with measurements instead of a pose override): the
// rays to charted marks the vision module associated and the sea horizon's
// roll and pitch update the filter through their own models, gated, with
// the camera's mounting as three more states. A mark's bearing sees ship
// attitude, position and mounting together; the heading sensor and GNSS
// hold the ship's, so what the camera adds goes where it is unexplained:
// into the mounting first (a degree off in yaw moves every symbol by 20
// px), and into position and attitude as far as their own sigmas allow.
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "measurement_models.h"

#include <bb/core/frames.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

Eigen::Vector3d Fusion::mountSigma_rad() const
{
	return kf_.P.block<3, 3>(kMnt, kMnt).diagonal().cwiseMax(0.0).cwiseSqrt();
}

void Fusion::addCameraMark(const CameraMark &m)
{
	status_.camera_marks.received++;
	if (!p_.camera.enabled || !std::isfinite(m.x_n) || !std::isfinite(m.y_n) || !(m.sigma_x_rad > 0) ||
	    !(m.sigma_y_rad > 0) || !std::isfinite(m.sigma_x_rad) || !std::isfinite(m.sigma_y_rad) ||
	    !m.p_e_mark_m.allFinite() || std::fabs(m.x_n) > 10 || std::fabs(m.y_n) > 10) {
		status_.camera_marks.invalid++;
		return;
	}
	if (imu_less_ || !aligned_)
		return;
	// A detector's error lasts frames (the same blur, the same wave on the
	// buoy): the marks of one frame per interval, each frame's together.
	if (m.t_ns != last_mark_frame_ns_) {
		if (last_mark_frame_ns_ && m.t_ns > last_mark_frame_ns_ &&
		    sec(m.t_ns, last_mark_frame_ns_) < p_.camera.mark_interval_s) {
			status_.camera_marks.frozen++; // skipped, not wrong
			return;
		}
		last_mark_frame_ns_ = m.t_ns;
	}
	Pending pd{};
	pd.kind = Pending::kMark;
	pd.mark = m;
	queueMeasurement(m.t_ns, pd, status_.camera_marks);
}

void Fusion::addHorizon(const CameraHorizon &h)
{
	status_.horizon.received++;
	if (!p_.camera.enabled || !std::isfinite(h.roll_rad) || !std::isfinite(h.pitch_rad) ||
	    std::fabs(h.roll_rad) > deg2rad(60.0) || std::fabs(h.pitch_rad) > deg2rad(60.0) || !(h.sigma_roll_rad > 0) ||
	    !(h.sigma_pitch_rad > 0) || !std::isfinite(h.sigma_roll_rad) || !std::isfinite(h.sigma_pitch_rad)) {
		status_.horizon.invalid++;
		return;
	}
	if (imu_less_ || !aligned_)
		return;
	if (last_horizon_ns_ && h.t_ns > last_horizon_ns_ && sec(h.t_ns, last_horizon_ns_) < p_.camera.horizon_interval_s) {
		status_.horizon.frozen++;
		return;
	}
	last_horizon_ns_ = h.t_ns;
	Pending pd{};
	pd.kind = Pending::kHorizon;
	pd.horizon = h;
	queueMeasurement(h.t_ns, pd, status_.horizon);
}

void Fusion::fuseCameraMark(const CameraMark &c)
{
	const Eigen::Vector3d l_i_ic = R_i_s_ * (p_.p_s_sc_m - p_.p_s_si_m);
	Eigen::Vector3d p_c;
	const MeasurementModel<2> m = cameraMarkModel(x_, R_i_s_, l_i_ic, c.p_e_mark_m, &p_c);
	if (!(p_c.z() > 1.0)) {
		status_.camera_marks.rejected++;
		return;
	}
	const Eigen::Vector2d y(c.x_n - m.h(0), c.y_n - m.h(1));
	// The ray's noise is an angle; in normalised coordinates it grows with
	// the angle off the axis (1 / cos^2), which the Jacobian of x / z has.
	const double sx = std::max(c.sigma_x_rad, p_.camera.mark_sigma_floor_rad) * (1 + m.h(0) * m.h(0));
	const double sy = std::max(c.sigma_y_rad, p_.camera.mark_sigma_floor_rad) * (1 + m.h(1) * m.h(1));
	const Eigen::Matrix2d R = Eigen::Vector2d(sx * sx, sy * sy).asDiagonal();
	StateVector dx;
	double nis;
	if (!kf_.update<2>(y, m.H, R, p_.camera.gate_sigma, &dx, &nis)) {
		status_.camera_marks.rejected++;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	status_.camera_marks.fused++;
}

void Fusion::fuseHorizon(const CameraHorizon &h)
{
	const MeasurementModel<2> m = horizonModel(x_, R_i_s_);
	const Eigen::Vector2d y(wrapPi(h.roll_rad - m.h(0)), wrapPi(h.pitch_rad - m.h(1)));
	const double sr = std::max(h.sigma_roll_rad, p_.camera.horizon_sigma_floor_rad);
	const double sp = std::max(h.sigma_pitch_rad, p_.camera.horizon_sigma_floor_rad);
	const Eigen::Matrix2d R = Eigen::Vector2d(sr * sr, sp * sp).asDiagonal();
	StateVector dx;
	double nis;
	if (!kf_.update<2>(y, m.H, R, p_.camera.gate_sigma, &dx, &nis)) {
		status_.horizon.rejected++;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	status_.horizon.fused++;
}

} // namespace bb::fusion
