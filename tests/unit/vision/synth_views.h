// SPDX-License-Identifier: MIT
// Chessboard poses for the synthetic calibration tests: a set that covers
// the image with tilts about both axes, and one that stays in a corner.
#pragma once

#include "calib_test_util.h"

namespace bb::vision::test {

constexpr int kCols = 9, kRows = 6;
constexpr double kSquare_m = 0.03;

struct BoardPose {
	double tilt_x_deg, tilt_y_deg; // about the camera's x and y axes
	double x_m, y_m, z_m;          // the board centre in the camera frame
};

inline void poseOf(const BoardPose &p, cv::Vec3d *rvec, cv::Vec3d *tvec)
{
	const double ax = p.tilt_x_deg * CV_PI / 180, ay = p.tilt_y_deg * CV_PI / 180;
	const cv::Matx33d Rx(1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax));
	const cv::Matx33d Ry(std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay));
	const cv::Matx33d R = Rx * Ry;
	cv::Rodrigues(R, *rvec);
	const cv::Vec3d centre((kCols - 1) * kSquare_m / 2, (kRows - 1) * kSquare_m / 2, 0);
	*tvec = cv::Vec3d(p.x_m, p.y_m, p.z_m) - R * centre;
}

// Nine places over the image, each tilted 35 deg about one axis and 15
// about the other, the signs alternating, and one nearer, square on.
inline std::vector<BoardPose> coveringPoses()
{
	std::vector<BoardPose> v;
	int k = 0;
	for (double y : {-0.13, 0.0, 0.13})
		for (double x : {-0.18, 0.0, 0.18}) {
			const double a = k % 2 ? 35.0 : -35.0, b = k % 4 < 2 ? 15.0 : -15.0;
			v.push_back(k % 3 == 0 ? BoardPose{a, b, x, y, 0.75} : BoardPose{b, a, x, y, 0.75});
			k++;
		}
	v.push_back({0, 0, 0, 0, 0.55});
	return v;
}

// Four small views, all in the top-left of the image.
inline std::vector<BoardPose> cornerPoses()
{
	return {{20, 0, -0.35, -0.25, 1.3}, {0, 20, -0.33, -0.27, 1.3}, {-20, 0, -0.36, -0.24, 1.4},
		{0, -20, -0.34, -0.26, 1.3}};
}

inline cv::Mat drawPose(const SynthCamera &cam, const BoardPose &p)
{
	cv::Vec3d r, t;
	poseOf(p, &r, &t);
	return drawBoard(cam, kCols, kRows, kSquare_m, r, t);
}

} // namespace bb::vision::test
