// SPDX-License-Identifier: MIT
#include <bb/core/camera_model.h>

#include <Eigen/Dense>

#include <cmath>

namespace bb {

CameraModel::CameraModel(int width_px, int height_px, double fx, double fy, double cx, double cy,
			 const std::array<double, 5> &dist)
	: w_(width_px), h_(height_px), fx_(fx), fy_(fy), cx_(cx), cy_(cy), d_(dist)
{
	// Find where the radial distortion stops increasing: d/dr of
	// r (1 + k1 r^2 + k2 r^4 + k3 r^6) = 1 + 3 k1 r^2 + 5 k2 r^4 + 7 k3 r^6.
	// Scan r^2 up to a field far wider than any camera's (about 170 deg).
	const double k1 = d_[0], k2 = d_[1], k3 = d_[4];
	r2_max_ = 1e6;
	if (k1 != 0 || k2 != 0 || k3 != 0) {
		for (double r2 = 0; r2 < 150.0; r2 += 0.001) {
			if (1 + 3 * k1 * r2 + 5 * k2 * r2 * r2 + 7 * k3 * r2 * r2 * r2 <= 0) {
				r2_max_ = r2;
				break;
			}
		}
		if (r2_max_ == 1e6)
			r2_max_ = 150.0;
	}
}

bool CameraModel::projectNormalized(const Eigen::Vector2d &xy, Eigen::Vector2d *uv) const
{
	const double x = xy.x(), y = xy.y();
	const double r2 = x * x + y * y;
	if (r2 > r2_max_)
		return false;
	const double k1 = d_[0], k2 = d_[1], p1 = d_[2], p2 = d_[3], k3 = d_[4];
	// As cv::projectPoints: radial then tangential, then the intrinsics.
	const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
	const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
	const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
	*uv = Eigen::Vector2d(fx_ * xd + cx_, fy_ * yd + cy_);
	return true;
}

bool CameraModel::undistort(const Eigen::Vector2d &uv, Eigen::Vector2d *xy) const
{
	const Eigen::Vector2d target((uv.x() - cx_) / fx_, (uv.y() - cy_) / fy_);
	const double k1 = d_[0], k2 = d_[1], p1 = d_[2], p2 = d_[3], k3 = d_[4];
	Eigen::Vector2d p = target;
	for (int it = 0; it < 30; it++) {
		const double x = p.x(), y = p.y(), r2 = x * x + y * y;
		const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
		const double dradial = k1 + r2 * (2 * k2 + 3 * k3 * r2); // d radial / d r2
		const Eigen::Vector2d f(x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) - target.x(),
					y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y - target.y());
		Eigen::Matrix2d J;
		J << radial + 2 * x * x * dradial + 2 * p1 * y + 6 * p2 * x, 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y,
			2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y, radial + 2 * y * y * dradial + 6 * p1 * y + 2 * p2 * x;
		const double det = J.determinant();
		if (!(std::fabs(det) > 1e-12))
			return false;
		const Eigen::Vector2d step = J.inverse() * f;
		p -= step;
		if (step.norm() < 1e-13) {
			if (p.squaredNorm() > r2_max_)
				return false;
			*xy = p;
			return true;
		}
	}
	return false;
}

bool CameraModel::project(const Eigen::Vector3d &p_c, Eigen::Vector2d *uv, double min_z_m) const
{
	if (!(p_c.z() >= min_z_m))
		return false;
	return projectNormalized(Eigen::Vector2d(p_c.x() / p_c.z(), p_c.y() / p_c.z()), uv);
}

Eigen::Vector3d CameraModel::unprojectRay(const Eigen::Vector2d &uv) const
{
	// undistort()'s ray; outside the distortion's valid field (where it
	// has none) the pinhole's, which is what the pixel would be without it.
	Eigen::Vector2d xy;
	if (!undistort(uv, &xy))
		xy = Eigen::Vector2d((uv.x() - cx_) / fx_, (uv.y() - cy_) / fy_);
	return Eigen::Vector3d(xy.x(), xy.y(), 1).normalized();
}

bool CameraModel::inImage(const Eigen::Vector2d &uv, double margin) const
{
	return uv.x() >= -0.5 - margin && uv.y() >= -0.5 - margin && uv.x() <= w_ - 0.5 + margin &&
	       uv.y() <= h_ - 0.5 + margin;
}

} // namespace bb
