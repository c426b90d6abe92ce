// SPDX-License-Identifier: MIT
// cv::calibrateCamera with outlier views dropped, and the coverage rules
// that decide whether its result is used.
#include <bb/vision/calib_intrinsics.h>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>

namespace bb::vision {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

struct Calibration {
	cv::Mat K, D;
	std::vector<cv::Mat> rvecs, tvecs;
	cv::Mat sigma_intrinsics, per_view;
	double rms = 0;
};

Calibration calibrate(const std::vector<std::vector<cv::Point2f>> &views, const std::vector<cv::Point3f> &board_m,
		      cv::Size image_size, int flags)
{
	Calibration c;
	const std::vector<std::vector<cv::Point3f>> objects(views.size(), board_m);
	cv::Mat sigma_extrinsics;
	c.D = cv::Mat::zeros(5, 1, CV_64F);
	c.rms = cv::calibrateCamera(objects, views, image_size, c.K, c.D, c.rvecs, c.tvecs, c.sigma_intrinsics,
				    sigma_extrinsics, c.per_view, flags);
	return c;
}

// The board normal (its z axis) in the camera frame, turned to face the camera.
cv::Vec3d boardNormal(const cv::Mat &rvec)
{
	cv::Mat R;
	cv::Rodrigues(rvec, R);
	cv::Vec3d n(R.at<double>(0, 2), R.at<double>(1, 2), R.at<double>(2, 2));
	return n[2] > 0 ? -n : n;
}

double median(std::vector<double> v)
{
	std::sort(v.begin(), v.end());
	const size_t n = v.size();
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string cellName(int r, int c, int grid)
{
	if (grid != 3)
		return "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1);
	static const char *rows[] = {"top", "middle", "bottom"};
	static const char *cols[] = {"left", "centre", "right"};
	if (r == 1 && c == 1)
		return "centre";
	return std::string(rows[r]) + "-" + cols[c];
}

void coverage(const std::vector<std::vector<cv::Point2f>> &views, const std::vector<size_t> &used, cv::Size size,
	      const IntrinsicsOptions &opt, IntrinsicsResult *out)
{
	const int g = opt.grid;
	out->cell_corners.assign(size_t(g * g), 0);
	for (size_t i : used)
		for (const cv::Point2f &p : views[i]) {
			const int c = std::clamp(int(p.x * g / size.width), 0, g - 1);
			const int r = std::clamp(int(p.y * g / size.height), 0, g - 1);
			out->cell_corners[size_t(r * g + c)]++;
		}
	for (int r = 0; r < g; r++)
		for (int c = 0; c < g; c++)
			if (!out->cell_corners[size_t(r * g + c)]) {
				char buf[200];
				std::snprintf(buf, sizeof buf,
					      "no corner reached the %s cell (x %d-%d, y %d-%d px): hold the board there",
					      cellName(r, c, g).c_str(), c * size.width / g, (c + 1) * size.width / g,
					      r * size.height / g, (r + 1) * size.height / g);
				out->refusals.push_back(buf);
			}
}

void tilts(const Calibration &cal, const std::vector<size_t> &used, const IntrinsicsOptions &opt,
	   IntrinsicsResult *out)
{
	std::vector<cv::Vec3d> normals;
	bool first = true;
	for (size_t k = 0; k < used.size(); k++) {
		const cv::Vec3d n = boardNormal(cal.rvecs[k]);
		normals.push_back(n);
		ViewReport &v = out->views[used[k]];
		// A board normal n (towards the camera, -z when square on):
		// tipping its top away turns n towards -y.
		v.tilt_deg = std::acos(std::min(1.0, -n[2])) * kRadToDeg;
		v.tilt_x_deg = std::atan2(-n[1], -n[2]) * kRadToDeg;
		v.tilt_y_deg = std::atan2(n[0], -n[2]) * kRadToDeg;
		if (first) {
			out->tilt_x_min_deg = out->tilt_x_max_deg = v.tilt_x_deg;
			out->tilt_y_min_deg = out->tilt_y_max_deg = v.tilt_y_deg;
			first = false;
		}
		out->tilt_x_min_deg = std::min(out->tilt_x_min_deg, v.tilt_x_deg);
		out->tilt_x_max_deg = std::max(out->tilt_x_max_deg, v.tilt_x_deg);
		out->tilt_y_min_deg = std::min(out->tilt_y_min_deg, v.tilt_y_deg);
		out->tilt_y_max_deg = std::max(out->tilt_y_max_deg, v.tilt_y_deg);
	}
	out->spread_deg = 0;
	for (size_t a = 0; a < normals.size(); a++)
		for (size_t b = a + 1; b < normals.size(); b++)
			out->spread_deg = std::max(out->spread_deg,
						   std::acos(std::clamp(normals[a].dot(normals[b]), -1.0, 1.0)) * kRadToDeg);
	char buf[240];
	const double w = opt.want_tilt_deg;
	if (std::max(-out->tilt_x_min_deg, out->tilt_x_max_deg) < w) {
		std::snprintf(buf, sizeof buf,
			      "no view tilted > %.0f deg about the horizontal axis (top or bottom of the board away)", w);
		out->hints.push_back(buf);
	}
	if (std::max(-out->tilt_y_min_deg, out->tilt_y_max_deg) < w) {
		std::snprintf(buf, sizeof buf,
			      "no view tilted > %.0f deg about the vertical axis (left or right of the board away)", w);
		out->hints.push_back(buf);
	}
	if (!normals.empty() && out->spread_deg < opt.min_spread_deg) {
		std::snprintf(buf, sizeof buf,
			      "the board faces the same way in every view (largest angle between two views %.1f deg, "
			      "below %.0f): the focal length is not determined; tilt the board",
			      out->spread_deg, opt.min_spread_deg);
		out->refusals.push_back(buf);
	}
}

} // namespace

int calibrateIntrinsics(const std::vector<std::vector<cv::Point2f>> &views, cv::Size image_size, BoardSize board,
			double square_m, const IntrinsicsOptions &opt, IntrinsicsResult *out)
{
	if (board.cols < 2 || board.rows < 2 || !(square_m > 0) || image_size.width <= 0 ||
	    image_size.height <= 0 || opt.grid < 1 || opt.min_views < 3)
		return -EINVAL;
	for (const auto &v : views)
		if (v.size() != size_t(board.cols * board.rows))
			return -EINVAL;
	*out = IntrinsicsResult();
	out->image_size = image_size;
	out->views.resize(views.size());
	for (size_t i = 0; i < views.size(); i++)
		out->views[i].index = i;
	char buf[200];
	if (views.size() < size_t(opt.min_views)) {
		std::snprintf(buf, sizeof buf, "%zu view%s with a board: at least %d are needed", views.size(),
			      views.size() == 1 ? "" : "s", opt.min_views);
		out->refusals.push_back(buf);
		return 0;
	}
	std::vector<cv::Point3f> board_m;
	for (int r = 0; r < board.rows; r++)
		for (int c = 0; c < board.cols; c++)
			board_m.emplace_back(float(c * square_m), float(r * square_m), 0.0f);

	Calibration cal = calibrate(views, board_m, image_size, opt.flags);
	std::vector<double> errors;
	for (size_t i = 0; i < views.size(); i++)
		errors.push_back(out->views[i].rms_px = cal.per_view.at<double>(int(i)));
	const double med = out->median_view_rms_px = median(errors);
	std::vector<size_t> used;
	for (size_t i = 0; i < views.size(); i++) {
		ViewReport &v = out->views[i];
		v.outlier = v.rms_px > opt.outlier_factor * med && v.rms_px > opt.outlier_min_px;
		if (!v.outlier)
			used.push_back(i);
	}
	if (used.size() < views.size()) {
		if (used.size() < size_t(opt.min_views)) {
			std::snprintf(buf, sizeof buf, "%zu views left after dropping the outliers: at least %d are needed",
				      used.size(), opt.min_views);
			out->refusals.push_back(buf);
			return 0;
		}
		std::vector<std::vector<cv::Point2f>> kept;
		for (size_t i : used)
			kept.push_back(views[i]);
		cal = calibrate(kept, board_m, image_size, opt.flags);
		out->recalibrated = true;
	}
	out->rms_px = cal.rms;
	out->intrinsics_px = {cal.K.at<double>(0, 0), cal.K.at<double>(1, 1), cal.K.at<double>(0, 2),
			      cal.K.at<double>(1, 2)};
	for (int k = 0; k < 4; k++)
		out->sigma_px[size_t(k)] = cal.sigma_intrinsics.at<double>(k);
	for (int k = 0; k < 5; k++)
		out->distortion[size_t(k)] = cal.D.at<double>(k);
	coverage(views, used, image_size, opt, out);
	tilts(cal, used, opt, out);
	const double cx = out->intrinsics_px[2], cy = out->intrinsics_px[3];
	if (!(cx > 0 && cx < image_size.width && cy > 0 && cy < image_size.height && out->intrinsics_px[0] > 0 &&
	      out->intrinsics_px[1] > 0))
		out->refusals.push_back("the solution has its principal point outside the image or a focal length <= 0");
	return 0;
}

} // namespace bb::vision
