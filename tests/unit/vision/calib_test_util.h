// SPDX-License-Identifier: MIT
// Shared by the calibration tests: a scratch folder and chessboard views
// drawn through a known camera.
#pragma once

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bb::vision::test {

inline std::string slurp(const std::string &path)
{
	std::ifstream in(path, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

inline void spit(const std::string &path, const std::string &bytes)
{
	std::ofstream(path, std::ios::binary) << bytes;
}

// A scratch folder for one test, removed afterwards.
struct Scratch {
	std::string dir;
	Scratch()
	{
		std::string t = (std::filesystem::temp_directory_path() / "bb-calib-XXXXXX").string();
		if (mkdtemp(t.data()))
			dir = t;
	}
	~Scratch()
	{
		std::error_code ec;
		std::filesystem::remove_all(dir, ec);
	}
	std::string operator/(const std::string &name) const { return dir + "/" + name; }
};

struct SynthCamera {
	cv::Size size{640, 480};
	cv::Matx33d K{600, 0, 320, 0, 600, 240, 0, 0, 1};
	cv::Vec<double, 5> D{-0.2, 0.05, 0.001, -0.0005, 0.0};
};

// A view of a cols x rows (inner corners) board of @square_m squares, the
// board frame's origin at its first inner corner, posed by rvec/tvec, on a
// mid-grey background with a white margin of one square around the board.
// Drawn 4x larger and shrunk by area (pixel centres: hi = 4 lo + 1.5), the
// squares filled as polygons through 8 distorted points a side.
inline cv::Mat drawBoard(const SynthCamera &cam, int cols, int rows, double square_m, const cv::Vec3d &rvec,
			 const cv::Vec3d &tvec)
{
	constexpr int kSs = 4;
	cv::Mat big(cam.size * kSs, CV_8UC1, cv::Scalar(90));
	auto quad = [&](double x0, double y0, double x1, double y1, int grey) {
		std::vector<cv::Point3d> p3;
		const int steps = 8;
		for (int k = 0; k < steps; k++)
			p3.emplace_back(x0 + (x1 - x0) * k / steps, y0, 0);
		for (int k = 0; k < steps; k++)
			p3.emplace_back(x1, y0 + (y1 - y0) * k / steps, 0);
		for (int k = 0; k < steps; k++)
			p3.emplace_back(x1 - (x1 - x0) * k / steps, y1, 0);
		for (int k = 0; k < steps; k++)
			p3.emplace_back(x0, y1 - (y1 - y0) * k / steps, 0);
		std::vector<cv::Point2d> p2;
		cv::projectPoints(p3, rvec, tvec, cam.K, cam.D, p2);
		std::vector<cv::Point> pi;
		for (const cv::Point2d &p : p2)
			pi.emplace_back(cvRound((p.x * kSs + 1.5) * 16), cvRound((p.y * kSs + 1.5) * 16));
		cv::fillPoly(big, std::vector<std::vector<cv::Point>>{pi}, cv::Scalar(grey), cv::LINE_8, 4);
	};
	const double s = square_m;
	quad(-2 * s, -2 * s, (cols + 1) * s, (rows + 1) * s, 235);
	for (int r = -1; r < rows; r++)
		for (int c = -1; c < cols; c++)
			if ((r + c) % 2 == 0)
				quad(c * s, r * s, (c + 1) * s, (r + 1) * s, 20);
	cv::Mat img;
	cv::resize(big, img, cam.size, 0, 0, cv::INTER_AREA);
	return img;
}

} // namespace bb::vision::test
