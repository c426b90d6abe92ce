// SPDX-License-Identifier: MIT
#include "measurement_models.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

MeasurementModel<3> gnssPositionModel(const NavState &x, const Eigen::Vector3d &l_i_sa,
				      const Eigen::Vector3d &gnss_err_e_m)
{
	MeasurementModel<3> m;
	const Eigen::Vector3d lever_e = x.R_e_i * l_i_sa;
	m.h = x.p_e_ei_m + lever_e + gnss_err_e_m;
	m.H.setZero();
	m.H.block<3, 3>(0, kAtt) = skew(lever_e);
	m.H.block<3, 3>(0, kPos) = -Eigen::Matrix3d::Identity();
	m.H.block<3, 3>(0, kGnssErr) = -Eigen::Matrix3d::Identity();
	return m;
}

MeasurementModel<3> gnssVelocityModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				      const Eigen::Vector3d &l_i_sa)
{
	MeasurementModel<3> m;
	const Eigen::Vector3d w_i = gyro_rad_s - x.b_g_rad_s;
	const Eigen::Vector3d u_e = x.R_e_i * w_i.cross(l_i_sa);
	m.h = x.v_e_ei_m_s + u_e;
	m.H.setZero();
	m.H.block<3, 3>(0, kAtt) = skew(u_e);
	m.H.block<3, 3>(0, kVel) = -Eigen::Matrix3d::Identity();
	// The rate is corrected by the bias estimate: a bias error db turns the
	// lever arm the other way, dh = R (l x db). At 50 m and the initial
	// 0.005 rad/s of gyro bias sigma that is 0.25 m/s, more than the
	// velocity's own sigma; left out, the filter would read it as a
	// velocity or tilt error.
	m.H.block<3, 3>(0, kBg) = -x.R_e_i * skew(l_i_sa);
	return m;
}

double headingOf(const Eigen::Matrix3d &R_n_b, Eigen::RowVector3d *d_da)
{
	const double r00 = R_n_b(0, 0), r10 = R_n_b(1, 0), r20 = R_n_b(2, 0);
	const double d = std::max(r00 * r00 + r10 * r10, 1e-12);
	if (d_da)
		*d_da << -r00 * r20 / d, -r10 * r20 / d, 1.0;
	return std::atan2(r10, r00);
}

MeasurementModel<1> headingModel(const NavState &x, const Eigen::Matrix3d &R_i_b)
{
	MeasurementModel<1> m;
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Matrix3d R_n_e = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose();
	const Eigen::Matrix3d R_n_b = R_n_e * x.R_e_i * R_i_b;
	Eigen::RowVector3d dpsi_da;
	m.h(0) = headingOf(R_n_b, &dpsi_da);
	// The local north moves with the position too (meridian convergence,
	// tan(lat) / R per metre east, 1e-6 rad/m at 80 degrees): left out, a
	// position error of metres turns north by microradians.
	m.H.setZero();
	m.H.block<1, 3>(0, kAtt) = -dpsi_da * R_n_e;
	return m;
}

} // namespace bb::fusion
