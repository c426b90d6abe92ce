// SPDX-License-Identifier: MIT
#include <bb/fusion/nav_state.h>

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <cmath>

namespace bb::fusion {

namespace {

const Eigen::Matrix3d &earthRateSkew()
{
	static const Eigen::Matrix3d O = skew(Eigen::Vector3d(0, 0, kEarthRate_rad_s));
	return O;
}

// sin(a)/a, (1-cos a)/a^2 and (1 - sin(a)/a)/a^2 with their series near 0.
void rodriguesCoefficients(double a, double *s1, double *s2, double *s3)
{
	if (a < 1e-4) {
		const double a2 = a * a;
		*s1 = 1 - a2 / 6;
		*s2 = 0.5 - a2 / 24;
		*s3 = 1.0 / 6 - a2 / 120;
		return;
	}
	*s1 = std::sin(a) / a;
	*s2 = (1 - std::cos(a)) / (a * a);
	*s3 = (1 - *s1) / (a * a);
}

} // namespace

Eigen::Vector3d GravityModel::at(const Eigen::Vector3d &p_e_m)
{
	if (valid_) {
		const Eigen::Vector3d d = p_e_m - p_ref_;
		const double dh = d.dot(up_ref_);
		if ((d - dh * up_ref_).squaredNorm() < 1.0 && std::fabs(dh) < 50.0)
			return g_ref_ - dg_dh_ * dh * up_ref_;
	}
	const Geodetic g = ecefToGeodetic(p_e_m);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	g_ref_ = R_e_n * normalGravityNed_m_s2(g.lat_deg, g.h_m);
	up_ref_ = -R_e_n.col(2);
	dg_dh_ = normalGravity_m_s2(g.lat_deg, g.h_m + 1.0) - normalGravity_m_s2(g.lat_deg, g.h_m);
	p_ref_ = p_e_m;
	valid_ = true;
	return g_ref_;
}

void orthonormalize(Eigen::Matrix3d &R)
{
	Eigen::Vector3d r1 = R.row(0), r2 = R.row(1), r3 = R.row(2);
	const double d12 = r1.dot(r2), d13 = r1.dot(r3), d23 = r2.dot(r3);
	const Eigen::Vector3d n1 = r1 - 0.5 * d12 * r2 - 0.5 * d13 * r3;
	const Eigen::Vector3d n2 = r2 - 0.5 * d12 * r1 - 0.5 * d23 * r3;
	const Eigen::Vector3d n3 = r3 - 0.5 * d13 * r1 - 0.5 * d23 * r2;
	R.row(0) = 2.0 / (1.0 + n1.squaredNorm()) * n1;
	R.row(1) = 2.0 / (1.0 + n2.squaredNorm()) * n2;
	R.row(2) = 2.0 / (1.0 + n3.squaredNorm()) * n3;
}

ImuIncrement mechanize(NavState &s, const Eigen::Vector3d &accel_m_s2, const Eigen::Vector3d &gyro_rad_s,
		       double dt_s, GravityModel &gravity)
{
	ImuIncrement inc;
	inc.dt_s = dt_s;
	inc.f_i_m_s2 = accel_m_s2 - s.b_a_m_s2;
	inc.w_i_rad_s = gyro_rad_s - s.b_g_rad_s;

	const Eigen::Vector3d alpha = inc.w_i_rad_s * dt_s;
	const double a = alpha.norm();
	double s1, s2, s3;
	rodriguesCoefficients(a, &s1, &s2, &s3);
	const Eigen::Matrix3d A = skew(alpha), A2 = A * A;
	const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
	const Eigen::Matrix3d &O = earthRateSkew();

	const Eigen::Matrix3d R_prev = s.R_e_i;
	// Average attitude over the interval, for resolving the specific force.
	Eigen::Matrix3d R_avg = R_prev * (I + s2 * A + s3 * A2) - 0.5 * O * R_prev * dt_s;
	orthonormalize(R_avg);
	s.R_e_i = R_prev * (I + s1 * A + s2 * A2) - O * R_prev * dt_s;
	orthonormalize(s.R_e_i);

	inc.f_e_m_s2 = R_avg * inc.f_i_m_s2;
	const Eigen::Vector3d g = gravity.at(s.p_e_ei_m);
	const Eigen::Vector3d v_prev = s.v_e_ei_m_s;
	s.v_e_ei_m_s = v_prev + (inc.f_e_m_s2 + g - 2.0 * O * v_prev) * dt_s;
	s.p_e_ei_m += 0.5 * (v_prev + s.v_e_ei_m_s) * dt_s;
	return inc;
}

} // namespace bb::fusion
