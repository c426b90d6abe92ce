// SPDX-License-Identifier: MIT
// Not a test: what recording a 1920x1080 YUYV frame as JPEG q85 costs, our
// way (FrameEncoder: Y/Cb/Cr planes straight into libjpeg-turbo) against the
// obvious way (YUYV -> RGB, then cv::imencode), measured in the same run on
// the same frame. Also the YUYV -> RGB conversion alone, ours vs cvtColor.
// Prints ms/frame (median of the runs). `make bench` runs it.
//
//   camera_encode_cost [frames]     (default 30)
#include <bb/camera_convert.h>
#include <bb/capture/frame_codec.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

using Clock = std::chrono::steady_clock;

namespace {

double medianMs(int n, const std::function<void()> &fn)
{
	std::vector<double> t;
	fn(); // warm-up: allocations, tables, page faults
	for (int i = 0; i < n; i++) {
		const auto t0 = Clock::now();
		fn();
		t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
	}
	std::sort(t.begin(), t.end());
	return t[t.size() / 2];
}

// A busy but camera-like frame: gradients, edges and noise.
std::vector<uint8_t> makeYuyv(int w, int h)
{
	cv::Mat rgb(h, w, CV_8UC3);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			rgb.at<cv::Vec3b>(y, x) = y < h / 2 ? cv::Vec3b(130 + 60 * y / h, 170, 230)
							   : cv::Vec3b(20, 60 + 60 * x / w, 90);
	for (int i = 0; i < 40; i++)
		cv::circle(rgb, {(i * 397) % w, h / 2 + (i * 131) % (h / 2)}, 5 + i % 30,
			   cv::Scalar(40 * (i % 6), 200 - 4 * i, 30 + 5 * i), cv::FILLED);
	cv::Mat noise(h, w, CV_8UC3);
	cv::randn(noise, 0, 6);
	rgb += noise;
	cv::Mat yuv;
	cv::cvtColor(rgb, yuv, cv::COLOR_RGB2YUV); // full-swing, close enough for timing
	std::vector<uint8_t> out((size_t)w * h * 2);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x += 2) {
			const cv::Vec3b a = yuv.at<cv::Vec3b>(y, x), b = yuv.at<cv::Vec3b>(y, x + 1);
			uint8_t *d = &out[((size_t)y * w + x) * 2];
			d[0] = a[0], d[1] = (uint8_t)((a[1] + b[1]) / 2), d[2] = b[0], d[3] = (uint8_t)((a[2] + b[2]) / 2);
		}
	return out;
}

} // namespace

int main(int argc, char **argv)
{
	const int n = argc > 1 ? std::max(1, std::atoi(argv[1])) : 30;
	const int w = 1920, h = 1080, q = 85;
	std::vector<uint8_t> yuyv = makeYuyv(w, h);

	bb::capture::Frame f{};
	f.frame.width = w;
	f.frame.height = h;
	f.frame.stride = 2 * w;
	f.frame.fourcc = BB_CAMERA_FOURCC_YUYV;
	f.frame.bytes = (uint32_t)yuyv.size();
	f.frame.cpu = yuyv.data();
	f.frame.dmabuf_fd = -1;

	bb::capture::FrameEncoder enc({bb::capture::RecordFormat::kJpeg, q});
	std::vector<uint8_t> msg;
	const double ours = medianMs(n, [&] { enc.encode(f, &msg); });
	const size_t ours_bytes = msg.size();

	cv::Mat rgb(h, w, CV_8UC3);
	std::vector<uint8_t> cvjpeg;
	const std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, q};
	const double conv = medianMs(n, [&] {
		bb_camera_yuyv_to_rgb24(yuyv.data(), 2 * w, w, h, rgb.data, (uint32_t)rgb.step);
	});
	const double imenc = medianMs(n, [&] { cv::imencode(".jpg", rgb, cvjpeg, params); });
	const cv::Mat packed(h, w, CV_8UC2, yuyv.data());
	cv::Mat cvrgb;
	const double cvconv = medianMs(n, [&] { cv::cvtColor(packed, cvrgb, cv::COLOR_YUV2RGB_YUYV); });

	std::printf("camera_encode_cost: %dx%d YUYV, JPEG q%d, median of %d frames, %d OpenCV thread(s)\n", w, h, q,
		    n, cv::getNumThreads());
	std::printf("  FrameEncoder YUYV->JPEG (planes, no RGB)   %7.2f ms/frame  %7zu bytes\n", ours, ours_bytes);
	std::printf("  convert.c YUYV->RGB + cv::imencode          %7.2f ms/frame  %7zu bytes\n", conv + imenc,
		    cvjpeg.size());
	std::printf("    of which convert.c YUYV->RGB              %7.2f ms/frame\n", conv);
	std::printf("    of which cv::imencode RGB->JPEG           %7.2f ms/frame\n", imenc);
	std::printf("  cv::cvtColor YUYV->RGB (for comparison)     %7.2f ms/frame\n", cvconv);
	return 0;
}
