// SPDX-License-Identifier: MIT
// Internal to bb_fusion: each measurement's prediction h(x) from the nominal
// state and its Jacobian H, in one place per measurement so that the update
// and tests/unit/fusion/test_jacobians.cpp use the same model.
//
// Convention (error_state.h): dx = estimate - truth and the innovation is
// y = z - h(x) = H dx + v, so H = -dh/d(dx) at the estimate. Attitude errors
// are small rotations on the left in ECEF: R_e_i = (I + [dpsi x]) R_true.
#pragma once

#include <bb/fusion/error_state.h>
#include <bb/fusion/nav_state.h>

#include <Eigen/Core>

namespace bb::fusion {

template <int M>
struct MeasurementModel {
	Eigen::Matrix<double, M, 1> h;
	Eigen::Matrix<double, M, kStates> H;
};

// The GNSS antenna's position in ECEF as the receiver reports it: the IMU's
// position, the lever arm l_i_sa (chip axes) and the receiver's own error.
MeasurementModel<3> gnssPositionModel(const NavState &x, const Eigen::Vector3d &l_i_sa,
				      const Eigen::Vector3d &gnss_err_e_m);

// The antenna's velocity in ECEF: the IMU's velocity plus the lever arm's
// rotation, with the raw (uncorrected) gyro reading of the state's time.
MeasurementModel<3> gnssVelocityModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				      const Eigen::Vector3d &l_i_sa);

// A speed log's velocity through the water, (ahead, to starboard) in the
// ship's horizontal axes: the log's velocity over ground (the IMU's plus the
// lever arm l_i_sl's rotation, as gnssVelocityModel) minus the current,
// resolved along the horizontal projection of the body's x axis (R_i_b
// fixes the body to the chip) and across it.
MeasurementModel<2> waterVelocityModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				       const Eigen::Vector3d &l_i_sl, const Eigen::Matrix3d &R_i_b,
				       const Eigen::Vector2d &current_ne_m_s);

// Rate of turn: the rate of the heading (ZYX yaw) of the body axes b (fixed
// to the chip by R_i_b) in the local level frame, from the raw gyro reading
// less the bias estimate and the rotation of the local level frame itself
// (Earth and transport rate).
MeasurementModel<1> rateOfTurnModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				    const Eigen::Matrix3d &R_i_b);

// True heading (ZYX yaw in the local NED frame) of the body axes b, fixed to
// the chip by R_i_b.
MeasurementModel<1> headingModel(const NavState &x, const Eigen::Matrix3d &R_i_b);

// Roll and pitch (ZYX Euler) of the body axes b, fixed to the chip by R_i_b,
// in the local NED frame: what a motion reference unit aligned with the
// ship's axes reports.
MeasurementModel<2> rollPitchModel(const NavState &x, const Eigen::Matrix3d &R_i_b);

// A charted mark seen by the camera: the undistorted normalised image
// coordinates (x / z, y / z) of the mark's position p_e_mark_m in camera
// axes. The camera sits at l_i_ic_m from the IMU (chip axes) and is turned
// by R_i_s (ship axes into chip axes) and the state's mounting R_s_c.
// *p_c_m gets the mark in camera axes (z <= 0: behind the camera, no
// model).
MeasurementModel<2> cameraMarkModel(const NavState &x, const Eigen::Matrix3d &R_i_s, const Eigen::Vector3d &l_i_ic_m,
				    const Eigen::Vector3d &p_e_mark_m, Eigen::Vector3d *p_c_m);

// The sea horizon seen by the camera: the local down (the ellipsoid's
// normal at the camera) in camera axes as the angles the horizon detector
// reports, roll = atan2(-d_x, d_y) and pitch = asin(d_z)
// (bb/vision/horizon.h). The position's part (1 / R per metre) is left
// out, as for the heading.
MeasurementModel<2> horizonModel(const NavState &x, const Eigen::Matrix3d &R_i_s);

// Heading (yaw of ZYX) of a body-to-NED rotation and its derivative with
// respect to a small rotation a applied on the left, R' = (I + [a x]) R.
double headingOf(const Eigen::Matrix3d &R_n_b, Eigen::RowVector3d *d_da);

} // namespace bb::fusion
