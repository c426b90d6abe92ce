// SPDX-License-Identifier: MIT
#include <bb/fusion/error_state.h>

#include "error_model.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <cmath>

namespace bb::fusion {

ErrorModel errorModel(const NavState &s, const ImuIncrement &inc, const ProcessNoise &q)
{
	ErrorModel m;
	m.O = skew(Eigen::Vector3d(0, 0, kEarthRate_rad_s));
	m.R = s.R_e_i;
	m.Fvpsi = -skew(inc.f_e_m_s2);
	// Gravity gradient (C.63): 2 g / r along the local vertical.
	const double r = s.p_e_ei_m.norm();
	m.Fvp.setZero();
	if (r > 1e6) {
		const Eigen::Vector3d u = s.p_e_ei_m / r;
		m.Fvp = (2.0 * 9.80665 / r) * u * u.transpose();
	}
	m.inv_tau = q.gnss_error_correlation_s > 0 ? 1.0 / q.gnss_error_correlation_s : 0.0;
	return m;
}

template <int N>
Eigen::Matrix<double, N, N> timesF(const ErrorModel &m, const Eigen::Matrix<double, N, N> &P)
{
	Eigen::Matrix<double, N, N> FP = Eigen::Matrix<double, N, N>::Zero();
	FP.template middleRows<3>(kAtt) = -m.O * P.template middleRows<3>(kAtt) - m.R * P.template middleRows<3>(kBg);
	FP.template middleRows<3>(kVel) = m.Fvpsi * P.template middleRows<3>(kAtt) -
					  2.0 * m.O * P.template middleRows<3>(kVel) +
					  m.Fvp * P.template middleRows<3>(kPos) - m.R * P.template middleRows<3>(kBa);
	FP.template middleRows<3>(kPos) = P.template middleRows<3>(kVel);
	if constexpr (N > kGnssErr)
		FP.template middleRows<3>(kGnssErr) = -m.inv_tau * P.template middleRows<3>(kGnssErr);
	return FP;
}

template Covariance timesF<kStates>(const ErrorModel &, const Covariance &);

void ErrorStateFilter::predict(const NavState &s, const ImuIncrement &inc, const ProcessNoise &q)
{
	const double dt = inc.dt_s;
	const ErrorModel m = errorModel(s, inc, q);

	// P' = Phi P Phi^T + Qd with Phi = I + F dt:
	// P + dt (FP + (FP)^T) + dt^2 F (FP)^T.
	const Covariance FP = timesF<kStates>(m, P);
	const Covariance FPFt = timesF<kStates>(m, FP.transpose());
	P += dt * (FP + FP.transpose()) + (dt * dt) * FPFt;

	const double qg = q.gyro_white_rad_s_rthz * q.gyro_white_rad_s_rthz * dt;
	const double qa = q.accel_white_m_s2_rthz * q.accel_white_m_s2_rthz * dt;
	const double qba = q.accel_bias_rw_m_s2_rts * q.accel_bias_rw_m_s2_rts * dt;
	const double qbg = q.gyro_bias_rw_rad_s_rts * q.gyro_bias_rw_rad_s_rts * dt;
	P.block<3, 3>(kGnssErr, kGnssErr) +=
		(2.0 * m.inv_tau * dt) * gnssErrorCovariance(s.p_e_ei_m, q.gnss_error_sigma_m, q.gnss_error_vertical_sigma_m);
	const double qc = q.current_rw_m_s_rts * q.current_rw_m_s_rts * dt;
	P(kCur, kCur) += qc;
	P(kCur + 1, kCur + 1) += qc;
	const double qm = q.mount_rw_rad_rts * q.mount_rw_rad_rts * dt;
	for (int k = 0; k < 3; k++) {
		P(kAtt + k, kAtt + k) += qg;
		P(kVel + k, kVel + k) += qa;
		P(kBa + k, kBa + k) += qba;
		P(kBg + k, kBg + k) += qbg;
		P(kMnt + k, kMnt + k) += qm;
	}
	P = 0.5 * (P + P.transpose()).eval();
}

template <int M>
bool ErrorStateFilter::update(const Eigen::Matrix<double, M, 1> &y, const Eigen::Matrix<double, M, kStates> &H,
			      const Eigen::Matrix<double, M, M> &R, double gate_sigma, StateVector *dx, double *nis)
{
	const Eigen::Matrix<double, kStates, M> PHt = P * H.transpose();
	const Eigen::Matrix<double, M, M> S = H * PHt + R;
	const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
	if (llt.info() != Eigen::Success) {
		*nis = INFINITY;
		return false;
	}
	*nis = y.dot(llt.solve(y));
	for (int k = 0; k < M; k++) {
		if (y(k) * y(k) > gate_sigma * gate_sigma * S(k, k))
			return false;
	}
	const Eigen::Matrix<double, kStates, M> K = llt.solve(PHt.transpose()).transpose();
	*dx = K * y;
	// Joseph form: (I - KH) P (I - KH)^T + K R K^T.
	Covariance IKH = -K * H;
	IKH.diagonal().array() += 1.0;
	P = IKH * P * IKH.transpose() + K * R * K.transpose();
	P = 0.5 * (P + P.transpose()).eval();
	return true;
}

template bool ErrorStateFilter::update<1>(const Eigen::Matrix<double, 1, 1> &, const Eigen::Matrix<double, 1, kStates> &,
					  const Eigen::Matrix<double, 1, 1> &, double, StateVector *, double *);
template bool ErrorStateFilter::update<2>(const Eigen::Matrix<double, 2, 1> &, const Eigen::Matrix<double, 2, kStates> &,
					  const Eigen::Matrix<double, 2, 2> &, double, StateVector *, double *);
template bool ErrorStateFilter::update<3>(const Eigen::Matrix<double, 3, 1> &, const Eigen::Matrix<double, 3, kStates> &,
					  const Eigen::Matrix<double, 3, 3> &, double, StateVector *, double *);

Eigen::Matrix3d gnssErrorCovariance(const Eigen::Vector3d &p_e_m, double sigma_h_m, double sigma_v_m)
{
	// The geocentric direction is within 0.2 degrees of the vertical: good
	// enough to shape a noise.
	const double r = p_e_m.norm();
	const Eigen::Vector3d u = r > 0 ? Eigen::Vector3d(p_e_m / r) : Eigen::Vector3d::UnitZ();
	return sigma_h_m * sigma_h_m * Eigen::Matrix3d::Identity() +
	       (sigma_v_m * sigma_v_m - sigma_h_m * sigma_h_m) * u * u.transpose();
}

void applyCorrection(NavState &s, Eigen::Vector3d &gnss_error_e_m, Eigen::Vector2d &current_ne_m_s,
		     const StateVector &dx)
{
	s.R_e_i = (Eigen::Matrix3d::Identity() - skew(dx.segment<3>(kAtt))) * s.R_e_i;
	orthonormalize(s.R_e_i);
	s.v_e_ei_m_s -= dx.segment<3>(kVel);
	s.p_e_ei_m -= dx.segment<3>(kPos);
	s.b_a_m_s2 -= dx.segment<3>(kBa);
	s.b_g_rad_s -= dx.segment<3>(kBg);
	gnss_error_e_m -= dx.segment<3>(kGnssErr);
	current_ne_m_s -= dx.segment<2>(kCur);
	// Only when the camera moved it: a filter without camera aiding keeps
	// the installation's matrix to the bit.
	if (!dx.segment<3>(kMnt).isZero(0)) {
		s.R_s_c = (Eigen::Matrix3d::Identity() - skew(dx.segment<3>(kMnt))) * s.R_s_c;
		orthonormalize(s.R_s_c);
	}
}

} // namespace bb::fusion
