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

MeasurementModel<2> waterVelocityModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				       const Eigen::Vector3d &l_i_sl, const Eigen::Matrix3d &R_i_b,
				       const Eigen::Vector2d &current_ne_m_s)
{
	const MeasurementModel<3> vm = gnssVelocityModel(x, gyro_rad_s, l_i_sl);
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Matrix3d R_n_e = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose();
	Eigen::RowVector3d dpsi_da;
	const double psi = headingOf(R_n_e * x.R_e_i * R_i_b, &dpsi_da);
	// Rows: ahead and starboard unit vectors in NED, horizontal.
	Eigen::Matrix<double, 2, 3> U;
	U << std::cos(psi), std::sin(psi), 0.0, -std::sin(psi), std::cos(psi), 0.0;
	const Eigen::Vector3d v_n = R_n_e * vm.h;
	const Eigen::Vector3d vw_n(v_n.x() - current_ne_m_s.x(), v_n.y() - current_ne_m_s.y(), 0.0);
	MeasurementModel<2> m;
	m.h = U * vw_n;
	m.H = U * R_n_e * vm.H;
	// The axes turn with the heading: d(ahead)/dpsi = starboard component,
	// d(starboard)/dpsi = -ahead component; the heading's error is
	// dpsi_da R_n_e dpsi_e (headingModel).
	m.H.block<2, 3>(0, kAtt) -= Eigen::Vector2d(m.h(1), -m.h(0)) * (dpsi_da * R_n_e);
	// The current is subtracted: H = -dh/dc = +U.
	m.H.block<2, 2>(0, kCur) = U.leftCols<2>();
	return m;
}

MeasurementModel<1> rateOfTurnModel(const NavState &x, const Eigen::Vector3d &gyro_rad_s,
				    const Eigen::Matrix3d &R_i_b)
{
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	const Eigen::Matrix3d R_n_b = R_e_n.transpose() * x.R_e_i * R_i_b;
	const Eigen::Matrix3d R_b_i = R_i_b.transpose();
	// The local level frame's rate: Earth rate and transport rate.
	const double L = deg2rad(g.lat_deg);
	const Eigen::Vector3d v_n = R_e_n.transpose() * x.v_e_ei_m_s;
	const double RN = meridianRadius_m(g.lat_deg) + g.h_m, RE = transverseRadius_m(g.lat_deg) + g.h_m;
	const Eigen::Vector3d w_in(kEarthRate_rad_s * std::cos(L) + v_n.y() / RE, -v_n.x() / RN,
				   -kEarthRate_rad_s * std::sin(L) - v_n.y() * std::tan(L) / RE);
	const Eigen::Vector3d w_nb = R_b_i * (gyro_rad_s - x.b_g_rad_s) - R_n_b.transpose() * w_in;
	// ZYX Euler rates: psi' = (sin phi w_y + cos phi w_z) / cos theta.
	const double phi = std::atan2(R_n_b(2, 1), R_n_b(2, 2));
	const double th = -std::asin(std::clamp(R_n_b(2, 0), -1.0, 1.0));
	const double psi = std::atan2(R_n_b(1, 0), R_n_b(0, 0));
	const double sf = std::sin(phi), cf = std::cos(phi), ct = std::cos(th), tt = std::tan(th);
	const Eigen::RowVector3d dh_dw(0.0, sf / ct, cf / ct);
	MeasurementModel<1> m;
	m.h(0) = dh_dw.dot(w_nb);
	m.H.setZero();
	// Bias: w_nb moves by -R_b_i db.
	m.H.block<1, 3>(0, kBg) = dh_dw * R_b_i;
	// Attitude: a small rotation a_n on the left of R_n_b changes the Euler
	// angles by d(phi) = (c psi a_x + s psi a_y) / c theta, d(theta) =
	// -s psi a_x + c psi a_y, and turns the frame rate seen in the body,
	// d(w_nb) = -R_b_n [w_in x] a_n.
	const double sp = std::sin(psi), cp = std::cos(psi);
	const double dh_dphi = (cf * w_nb.y() - sf * w_nb.z()) / ct, dh_dth = m.h(0) * tt;
	const Eigen::RowVector3d dphi_da(cp / ct, sp / ct, 0.0), dth_da(-sp, cp, 0.0);
	const Eigen::RowVector3d dh_da = dh_dphi * dphi_da + dh_dth * dth_da - dh_dw * R_n_b.transpose() * skew(w_in);
	m.H.block<1, 3>(0, kAtt) = -dh_da * R_e_n.transpose();
	return m;
}

