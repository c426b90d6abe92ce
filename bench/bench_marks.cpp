// SPDX-License-Identifier: MIT
// The mark detector and ten template trackers per 1280x720 frame, beside
// the textbook peer (full-frame cv::cvtColor to HSV, cv::inRange for red,
// green and yellow, cv::findContours), on frames of the simulator's
// renderer: a sea with ten buoys at 150 m - 1.5 km. One core. Prints
// "key value" lines for tools/bench.sh.
#include "bench_timing.h"

#include <bb/sim/frame_renderer.h>
#include <bb/vision/marks.h>
#include <bb/vision/template_tracker.h>

#include <Eigen/Geometry>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

using namespace bb;

namespace {

sim::Scene benchScene(double t_s)
{
	sim::Scene s;
	s.camera.fx = s.camera.fy = 640 / std::tan(30 * M_PI / 180);
	s.camera.cx = 639.5;
	s.camera.cy = 359.5;
	s.env.time_s = t_s;
	s.env.wave_height_m = 0.8f;
	s.env.sun_dir_w = Eigen::Vector3d(-0.5, -0.3, 0.8).normalized();
	const double pitch = 0.02;
	s.pose.R_w_c.col(0) = Eigen::Vector3d(1, 0, 0);
	s.pose.R_w_c.col(2) = Eigen::Vector3d(0, std::cos(pitch), -std::sin(pitch));
	s.pose.R_w_c.col(1) = s.pose.R_w_c.col(2).cross(s.pose.R_w_c.col(0));
	s.pose.p_w_wc = Eigen::Vector3d(0, 0, 15);
	const sim::Rgb colours[] = {{0.62f, 0.04f, 0.03f}, {0.02f, 0.36f, 0.10f}, {0.85f, 0.62f, 0.02f}};
	for (int i = 0; i < 10; i++) {
		sim::Aid a;
		a.id = 1 + i;
		const double r = 150 * std::pow(10.0, i / 9.0), e = (i % 2 ? 1 : -1) * (0.05 + 0.03 * i) * r;
		a.p_w_m = Eigen::Vector3d(e + 0.3 * t_s, r, -(e * e + r * r) / (2 * 6371000.0));
		a.shape = i % 2 ? sim::BuoyShape::kCone : sim::BuoyShape::kCan;
		a.bands = {{colours[i % 3], 1.0f}};
		s.aids.push_back(a);
	}
	return s;
}

} // namespace

int main()
{
	sim::FrameRenderer renderer;
	if (renderer.init(benchScene(0).camera) < 0) {
		std::fprintf(stderr, "bench_marks: no GL renderer\n");
		return 1;
	}
	std::vector<sim::Image> frames(8);
	for (size_t i = 0; i < frames.size(); i++)
		if (renderer.render(benchScene(0.2 * i), &frames[i], nullptr) < 0)
			return 1;
	const int w = frames[0].width, h = frames[0].height;
	std::vector<vision::MarkDetection> det;
	vision::detectMarks(frames[0].rgb.data(), w, h, {}, {}, &det);
	std::printf("detections %zu\n", det.size());

	// Detection alone, whole frame and the sea band below the horizon.
	size_t k = 0;
	const double detect_us = bench::medianUs(7, 10, [&] {
		bench::sink = vision::detectMarks(frames[k++ % frames.size()].rgb.data(), w, h, {}, {}, &det);
	});
	vision::MarkSearch band;
	band.row_begin = h / 2 - 60;
	band.row_end = h;
	const double band_us = bench::medianUs(7, 10, [&] {
		bench::sink = vision::detectMarks(frames[k++ % frames.size()].rgb.data(), w, h, band, {}, &det);
	});

	// Ten trackers (at most ten detections; the same ones again if fewer).
	std::vector<vision::TemplateTracker> trackers;
	vision::detectMarks(frames[0].rgb.data(), w, h, {}, {}, &det);
	for (int i = 0; i < 10 && !det.empty(); i++) {
		const vision::MarkDetection &d = det[i % det.size()];
		cv::Rect box = d.box_px;
		box.x -= 2, box.y -= 2, box.width += 4, box.height += 4;
		box = box & cv::Rect(0, 0, w, h);
		vision::TrackerParams tp;
		tp.grabcut_phase = i % tp.grabcut_every; // spread over the frames
		trackers.emplace_back(tp);
		trackers.back().start(frames[0].rgb.data(), w, h, box);
	}
	int grabcuts = 0, steps = 0;
	const double track_us = bench::medianUs(7, 12, [&] {
		const sim::Image &f = frames[k++ % frames.size()];
		for (vision::TemplateTracker &t : trackers) {
			vision::TrackStep s;
			if (t.update(f.rgb.data(), w, h, nullptr, &s) == 0)
				grabcuts += s.grabcut_ran, steps++;
		}
	});
	// GrabCut's share: the same with a GrabCut every frame.
	vision::TrackerParams every;
	every.grabcut_every = 1;
	std::vector<vision::TemplateTracker> heavy;
	for (int i = 0; i < (int)trackers.size(); i++) {
		const vision::MarkDetection &d = det[i % det.size()];
		heavy.emplace_back(every);
		heavy.back().start(frames[0].rgb.data(), w, h, (d.box_px + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, w, h));
	}
	const double heavy_us = bench::medianUs(5, 6, [&] {
		const sim::Image &f = frames[k++ % frames.size()];
		for (vision::TemplateTracker &t : heavy) {
			vision::TrackStep s;
			t.update(f.rgb.data(), w, h, nullptr, &s);
		}
	});

	// The peer: the textbook HSV pipeline over the whole frame.
	const double peer_us = bench::medianUs(7, 10, [&] {
		const sim::Image &f = frames[k++ % frames.size()];
		const cv::Mat rgb(h, w, CV_8UC3, const_cast<uint8_t *>(f.rgb.data()));
		cv::Mat hsv, m1, m2, m3, m4, mask;
		cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
		cv::inRange(hsv, cv::Scalar(0, 120, 70), cv::Scalar(10, 255, 255), m1);
		cv::inRange(hsv, cv::Scalar(170, 120, 70), cv::Scalar(180, 255, 255), m2);
		cv::inRange(hsv, cv::Scalar(40, 100, 50), cv::Scalar(85, 255, 255), m3);
		cv::inRange(hsv, cv::Scalar(18, 120, 100), cv::Scalar(35, 255, 255), m4);
		mask = m1 | m2 | m3 | m4;
		std::vector<std::vector<cv::Point>> contours;
		cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
		bench::sink = (double)contours.size();
	});
	std::printf("trackers %zu\n", trackers.size());
	std::printf("detect_ms %.2f\n", detect_us / 1000);
	std::printf("detect_band_ms %.2f\n", band_us / 1000);
	std::printf("track10_ms %.2f\n", track_us / 1000);
	std::printf("grabcut_share %.2f\n", steps ? (double)grabcuts / steps : 0.0);
	std::printf("track10_grabcut_every_frame_ms %.2f\n", heavy_us / 1000);
	std::printf("total_ms %.2f\n", (detect_us + track_us) / 1000);
	std::printf("peer_hsv_ms %.2f\n", peer_us / 1000);
	return 0;
}
