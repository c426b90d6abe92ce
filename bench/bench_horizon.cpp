// SPDX-License-Identifier: MIT
// The horizon detector's cost per 1280x720 frame on one core: a frame of
// the simulator's camera (clear, a coast, ships and buoys, the eval's scene,
// rendered once), searched over the whole frame and inside the band of a
// prior (0.5 deg sigma). The peer in the same run: the textbook line finder
// over the full frame, cv::cvtColor to grey, cv::Canny and
// cv::HoughLinesP. Prints "name value" lines (ms: the median of 31 runs).
#include "bench_timing.h"

#include <bb/core/camera_model.h>
#include <bb/eval/vision_eval.h>
#include <bb/sim/frame_renderer.h>
#include <bb/vision/horizon.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace bb;

int main()
{
	cv::setNumThreads(1); // one core, as ours
	eval::HorizonShot shot;
	shot.height_m = 25;
	shot.pitch_rad = 2 * M_PI / 180;
	shot.roll_rad = 6 * M_PI / 180;
	shot.heading_rad = 1.0;
	shot.clutter = true;
	const sim::Scene scene = eval::horizonEvalScene(shot);
	sim::FrameRenderer renderer;
	sim::Image img;
	int ret = renderer.init(scene.camera);
	if (ret < 0 || (ret = renderer.render(scene, &img, nullptr)) < 0) {
		std::fprintf(stderr, "bench_horizon: renderer: %s\n", std::strerror(-ret));
		return 1;
	}
	const sim::CameraModel &c = scene.camera;
	const CameraModel cam(c.width_px, c.height_px, c.fx, c.fy, c.cx, c.cy, c.dist);
	const vision::HorizonParams params;
	vision::HorizonResult r;
	vision::HorizonPrior prior;
	prior.down_c = scene.pose.R_w_c.transpose() * Eigen::Vector3d(0, 0, -1);
	prior.sigma_rad = 0.5 * M_PI / 180;

	const double ours_ms = bench::medianUs(31, 5, [&] {
		vision::detectHorizon(img.rgb.data(), img.width, img.height, cam, shot.height_m, nullptr, params, &r);
	}) / 1000;
	const bool found = r.found;
	const double ours_prior_ms = bench::medianUs(31, 5, [&] {
		vision::detectHorizon(img.rgb.data(), img.width, img.height, cam, shot.height_m, &prior, params, &r);
	}) / 1000;
	const bool found_prior = r.found;

	cv::Mat rgb(img.height, img.width, CV_8UC3, img.rgb.data()), grey, edges;
	std::vector<cv::Vec4i> lines;
	const double peer_ms = bench::medianUs(31, 1, [&] {
		cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
		cv::Canny(grey, edges, 50, 150);
		cv::HoughLinesP(edges, lines, 1, M_PI / 360, 100, 0.3 * img.width, 20);
	}) / 1000;

	std::printf("renderer %s\n", renderer.glRenderer());
	std::printf("horizon_ms %.3f\n", ours_ms);
	std::printf("horizon_found %d\n", found);
	std::printf("horizon_prior_ms %.3f\n", ours_prior_ms);
	std::printf("horizon_prior_found %d\n", found_prior);
	std::printf("peer_canny_hough_ms %.3f\n", peer_ms);
	std::printf("peer_lines %zu\n", lines.size());
	return 0;
}
