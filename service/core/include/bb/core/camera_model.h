// SPDX-License-Identifier: MIT
// The camera model: pinhole with OpenCV's distortion (k1, k2, p1, p2, k3),
// the one implementation the overlays (and later the vision code) project
// with. It equals cv::projectPoints to 0.01 px inside the image
// (tests/unit/core/test_camera_model.cpp).
//
// Frame c (docs/FRAMES.md): x right, y down, z forward (optical axis).
// Pixels follow OpenCV: origin at the top-left corner, pixel centres on
// integer coordinates.
//
// The polynomial distortion folds back far outside the calibrated field:
// beyond the radius where r(1 + k1 r^2 + k2 r^4 + k3 r^6) stops growing, a
// point would land back inside the image. project() refuses such points, so
// that nothing behind the lens's valid field is ever drawn.
#pragma once

#include <Eigen/Core>

#include <array>

namespace bb {

class CameraModel
{
public:
	CameraModel() = default;
	CameraModel(int width_px, int height_px, double fx, double fy, double cx, double cy,
		    const std::array<double, 5> &dist);

	// Pixel of a point in the camera frame. False when it is behind the
	// camera (z below min_z_m) or outside the distortion's valid field.
	bool project(const Eigen::Vector3d &p_c, Eigen::Vector2d *uv_px, double min_z_m = 0.1) const;
	// The same for a normalised image point (x/z, y/z).
	bool projectNormalized(const Eigen::Vector2d &xy, Eigen::Vector2d *uv_px) const;
	// The normalised image point (x/z, y/z) of a pixel: the inverse of
	// projectNormalized() by Newton's method on the distortion (exact to
	// 1e-9 px where the distortion is valid). False when it does not
	// converge or lands outside the valid field.
	bool undistort(const Eigen::Vector2d &uv_px, Eigen::Vector2d *xy) const;
	// The unit ray (camera axes) through a pixel: undistort()'s point as a
	// unit vector (the pinhole's where the distortion has no inverse).
	Eigen::Vector3d unprojectRay(const Eigen::Vector2d &uv_px) const;
	// Inside the image, with a margin (pixels; negative shrinks).
	bool inImage(const Eigen::Vector2d &uv_px, double margin_px = 0) const;

	int width() const { return w_; }
	int height() const { return h_; }
	double fx() const { return fx_; }
	double fy() const { return fy_; }
	double cx() const { return cx_; }
	double cy() const { return cy_; }
	const std::array<double, 5> &distortion() const { return d_; }
	// Largest normalised radius^2 at which the distortion is still valid.
	double maxRadius2() const { return r2_max_; }

private:
	int w_ = 1280, h_ = 720;
	double fx_ = 1000, fy_ = 1000, cx_ = 639.5, cy_ = 359.5;
	std::array<double, 5> d_{0, 0, 0, 0, 0};
	double r2_max_ = 1e6;
};

} // namespace bb
