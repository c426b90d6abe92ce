// SPDX-License-Identifier: MIT
// The strapdown navigation state of the IMU and its mechanization in ECEF
// (dissertation Appendix C.1, Groves ch. 5.2), one IMU sample at a time.
//
// Frames (docs/FRAMES.md): e = ECEF, i = the IMU chip's own axes. The
// state is the IMU's: R_e_i maps chip axes into ECEF, p_e_ei_m and v_e_ei_m_s
// are the chip's position and velocity. The ship and camera poses follow
// from it with the installation (service/fusion/fusion.h).
//
// Gravity: the normal gravity of the WGS-84 ellipsoid (eq. 3.52 and its
// height dependence, GeographicLib), which already holds the centrifugal
// acceleration of the Earth's rotation. The velocity equation therefore has
// no -Omega_ie Omega_ie p term; eq. C.21 subtracts it a second time (spec
// section 4.5, implementer note) and we do not. The simulator builds its IMU
// truth with the same normal gravity, so the two agree to rounding.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace bb::fusion {

struct NavState {
	uint64_t t_ns = 0;                                   // CLOCK_MONOTONIC time of validity
	Eigen::Matrix3d R_e_i = Eigen::Matrix3d::Identity(); // chip axes -> ECEF
	Eigen::Vector3d v_e_ei_m_s = Eigen::Vector3d::Zero();
	Eigen::Vector3d p_e_ei_m = Eigen::Vector3d::Zero();
	Eigen::Vector3d b_a_m_s2 = Eigen::Vector3d::Zero();  // estimated accelerometer bias, chip axes
	Eigen::Vector3d b_g_rad_s = Eigen::Vector3d::Zero(); // estimated gyro bias, chip axes
	// The camera's mounting as estimated: camera axes into ship axes (the
	// installation's until the camera aids the filter, error_state.h).
	Eigen::Matrix3d R_s_c = Eigen::Matrix3d::Identity();
};

// Bias-corrected IMU quantities over one interval, for the error model.
struct ImuIncrement {
	double dt_s = 0;
	Eigen::Vector3d f_i_m_s2 = Eigen::Vector3d::Zero();   // specific force, corrected
	Eigen::Vector3d w_i_rad_s = Eigen::Vector3d::Zero();  // angular rate, corrected
	Eigen::Vector3d f_e_m_s2 = Eigen::Vector3d::Zero();   // specific force in ECEF (average attitude)
};

// Normal gravity in ECEF at an ECEF position, with a cache: the value is
// recomputed when the position moved more than a metre horizontally, and
// corrected for height in between (3.1e-6 m/s^2 per metre).
class GravityModel
{
public:
	Eigen::Vector3d at(const Eigen::Vector3d &p_e_m);

private:
	bool valid_ = false;
	Eigen::Vector3d p_ref_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d g_ref_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d up_ref_ = Eigen::Vector3d::Zero();
	double dg_dh_ = 0; // d|g|/dh, negative
};

// Advance the state by one IMU interval dt_s with the raw (uncorrected)
// chip readings; the state's bias estimates are removed first. Rotation by
// the Rodrigues formula (C.10), Earth rate (C.11), re-orthonormalisation
// (C.12-C.16), specific force resolved with the average attitude (C.17-C.19),
// velocity (C.21 without the double centrifugal term) and trapezoidal
// position (C.22). Returns the increment the error model needs; the caller
// sets s.t_ns to the sample's time.
ImuIncrement mechanize(NavState &s, const Eigen::Vector3d &accel_m_s2, const Eigen::Vector3d &gyro_rad_s,
		       double dt_s, GravityModel &gravity);

// Make R a rotation again (C.12-C.16).
void orthonormalize(Eigen::Matrix3d &R);

} // namespace bb::fusion
