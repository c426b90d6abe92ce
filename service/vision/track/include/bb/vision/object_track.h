// SPDX-License-Identifier: MIT
// An object on the sea seen by the camera (dissertation §7.2, spec §5.2):
// a constant-velocity EKF of its position and velocity relative to the
// camera, resolved in the local NED frame at the camera (gravity- and
// north-aligned: the ship's turns and rolls do not enter the dynamics, as
// they do in the dissertation's camera-frame state). docs/VISION.md.
//
// Initialised from ONE detection by the sea-plane assumption: the ray
// through the detection's waterline pixel meets the mean-sea sphere
// camera_height below the camera. Its covariance is the first-order
// propagation of the pixel, attitude and height sigmas through that
// intersection (not the dissertation's P_pgamma = 0), plus an unknown
// velocity. Updates: the pinhole (with the camera model's distortion)
// projection of R_n_c^T p, the attitude's and the heave's sigmas folded
// into the measurement noise (white per frame: a slowly varying attitude
// error makes the filter optimistic over many frames), Joseph form, a
// chi-square gate.
//
// Pure: no clock (times are passed in), no I/O.
#pragma once

#include <bb/core/camera_model.h>

#include <Eigen/Core>

namespace bb::vision {

struct TrackParams {
	// White acceleration noise of the relative motion, per axis
	// (m^2/s^3): 0.05 lets the relative velocity wander by 0.22 m/s
	// (1-sigma) over 1 s, 0.7 m/s over 10 s.
	double accel_psd_m2_s3 = 0.05;
	// Vertically the object floats: its depth below the camera is the
	// camera's height plus the sea's curvature drop, which predict()
	// follows as the range changes; no vertical process noise, so the
	// height's error stays the constant bias it is (draft, tide).
	// 1-sigma of each horizontal velocity component at the start
	// (the object's and own ship's motion are unknown); vertical: 0.
	double init_speed_sigma_m_s = 6;
	double init_vertical_sigma_m_s = 0.01;
	// Earth radius of the sea sphere (the horizon's, bb/vision/horizon.h).
	double earth_radius_m = 6371000;
	// Normalised innovation squared above which a detection is refused
	// (2 dof: 13.8 is the 99.9 % point).
	double gate_nis = 13.8;
};

// What the camera reports for one frame.
struct TrackObservation {
	Eigen::Vector2d uv_px{0, 0};  // the detection's waterline point
	double sigma_px = 1;          // its 1-sigma per axis
	Eigen::Matrix3d R_n_c = Eigen::Matrix3d::Identity(); // camera axes in local NED (fused pose)
	double sigma_att_rad = 0.001; // 1-sigma of that attitude, per axis
	double camera_height_m = 20;  // above the mean sea (used at init)
	double sigma_height_m = 0.3;  // its constant error (draft, tide)
	double sigma_heave_m = 0.2;   // this frame's height off that (heave), white
};

class ObjectTrack
{
public:
	// Starts the track at time t_s from one detection. Returns 0; -EINVAL
	// for bad input (sigmas <= 0, height outside (0, 2000] m, a rotation
	// that is not one); -ERANGE when the ray does not meet the sea (at or
	// above the horizon, or behind the camera).
	int init(double t_s, const CameraModel &cam, const TrackObservation &obs, const TrackParams &p = {});

	// Moves the state to t_s (t_s before the track's time: no change).
	void predict(double t_s);

	// Predicts to t_s and updates with a detection. Returns 0 when used, 1
	// when the gate refused it (the state is then only predicted), -EINVAL
	// for bad input or a track not started, -ERANGE when the predicted
	// point is behind the camera or outside the lens's field.
	int update(double t_s, const CameraModel &cam, const TrackObservation &obs);

	bool started() const { return started_; }
	double time_s() const { return t_s_; }
	// State: p (north, east, down of the object from the camera, m), v (m/s).
	const Eigen::Matrix<double, 6, 1> &state() const { return x_; }
	const Eigen::Matrix<double, 6, 6> &covariance() const { return P_; }
	double lastNis() const { return nis_; }

	// Horizontal range from the camera and true bearing (clockwise from
	// north), with their 1-sigma from the covariance.
	double range_m() const;
	double sigmaRange_m() const;
	double bearing_rad() const;
	double sigmaBearing_rad() const;

private:
	TrackParams p_;
	bool started_ = false;
	double t_s_ = 0, nis_ = 0;
	Eigen::Matrix<double, 6, 1> x_ = Eigen::Matrix<double, 6, 1>::Zero();
	Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
};

// The point where the ray through pixel uv meets the mean-sea sphere
// camera_height_m below the camera, in local NED from the camera. False
// when it does not (at or above the horizon).
bool seaPoint_n(const CameraModel &cam, const Eigen::Vector2d &uv_px, const Eigen::Matrix3d &R_n_c,
		double camera_height_m, double earth_radius_m, Eigen::Vector3d *p_n_m);

} // namespace bb::vision
