// SPDX-License-Identifier: MIT
// Camera intrinsics from chessboard views (`bridgebox calibrate intrinsics`,
// docs/VISION.md "Calibration"): board detection with the reason when none
// is found, cv::calibrateCamera with OpenCV's five-coefficient model
// [k1 k2 p1 p2 k3] (installation.camera.distortion), outlier views, and the
// coverage of the image and of board tilts that decides whether the result
// is accepted. Pure computation: the caller decodes the images.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace bb::vision {

// Inner corners as OpenCV counts them (a board of 10x7 squares is 9x6).
struct BoardSize {
	int cols = 0;
	int rows = 0;
};

// Below these an image without a board is called too dark or blurred.
constexpr double kTooDarkMeanBelow = 35.0;      // mean grey level, 0..255
constexpr double kBlurredLaplacianVarBelow = 40.0; // variance of the Laplacian, grey levels^2

struct ImageQuality {
	double mean_grey = 0.0;     // 0..255
	double laplacian_var = 0.0; // variance of the 3x3 Laplacian: a focus measure
};

struct BoardView {
	bool found = false;
	std::string method;                // "classic" or "sector" (see detectBoard)
	std::string reason;                // why not found, for the installer
	ImageQuality quality;
	std::vector<cv::Point2f> corners_px; // cols*rows, row by row, when found
};

/**
 * imageQuality() - mean grey level and variance of the Laplacian of @grey
 * (8-bit, one channel).
 */
ImageQuality imageQuality(const cv::Mat &grey);

/**
 * detectBoard() - find the chessboard's inner corners in @grey (8-bit, one
 * channel, at least 32x32 px).
 *
 * cv::findChessboardCorners (adaptive threshold, normalised, fast check)
 * refined by cv::cornerSubPix (half window 11 px, as OpenCV's own calibration
 * sample, or 0.4 of the closest corners' distance when smaller); when it finds nothing, cv::findChessboardCornersSB (the
 * sector-based detector, more robust to blur, noise and uneven light, and
 * 5-10 times slower). A view that neither finds gets a reason naming the
 * measured quality: too dark (mean grey < kTooDarkMeanBelow), blurred
 * (variance of the Laplacian < kBlurredLaplacianVarBelow), or neither.
 *
 * Return: the view; found is false on an empty, too small or non-8-bit
 * image (with that reason) or when no board was found.
 */
BoardView detectBoard(const cv::Mat &grey, BoardSize board);

struct IntrinsicsOptions {
	double outlier_factor = 2.0;   // a view is an outlier above factor x the median view error...
	double outlier_min_px = 0.5;   // ...and above this
	int grid = 3;                  // coverage grid: grid x grid cells, every one must hold a corner
	int min_views = 3;             // accepted views needed
	double min_spread_deg = 10.0;  // largest angle between two views' board normals needed
	double want_tilt_deg = 20.0;   // a hint when no view is tilted this far about an axis
	int flags = 0;                 // extra cv::calibrateCamera flags (tests)
};

struct ViewReport {
	size_t index = 0;           // into the views given to calibrateIntrinsics()
	double rms_px = 0.0;        // reprojection RMS of the view (first calibration)
	bool outlier = false;
	double tilt_deg = 0.0;      // angle between the board normal and the optical axis
	double tilt_x_deg = 0.0;    // about the camera's horizontal axis (board top away: +)
	double tilt_y_deg = 0.0;    // about the camera's vertical axis (board right away: +)
};

struct IntrinsicsResult {
	cv::Size image_size;
	std::array<double, 4> intrinsics_px{}; // fx fy cx cy
	std::array<double, 4> sigma_px{};      // their 1-sigma from calibrateCamera
	std::array<double, 5> distortion{};    // k1 k2 p1 p2 k3
	double rms_px = 0.0;                   // of the final calibration
	double median_view_rms_px = 0.0;       // the outlier rule's median (first calibration)
	bool recalibrated = false;             // outliers were dropped and the views calibrated again
	std::vector<ViewReport> views;         // every view given, in order
	std::vector<int> cell_corners;         // grid x grid, row by row: corners of accepted views
	double tilt_x_min_deg = 0, tilt_x_max_deg = 0, tilt_y_min_deg = 0, tilt_y_max_deg = 0;
	double spread_deg = 0.0;               // largest angle between two accepted views' normals
	std::vector<std::string> hints;        // what is missing, even when accepted
	std::vector<std::string> refusals;     // why refused; empty when accepted

	bool accepted() const { return refusals.empty(); }
};

/**
 * calibrateIntrinsics() - cv::calibrateCamera over the found views.
 * @views:      corners of each view with a board (BoardView::corners_px)
 * @image_size: size of every image
 * @board:      inner corners
 * @square_m:   side of a square (only the extrinsics of the views depend on it)
 * @opt:        outlier, coverage and tilt rules
 * @out:        receives the result; refusals says why it is not usable
 *
 * Outlier views (error > outlier_factor x median and > outlier_min_px) are
 * dropped and the rest calibrated again, once. Refused when fewer than
 * min_views views remain, when a cell of the grid holds no corner of an
 * accepted view, or when the board normals of all views lie within
 * min_spread_deg of each other (parallel views do not fix the focal length).
 *
 * Return: 0 (see out->accepted()), or -EINVAL when a view has not
 * board.cols * board.rows corners, the board is smaller than 2x2, the
 * square or the image size is not positive.
 */
int calibrateIntrinsics(const std::vector<std::vector<cv::Point2f>> &views, cv::Size image_size, BoardSize board,
			double square_m, const IntrinsicsOptions &opt, IntrinsicsResult *out);

} // namespace bb::vision
