// SPDX-License-Identifier: MIT
// The installation between the IMU's state and what the overlay draws:
// where the IMU and the camera sit in the ship frame s (forward-left-up,
// docs/FRAMES.md) and how they are turned. Applied to a PoseSample it gives
// the ship's and the camera's pose with the sigmas of the sample's time.
#pragma once

#include <bb/pose/pose_estimate.h>
#include <bb/pose/pose_history.h>

#include <Eigen/Core>

namespace bb::pose {

struct Extrinsics {
	Eigen::Matrix3d R_i_s = Eigen::Matrix3d::Identity(); // ship axes into chip axes
	Eigen::Vector3d p_s_si_m = Eigen::Vector3d::Zero();  // IMU, ship frame
	Eigen::Matrix3d R_s_c = Eigen::Matrix3d::Identity(); // camera axes into ship axes
	Eigen::Vector3d p_s_sc_m = Eigen::Vector3d::Zero();  // camera optical centre, ship frame
};

// The camera from the ship: R_e_c and p_e_ec_m from R_e_s and p_e_es_m.
void applyCamera(const Extrinsics &k, PoseEstimate *e);

// Ship and camera pose of an IMU state: poses, ZYX angles of the FRD body
// in NED, the attitude and position covariance of the sample (ECEF) and
// their NED sigmas. valid and has_tilt are set, t_ns is the sample's; the
// caller sets mode, reasons and extrapolated_ns.
PoseEstimate poseFromSample(const PoseSample &x, const Extrinsics &k);

} // namespace bb::pose
