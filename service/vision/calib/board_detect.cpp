// SPDX-License-Identifier: MIT
// Chessboard corners in one image, and why none were found.
#include <bb/vision/calib_intrinsics.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace bb::vision {

namespace {

// cornerSubPix's half window: 11 px as OpenCV's sample uses, but at most
// 0.4 of the closest two neighbouring corners, so that on a small or
// steeply tilted board the window never reaches the next corner (which
// pulls the refined corner off by pixels).
int refineHalfWindow(const std::vector<cv::Point2f> &c, BoardSize b)
{
	double dmin = 1e9;
	for (int r = 0; r < b.rows; r++)
		for (int k = 0; k < b.cols; k++) {
			const cv::Point2f p = c[size_t(r * b.cols + k)];
			if (k + 1 < b.cols)
				dmin = std::min(dmin, double(cv::norm(p - c[size_t(r * b.cols + k + 1)])));
			if (r + 1 < b.rows)
				dmin = std::min(dmin, double(cv::norm(p - c[size_t((r + 1) * b.cols + k)])));
		}
	return std::clamp(int(0.4 * dmin), 2, 11);
}

} // namespace

ImageQuality imageQuality(const cv::Mat &grey)
{
	ImageQuality q;
	if (grey.empty() || grey.type() != CV_8UC1)
		return q;
	q.mean_grey = cv::mean(grey)[0];
	cv::Mat lap;
	cv::Laplacian(grey, lap, CV_32F);
	cv::Scalar mean, sd;
	cv::meanStdDev(lap, mean, sd);
	q.laplacian_var = sd[0] * sd[0];
	return q;
}

BoardView detectBoard(const cv::Mat &grey, BoardSize board)
{
	BoardView v;
	if (grey.empty() || grey.type() != CV_8UC1) {
		v.reason = "not an 8-bit grey image";
		return v;
	}
	if (grey.cols < 32 || grey.rows < 32) {
		v.reason = "image smaller than 32x32 px";
		return v;
	}
	if (board.cols < 2 || board.rows < 2) {
		v.reason = "board smaller than 2x2 inner corners";
		return v;
	}
	v.quality = imageQuality(grey);
	const cv::Size size(board.cols, board.rows);
	// The classic detector first: what OpenCV's calibration sample (and so
	// the reference left_intrinsics.yml) uses, and its fast check rejects
	// an image without a board in milliseconds.
	if (cv::findChessboardCorners(grey, size, v.corners_px,
				      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
					      cv::CALIB_CB_FAST_CHECK)) {
		const int half = refineHalfWindow(v.corners_px, board);
		cv::cornerSubPix(grey, v.corners_px, cv::Size(half, half), cv::Size(-1, -1),
				 cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-4));
		v.found = true;
		v.method = "classic";
		return v;
	}
	// The sector-based detector finds boards in blur, noise and uneven
	// light where the quad detector does not; its corners need no
	// refinement.
	if (cv::findChessboardCornersSB(grey, size, v.corners_px, cv::CALIB_CB_NORMALIZE_IMAGE)) {
		v.found = true;
		v.method = "sector";
		return v;
	}
	v.corners_px.clear();
	char buf[200];
	if (v.quality.mean_grey < kTooDarkMeanBelow)
		std::snprintf(buf, sizeof buf, "too dark (mean grey %.0f of 255, below %.0f): more light or a longer exposure",
			      v.quality.mean_grey, kTooDarkMeanBelow);
	else if (v.quality.laplacian_var < kBlurredLaplacianVarBelow)
		std::snprintf(buf, sizeof buf,
			      "blurred (variance of the Laplacian %.1f, below %.0f): focus, hold still, shorter exposure",
			      v.quality.laplacian_var, kBlurredLaplacianVarBelow);
	else
		std::snprintf(buf, sizeof buf,
			      "no %dx%d board (mean grey %.0f, variance of the Laplacian %.0f: light and focus look fine): "
			      "is the whole board in view, and are %dx%d its inner corners?",
			      board.cols, board.rows, v.quality.mean_grey, v.quality.laplacian_var, board.cols, board.rows);
	v.reason = buf;
	return v;
}

} // namespace bb::vision
