// SPDX-License-Identifier: MIT
// The camera model against OpenCV's projectPoints, the reference the
// simulator's truth uses: 0.01 px over the image, with and without
// distortion; and the refusal of points behind the camera or outside the
// distortion's valid field.
#include <bb/core/camera_model.h>

#include <opencv2/calib3d.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

double worstAgainstOpenCv(const bb::CameraModel &m, int n, double max_xy)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-max_xy, max_xy), z(1, 3000);
	std::vector<cv::Point3d> pts;
	for (int i = 0; i < n; i++) {
		const double d = z(rng);
		pts.emplace_back(u(rng) * d, u(rng) * d, d);
	}
	cv::Mat K = (cv::Mat_<double>(3, 3) << m.fx(), 0, m.cx(), 0, m.fy(), m.cy(), 0, 0, 1);
	std::vector<double> dist(m.distortion().begin(), m.distortion().end());
	std::vector<cv::Point2d> uv;
	cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, uv);
	double worst = 0;
	for (int i = 0; i < n; i++) {
		Eigen::Vector2d ours;
		EXPECT_TRUE(m.project(Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z), &ours));
		worst = std::max(worst, (ours - Eigen::Vector2d(uv[i].x, uv[i].y)).norm());
	}
	return worst;
}

} // namespace

TEST(CameraModel, MatchesOpenCvProjectPoints)
{
	// The Paranagua camera (spec 6.4) at 1920x880, a wide-angle camera
	// with barrel distortion, and one with tangential terms.
	const bb::CameraModel pinhole(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});
	const bb::CameraModel barrel(1280, 720, 700, 700, 640, 360, {-0.28, 0.09, 0, 0, -0.012});
	const bb::CameraModel tangential(1280, 720, 1000, 1010, 630, 350, {-0.1, 0.02, 0.001, -0.0015, 0});
	const double a = worstAgainstOpenCv(pinhole, 2000, 1.2);
	const double b = worstAgainstOpenCv(barrel, 2000, 0.9);
	const double c = worstAgainstOpenCv(tangential, 2000, 0.6);
	std::printf("worst difference to cv::projectPoints: %.2e, %.2e, %.2e px\n", a, b, c);
	EXPECT_LT(a, 0.01);
	EXPECT_LT(b, 0.01);
	EXPECT_LT(c, 0.01);
}

TEST(CameraModel, UndistortInvertsProjectAndMatchesOpenCv)
{
	// The vision code's pixels back to rays: the inverse of project() to
	// 1e-6 px, and cv::undistortPoints agrees (it iterates a fixed number
	// of times, so to 1e-3 of a normalised unit's thousandth).
	const bb::CameraModel cam(1280, 720, 1000, 1010, 640, 360, {-0.05, 0.01, 0.001, -0.0005, 0.002});
	const cv::Mat K = (cv::Mat_<double>(3, 3) << 1000, 0, 640, 0, 1010, 360, 0, 0, 1);
	const cv::Mat D = (cv::Mat_<double>(1, 5) << -0.05, 0.01, 0.001, -0.0005, 0.002);
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> ux(0, 1279), uy(0, 719);
	for (int i = 0; i < 200; i++) {
		const Eigen::Vector2d uv(ux(rng), uy(rng));
		Eigen::Vector2d xy, back;
		ASSERT_TRUE(cam.undistort(uv, &xy));
		ASSERT_TRUE(cam.projectNormalized(xy, &back));
		EXPECT_LT((back - uv).norm(), 1e-6);
		std::vector<cv::Point2d> in{{uv.x(), uv.y()}}, out;
		cv::undistortPoints(in, out, K, D, cv::noArray(), cv::noArray(),
				    cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
		EXPECT_NEAR(out[0].x, xy.x(), 1e-6);
		EXPECT_NEAR(out[0].y, xy.y(), 1e-6);
	}
}

TEST(CameraModel, RefusesPointsBehindTheCamera)
{
	const bb::CameraModel m(1280, 720, 1000, 1000, 640, 360, {0, 0, 0, 0, 0});
	Eigen::Vector2d uv;
	EXPECT_FALSE(m.project(Eigen::Vector3d(0, 0, -10), &uv));
	EXPECT_FALSE(m.project(Eigen::Vector3d(5, 5, 0.0), &uv));
	EXPECT_TRUE(m.project(Eigen::Vector3d(0, 0, 10), &uv));
	EXPECT_NEAR(uv.x(), 640, 1e-12);
	EXPECT_TRUE(m.inImage(uv));
	EXPECT_FALSE(m.inImage(Eigen::Vector2d(1280, 10)));
	EXPECT_TRUE(m.inImage(Eigen::Vector2d(1279.4, 719.4)));
}

TEST(CameraModel, RefusesPointsWhereTheDistortionFoldsBack)
{
	// With k1 = -0.3 the radial factor r (1 - 0.3 r^2) peaks at r^2 = 1.11:
	// a point at 60 degrees off axis (r^2 = 3) would project back into the
	// image although the lens cannot see it.
	const bb::CameraModel m(1280, 720, 700, 700, 640, 360, {-0.3, 0, 0, 0, 0});
	EXPECT_NEAR(m.maxRadius2(), 1.0 / 0.9, 0.01);
	Eigen::Vector2d uv;
	EXPECT_TRUE(m.project(Eigen::Vector3d(0.9, 0, 1), &uv));
	EXPECT_FALSE(m.project(Eigen::Vector3d(1.8, 0, 1), &uv));
}

TEST(CameraModel, UnprojectRayMatchesOpenCvUndistortPoints)
{
	// Every 16th pixel of a barrel lens with tangential terms: the ray's
	// normalised point against cv::undistortPoints (same iteration, 20
	// rounds), and projecting the ray back lands on the pixel.
	const bb::CameraModel m(1280, 720, 700, 700, 640, 360, {-0.28, 0.09, 0.0006, -0.0004, -0.012});
	std::vector<cv::Point2d> px, xy;
	for (int v = 0; v < 720; v += 16)
		for (int u = 0; u < 1280; u += 16)
			px.emplace_back(u, v);
	cv::Mat K = (cv::Mat_<double>(3, 3) << 700, 0, 640, 0, 700, 360, 0, 0, 1);
	std::vector<double> dist(m.distortion().begin(), m.distortion().end());
	cv::undistortPoints(px, xy, K, dist, cv::noArray(), cv::noArray(),
			    cv::TermCriteria(cv::TermCriteria::COUNT, 20, 0));
	double worst_xy = 0, worst_px = 0;
	for (size_t i = 0; i < px.size(); i++) {
		const Eigen::Vector3d r = m.unprojectRay(Eigen::Vector2d(px[i].x, px[i].y));
		EXPECT_NEAR(r.norm(), 1, 1e-12);
		worst_xy = std::max(worst_xy, std::hypot(r.x() / r.z() - xy[i].x, r.y() / r.z() - xy[i].y));
		Eigen::Vector2d back;
		ASSERT_TRUE(m.project(r, &back));
		worst_px = std::max(worst_px, (back - Eigen::Vector2d(px[i].x, px[i].y)).norm());
	}
	EXPECT_LT(worst_xy, 1e-6);
	EXPECT_LT(worst_px, 0.01);
}