MeasurementModel<2> rollPitchModel(const NavState &x, const Eigen::Matrix3d &R_i_b)
{
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Matrix3d R_n_e = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose();
	const Eigen::Matrix3d R_n_b = R_n_e * x.R_e_i * R_i_b;
	const double th = -std::asin(std::clamp(R_n_b(2, 0), -1.0, 1.0));
	const double psi = std::atan2(R_n_b(1, 0), R_n_b(0, 0));
	MeasurementModel<2> m;
	m.h << std::atan2(R_n_b(2, 1), R_n_b(2, 2)), th;
	// A small rotation a_n on the left of R_n_b moves the Euler angles by
	// d(phi) = (c psi a_x + s psi a_y) / c theta, d(theta) = -s psi a_x +
	// c psi a_y (as in rateOfTurnModel); the level does not depend on the
	// rotation about the vertical. As for the heading, the local level's
	// turn with the position (1 / R per metre) is left out.
	const double ct = std::max(std::cos(th), 1e-6), sp = std::sin(psi), cp = std::cos(psi);
	Eigen::Matrix<double, 2, 3> d_da;
	d_da << cp / ct, sp / ct, 0.0, -sp, cp, 0.0;
	m.H.setZero();
	m.H.block<2, 3>(0, kAtt) = -d_da * R_n_e;
	return m;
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

MeasurementModel<2> cameraMarkModel(const NavState &x, const Eigen::Matrix3d &R_i_s, const Eigen::Vector3d &l_i_ic_m,
				    const Eigen::Vector3d &p_e_mark_m, Eigen::Vector3d *p_c_m)
{
	MeasurementModel<2> m;
	m.H.setZero();
	const Eigen::Matrix3d R_e_s = x.R_e_i * R_i_s;
	const Eigen::Matrix3d R_c_e = (R_e_s * x.R_s_c).transpose();
	const Eigen::Vector3d r_e = p_e_mark_m - x.p_e_ei_m - x.R_e_i * l_i_ic_m; // camera to mark
	const Eigen::Vector3d p_c = R_c_e * r_e;
	*p_c_m = p_c;
	if (!(p_c.z() > 0)) {
		m.h.setZero();
		return m;
	}
	m.h << p_c.x() / p_c.z(), p_c.y() / p_c.z();
	Eigen::Matrix<double, 2, 3> d_dpc;
	d_dpc << 1 / p_c.z(), 0, -p_c.x() / (p_c.z() * p_c.z()), 0, 1 / p_c.z(), -p_c.y() / (p_c.z() * p_c.z());
	// An attitude error turns the camera about the IMU: d p_c = R_c_e
	// [(mark - IMU) x] dpsi; a position error moves it, -R_c_e dp; a
	// mounting error turns it in the ship's axes, R_c_s [r_s x] dm.
	const Eigen::Vector3d from_imu_e = p_e_mark_m - x.p_e_ei_m;
	const Eigen::Vector3d r_s = R_e_s.transpose() * r_e;
	m.H.block<2, 3>(0, kAtt) = -d_dpc * R_c_e * skew(from_imu_e);
	m.H.block<2, 3>(0, kPos) = d_dpc * R_c_e;
	m.H.block<2, 3>(0, kMnt) = -d_dpc * x.R_s_c.transpose() * skew(r_s);
	return m;
}

MeasurementModel<2> horizonModel(const NavState &x, const Eigen::Matrix3d &R_i_s)
{
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Vector3d d_e = rotationEcefFromNed(g.lat_deg, g.lon_deg).col(2); // local down
	const Eigen::Matrix3d R_e_s = x.R_e_i * R_i_s;
	const Eigen::Vector3d d_s = R_e_s.transpose() * d_e;
	const Eigen::Vector3d d = x.R_s_c.transpose() * d_s;
	MeasurementModel<2> m;
	m.h << std::atan2(-d.x(), d.y()), std::asin(std::clamp(d.z(), -1.0, 1.0));
	const double q = std::max(d.x() * d.x() + d.y() * d.y(), 1e-12);
	Eigen::Matrix<double, 2, 3> d_dd;
	d_dd << -d.y() / q, d.x() / q, 0, 0, 0, 1 / std::sqrt(std::max(1 - d.z() * d.z(), 1e-12));
	// d_c = R_c_e (d_e + [d_e x] dpsi) and R_c_s (d_s + [d_s x] dm).
	m.H.setZero();
	m.H.block<2, 3>(0, kAtt) = -d_dd * (R_e_s * x.R_s_c).transpose() * skew(d_e);
	m.H.block<2, 3>(0, kMnt) = -d_dd * x.R_s_c.transpose() * skew(d_s);
	return m;
}

} // namespace bb::fusion
