// SPDX-License-Identifier: MIT
#include <bb/vision/object_track.h>

#include <Eigen/Dense>

#include <cerrno>
#include <cmath>

namespace bb::vision {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

namespace {

bool isRotation(const Matrix3d &R)
{
	return R.allFinite() && (R.transpose() * R - Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

bool observationOk(const TrackObservation &o)
{
	return o.uv_px.allFinite() && o.sigma_px > 0 && o.sigma_px < 1e4 && o.sigma_att_rad > 0 &&
	       o.sigma_att_rad < 0.5 && o.camera_height_m > 0 && o.camera_height_m <= 2000 && o.sigma_height_m > 0 &&
	       o.sigma_height_m < 100 && o.sigma_heave_m >= 0 && o.sigma_heave_m < 100 && isRotation(o.R_n_c);
}

Matrix3d skew(const Vector3d &a)
{
	Matrix3d m;
	m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
	return m;
}

// Pixel of p (local NED from the camera) and its Jacobian d uv / d p_c.
bool projectWithJacobian(const CameraModel &cam, const Vector3d &p_c, Vector2d *uv, Eigen::Matrix<double, 2, 3> *J)
{
	if (!cam.project(p_c, uv, 1e-3))
		return false;
	// Central differences at a step relative to the range: the model is
	// smooth inside its valid field (project() refused the rest).
	const double h = 1e-6 * p_c.norm();
	for (int k = 0; k < 3; k++) {
		Vector3d a = p_c, b = p_c;
		a(k) += h;
		b(k) -= h;
		Vector2d ua, ub;
		if (!cam.project(a, &ua, 1e-3) || !cam.project(b, &ub, 1e-3))
			return false;
		J->col(k) = (ua - ub) / (2 * h);
	}
	return true;
}

} // namespace

bool seaPoint_n(const CameraModel &cam, const Vector2d &uv, const Matrix3d &R_n_c, double h, double R,
		Vector3d *p)
{
	const Vector3d r = R_n_c * cam.unprojectRay(uv);
	// |lambda r - c|^2 = R^2 with the sphere's centre c = (0, 0, R + h):
	// lambda^2 - 2 lambda r_d (R + h) + h (2R + h) = 0, the nearer root.
	const double b = r.z() * (R + h), disc = b * b - h * (2 * R + h);
	if (!(r.z() > 0) || !(disc > 0))
		return false;
	*p = (b - std::sqrt(disc)) * r;
	return true;
}

int ObjectTrack::init(double t_s, const CameraModel &cam, const TrackObservation &o, const TrackParams &p)
{
	if (!std::isfinite(t_s) || !observationOk(o) || !(p.accel_psd_m2_s3 >= 0) || !(p.init_speed_sigma_m_s > 0) ||
	    !(p.init_vertical_sigma_m_s > 0) || !(p.earth_radius_m > 1e5) || !(p.gate_nis > 0))
		return -EINVAL;
	Vector3d p0;
	if (!seaPoint_n(cam, o.uv_px, o.R_n_c, o.camera_height_m, p.earth_radius_m, &p0))
		return -ERANGE;
	// First-order propagation of the pixel (2), attitude (3) and height
	// (1) errors through the sea intersection, by central differences.
	Eigen::Matrix<double, 3, 6> J;
	Eigen::Matrix<double, 6, 1> sig;
	sig << o.sigma_px, o.sigma_px, o.sigma_att_rad, o.sigma_att_rad, o.sigma_att_rad,
		std::hypot(o.sigma_height_m, o.sigma_heave_m);
	for (int k = 0; k < 6; k++) {
		const double step = 1e-3 * sig(k);
		Vector3d pa, pb;
		auto at = [&](double d, Vector3d *out) {
			Vector2d uv = o.uv_px;
			Matrix3d R = o.R_n_c;
			double h = o.camera_height_m;
			if (k < 2)
				uv(k) += d;
			else if (k < 5)
				R = (Matrix3d::Identity() + skew(Vector3d::Unit(k - 2) * d)) * R; // small rotation, left
			else
				h += d;
			return seaPoint_n(cam, uv, R, h, p.earth_radius_m, out);
		};
		if (!at(step, &pa) || !at(-step, &pb))
			return -ERANGE; // within a thousandth of a sigma of the horizon
		J.col(k) = (pa - pb) / (2 * step);
	}
	p_ = p;
	x_.setZero();
	x_.head<3>() = p0;
	P_.setZero();
	P_.topLeftCorner<3, 3>() = J * sig.cwiseAbs2().asDiagonal() * J.transpose();
	P_(3, 3) = P_(4, 4) = p.init_speed_sigma_m_s * p.init_speed_sigma_m_s;
	P_(5, 5) = p.init_vertical_sigma_m_s * p.init_vertical_sigma_m_s;
	t_s_ = t_s;
	nis_ = 0;
	started_ = true;
	return 0;
}

void ObjectTrack::predict(double t_s)
{
	if (!started_ || !(t_s > t_s_))
		return;
	const double dt = t_s - t_s_, q = p_.accel_psd_m2_s3;
	Mat6 F = Mat6::Identity();
	F.topRightCorner<3, 3>() = dt * Matrix3d::Identity();
	Mat6 Q = Mat6::Zero();
	Q.topLeftCorner<3, 3>() = q * dt * dt * dt / 3 * Matrix3d::Identity();
	Q.topRightCorner<3, 3>() = Q.bottomLeftCorner<3, 3>() = q * dt * dt / 2 * Matrix3d::Identity();
	Q.bottomRightCorner<3, 3>() = q * dt * Matrix3d::Identity();
	// Horizontal only (the block of the down axis stays zero).
	for (int k : {2, 5}) {
		Q.row(k).setZero();
		Q.col(k).setZero();
	}
	const double rho2 = x_(0) * x_(0) + x_(1) * x_(1);
	x_ = F * x_;
	// The sea's curvature: the object's depth below the camera grows with
	// its range as rho^2 / 2R (the Jacobian terms, rho / R ~ 1e-3 of the
	// horizontal ones, are left out).
	x_(2) += (x_(0) * x_(0) + x_(1) * x_(1) - rho2) / (2 * p_.earth_radius_m);
	P_ = F * P_ * F.transpose() + Q;
	t_s_ = t_s;
}

int ObjectTrack::update(double t_s, const CameraModel &cam, const TrackObservation &o)
{
	if (!started_ || !std::isfinite(t_s) || !observationOk(o))
		return -EINVAL;
	predict(t_s);
	const Vector3d p = x_.head<3>();
	const Vector3d p_c = o.R_n_c.transpose() * p;
	Vector2d uv;
	Eigen::Matrix<double, 2, 3> Jc;
	if (!projectWithJacobian(cam, p_c, &uv, &Jc))
		return -ERANGE;
	Eigen::Matrix<double, 2, 6> H = Eigen::Matrix<double, 2, 6>::Zero();
	H.leftCols<3>() = Jc * o.R_n_c.transpose();
	// Attitude error delta (R_n_c = (I + [delta]x) R_hat): p_c = R_hat^T (p + [p]x delta).
	const Eigen::Matrix<double, 2, 3> Ja = Jc * o.R_n_c.transpose() * skew(p);
	// Heave moves the camera along local down: the object's p by -dh e_d.
	const Eigen::Vector2d Jh = Jc * o.R_n_c.transpose().col(2);
	const Eigen::Matrix2d R = o.sigma_px * o.sigma_px * Eigen::Matrix2d::Identity() +
				  o.sigma_att_rad * o.sigma_att_rad * Ja * Ja.transpose() +
				  o.sigma_heave_m * o.sigma_heave_m * Jh * Jh.transpose();
	const Vector2d y = o.uv_px - uv;
	const Eigen::Matrix2d S = H * P_ * H.transpose() + R;
	const Eigen::Matrix2d Si = S.inverse();
	nis_ = y.dot(Si * y);
	if (!(nis_ <= p_.gate_nis))
		return 1;
	const Eigen::Matrix<double, 6, 2> K = P_ * H.transpose() * Si;
	x_ += K * y;
	const Mat6 IKH = Mat6::Identity() - K * H;
	P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose(); // Joseph form
	return 0;
}

double ObjectTrack::range_m() const
{
	return std::hypot(x_(0), x_(1));
}

double ObjectTrack::sigmaRange_m() const
{
	const double r = std::max(range_m(), 1e-9);
	const Vector2d g(x_(0) / r, x_(1) / r);
	return std::sqrt(g.dot(P_.topLeftCorner<2, 2>() * g));
}

double ObjectTrack::bearing_rad() const
{
	const double b = std::atan2(x_(1), x_(0));
	return b < 0 ? b + 2 * M_PI : b;
}

double ObjectTrack::sigmaBearing_rad() const
{
	const double r2 = std::max(x_(0) * x_(0) + x_(1) * x_(1), 1e-18);
	const Vector2d g(-x_(1) / r2, x_(0) / r2);
	return std::sqrt(g.dot(P_.topLeftCorner<2, 2>() * g));
}

} // namespace bb::vision
