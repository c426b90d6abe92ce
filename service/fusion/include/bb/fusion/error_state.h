// SPDX-License-Identifier: MIT
// The error-state Kalman filter of the INS (dissertation Appendix C.4,
// Groves ch. 14.2), extended by a first-order Gauss-Markov model of the GNSS
// position error.
//
// Error states (an estimate minus the truth):
//   0- 2  dpsi   attitude, ECEF: R_e_i(estimate) = (I + [dpsi x]) R_e_i(true)
//   3- 5  dv     velocity, ECEF
//   6- 8  dp     position, ECEF
//   9-11  dba    accelerometer bias, chip axes
//  12-14  dbg    gyro bias, chip axes
//  15-17  dbn    GNSS position error, ECEF
//  18-20  dm     camera mounting, ship axes: R_s_c(estimate) = (I + [dm x]) R_s_c(true)
//  21-22  dc     water current, north and east (local level), m/s
// The GNSS error states are ours: a receiver's position error is correlated over
// tens of seconds (multipath, ionosphere, the receiver's own filter). A
// filter that takes each fix as independent averages the fixes and reports a
// position covariance far smaller than its error; with the error modelled,
// the reported covariance stays honest (docs/FUSION.md, NEES). The current
// is what a speed log's water speed needs to become a velocity over ground
// (a random walk; without a speed log nothing observes it and it only keeps
// its variance, coupled to nothing). The camera's mounting is the
// installation's R_s_c, refined by what the camera sees (camera_update.cpp):
// without camera aiding its variance is zero and nothing changes it.
//
// Discrete propagation is first order, Phi = I + F dt, written out by blocks
// because F is sparse (about 2,500 multiply-adds instead of 12,000 for a
// dense 18x18 product). Updates use the Joseph form and keep P symmetric.
#pragma once

#include <bb/fusion/nav_state.h>

#include <Eigen/Core>

namespace bb::fusion {

constexpr int kStates = 23;
constexpr int kAtt = 0, kVel = 3, kPos = 6, kBa = 9, kBg = 12, kGnssErr = 15, kMnt = 18, kCur = 21;

using StateVector = Eigen::Matrix<double, kStates, 1>;
using Covariance = Eigen::Matrix<double, kStates, kStates>;

// Continuous-time noise of the error model, root-PSDs as in the config.
struct ProcessNoise {
	double accel_white_m_s2_rthz = 0;
	double gyro_white_rad_s_rthz = 0;
	double accel_bias_rw_m_s2_rts = 0;
	double gyro_bias_rw_rad_s_rts = 0;
	double gnss_error_sigma_m = 0;      // steady-state 1-sigma of the GNSS position error, per horizontal axis
	double gnss_error_vertical_sigma_m = 0;
	double gnss_error_correlation_s = 60;
	double current_rw_m_s_rts = 0;      // random walk of the water current, per horizontal axis
	double mount_rw_rad_rts = 0;        // random walk of the camera's mounting, per axis (a bracket that settles)
};

class ErrorStateFilter
{
public:
	Covariance P = Covariance::Identity();

	// Propagate P over one IMU increment at the (post-mechanization) state.
	void predict(const NavState &s, const ImuIncrement &inc, const ProcessNoise &q);

	// Measurement update with innovation y = z - h(x), model y = H dx + v,
	// v ~ N(0, R). The innovation is gated: its normalised squared length
	// (NIS) above gate_sigma^2 * M rejects it for M = 1; for M > 1 the gate
	// is on each component's own normalised innovation. Returns true and
	// the error estimate dx when accepted; *nis always gets the NIS.
	template <int M>
	bool update(const Eigen::Matrix<double, M, 1> &y, const Eigen::Matrix<double, M, kStates> &H,
		    const Eigen::Matrix<double, M, M> &R, double gate_sigma, StateVector *dx, double *nis);
};

// Steady-state covariance of the GNSS error in ECEF at position p_e_m:
// diag(h^2, h^2, v^2) in the local level frame.
Eigen::Matrix3d gnssErrorCovariance(const Eigen::Vector3d &p_e_m, double sigma_h_m, double sigma_v_m);

// Feed an estimated error back into the nominal state (closed loop, C.92-C.95
// with the bias, GNSS-error and mounting states); the GNSS error and current
// estimates are the caller's and are corrected in place.
void applyCorrection(NavState &s, Eigen::Vector3d &gnss_error_e_m, Eigen::Vector2d &current_ne_m_s,
		     const StateVector &dx);

} // namespace bb::fusion
