// SPDX-License-Identifier: MIT
// YUYV / NV12 -> RGB24 against OpenCV's cvtColor (COLOR_YUV2RGB_YUYV,
// COLOR_YUV2RGB_NV12) on random data and on rendered scenes converted to
// YUV. The requirement is a difference <= 1 per channel; the arithmetic is
// OpenCV's own, so we test for 0 (true on x86-64 SSE/AVX and on aarch64
// NEON with Debian 12's OpenCV 4.6): a 0.1 % coefficient error shows as 1.
#include <bb/camera_convert.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

int maxAbsDiff(const cv::Mat &a, const cv::Mat &b)
{
	cv::Mat d;
	cv::absdiff(a, b, d);
	double mx = 0;
	cv::minMaxLoc(d.reshape(1), nullptr, &mx);
	std::printf("  %dx%d: max |ours - cvtColor| = %d\n", a.cols, a.rows, (int)mx);
	return (int)mx;
}

// RGB -> BT.601 limited-range Y, Cb, Cr (what a camera would send).
void rgbToYcc(const uint8_t *p, int *y, int *cb, int *cr)
{
	const double r = p[0], g = p[1], b = p[2];
	*y = (int)std::lround(16 + (65.481 * r + 128.553 * g + 24.966 * b) / 255);
	*cb = (int)std::lround(128 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255);
	*cr = (int)std::lround(128 + (112.0 * r - 93.786 * g - 18.214 * b) / 255);
}

// A YUYV image (stride padded by `pad` bytes) from an RGB image.
cv::Mat rgbToYuyv(const cv::Mat &rgb, int pad)
{
	cv::Mat out(rgb.rows, rgb.cols * 2 + pad, CV_8UC1, cv::Scalar(0xAA));
	for (int r = 0; r < rgb.rows; r++)
		for (int x = 0; x < rgb.cols; x += 2) {
			int y0, y1, u0, u1, v0, v1;
			rgbToYcc(rgb.ptr<uint8_t>(r, x), &y0, &u0, &v0);
			rgbToYcc(rgb.ptr<uint8_t>(r, x + 1), &y1, &u1, &v1);
			uint8_t *d = out.ptr<uint8_t>(r) + 2 * x;
			d[0] = (uint8_t)y0;
			d[1] = (uint8_t)((u0 + u1 + 1) / 2);
			d[2] = (uint8_t)y1;
			d[3] = (uint8_t)((v0 + v1 + 1) / 2);
		}
	return out;
}

// NV12 as one buffer: Y rows, then UV rows (cv::Mat of 3/2 height).
cv::Mat rgbToNv12(const cv::Mat &rgb)
{
	cv::Mat out(rgb.rows * 3 / 2, rgb.cols, CV_8UC1);
	for (int r = 0; r < rgb.rows; r++)
		for (int x = 0; x < rgb.cols; x++) {
			int y, u, v;
			rgbToYcc(rgb.ptr<uint8_t>(r, x), &y, &u, &v);
			out.at<uint8_t>(r, x) = (uint8_t)y;
			if (!(r & 1) && !(x & 1)) {
				out.at<uint8_t>(rgb.rows + r / 2, x) = (uint8_t)u;
				out.at<uint8_t>(rgb.rows + r / 2, x + 1) = (uint8_t)v;
			}
		}
	return out;
}

cv::Mat oursYuyv(const cv::Mat &yuyv, int w)
{
	cv::Mat rgb(yuyv.rows, w, CV_8UC3);
	EXPECT_EQ(bb_camera_yuyv_to_rgb24(yuyv.data, (uint32_t)yuyv.step, (uint32_t)w, (uint32_t)yuyv.rows, rgb.data,
					  (uint32_t)rgb.step),
		  0);
	return rgb;
}

cv::Mat oursNv12(const cv::Mat &nv12)
{
	const int h = nv12.rows * 2 / 3, w = nv12.cols;
	cv::Mat rgb(h, w, CV_8UC3);
	EXPECT_EQ(bb_camera_nv12_to_rgb24(nv12.data, (uint32_t)nv12.step, nv12.ptr<uint8_t>(h), (uint32_t)nv12.step,
					  (uint32_t)w, (uint32_t)h, rgb.data, (uint32_t)rgb.step),
		  0);
	return rgb;
}

cv::Mat cvYuyv(const cv::Mat &yuyv, int w)
{
	// OpenCV wants 2-channel rows of exactly 2*w bytes: drop the padding.
	cv::Mat packed = yuyv(cv::Rect(0, 0, 2 * w, yuyv.rows)).clone().reshape(2);
	cv::Mat rgb;
	cv::cvtColor(packed, rgb, cv::COLOR_YUV2RGB_YUYV);
	return rgb;
}

cv::Mat scene(const char *name)
{
	cv::Mat bgr = cv::imread(std::string(BB_TEST_DATA_DIR) + "/sim_render/" + name, cv::IMREAD_COLOR);
	if (bgr.empty())
		return bgr;
	cv::Mat rgb;
	cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
	// Even sizes, as the formats require.
	return rgb(cv::Rect(0, 0, rgb.cols & ~1, rgb.rows & ~1)).clone();
}

} // namespace

TEST(Convert, YuyvRandomMatchesOpenCv)
{
	// GIVEN random bytes (every Y, U, V value, also outside 16..235/240)
	std::mt19937 rng(1);
	for (const cv::Size sz : {cv::Size(640, 480), cv::Size(2, 1), cv::Size(1922, 3)}) {
		cv::Mat yuyv(sz.height, sz.width * 2 + 64, CV_8UC1);
		cv::randu(yuyv, 0, 256);
		// WHEN converted by both THEN they agree within 1
		EXPECT_EQ(maxAbsDiff(oursYuyv(yuyv, sz.width), cvYuyv(yuyv, sz.width)), 0) << sz;
	}
}

TEST(Convert, Nv12RandomMatchesOpenCv)
{
	for (const cv::Size sz : {cv::Size(640, 480), cv::Size(2, 2), cv::Size(1922, 6)}) {
		cv::Mat nv12(sz.height * 3 / 2, sz.width, CV_8UC1);
		cv::theRNG().state = 7;
		cv::randu(nv12, 0, 256);
		cv::Mat ref;
		cv::cvtColor(nv12, ref, cv::COLOR_YUV2RGB_NV12);
		EXPECT_EQ(maxAbsDiff(oursNv12(nv12), ref), 0) << sz;
	}
}

TEST(Convert, RenderedScenesMatchOpenCv)
{
	// GIVEN the simulator's rendered scenes as a camera would send them
	int tested = 0;
	for (const char *name : {"channel-clear.png", "channel-night.png", "channel-haze.png", "channel-lowsun.png"}) {
		const cv::Mat rgb = scene(name);
		if (rgb.empty())
			continue;
		tested++;
		const cv::Mat yuyv = rgbToYuyv(rgb, 32);
		const cv::Mat nv12 = rgbToNv12(rgb);
		cv::Mat ref_nv12;
		cv::cvtColor(nv12, ref_nv12, cv::COLOR_YUV2RGB_NV12);
		// THEN ours equals OpenCV's within 1 ...
		EXPECT_EQ(maxAbsDiff(oursYuyv(yuyv, rgb.cols), cvYuyv(yuyv, rgb.cols)), 0) << name;
		EXPECT_EQ(maxAbsDiff(oursNv12(nv12), ref_nv12), 0) << name;
		// ... and both are close to the original picture (chroma subsampling
		// and 8-bit rounding are all that is lost)
		EXPECT_GT(cv::PSNR(oursYuyv(yuyv, rgb.cols), rgb), 30.0) << name;
		EXPECT_GT(cv::PSNR(oursNv12(nv12), rgb), 28.0) << name;
	}
	ASSERT_GT(tested, 0) << "no images found in " << BB_TEST_DATA_DIR << "/sim_render";
}

TEST(Convert, KnownValues)
{
	// Limited-range black, white and pure red (BT.601: Y 81, Cb 90, Cr 240).
	const uint8_t yuyv[] = {16, 128, 235, 128, 81, 90, 81, 240};
	uint8_t rgb[12];
	ASSERT_EQ(bb_camera_yuyv_to_rgb24(yuyv, 4, 2, 2, rgb, 6), 0);
	EXPECT_EQ(rgb[0], 0);
	EXPECT_EQ(rgb[3], 255);
	EXPECT_EQ(rgb[4], 255);
	EXPECT_EQ(rgb[5], 255);
	EXPECT_GE(rgb[6], 254);
	EXPECT_LE(rgb[7], 1);
	EXPECT_LE(rgb[8], 1);
}

TEST(Convert, RejectsBadArguments)
{
	uint8_t buf[64] = {};
	EXPECT_EQ(bb_camera_yuyv_to_rgb24(buf, 6, 3, 1, buf, 9), -EINVAL);   // odd width
	EXPECT_EQ(bb_camera_yuyv_to_rgb24(buf, 2, 2, 1, buf, 6), -EINVAL);   // stride < line
	EXPECT_EQ(bb_camera_yuyv_to_rgb24(nullptr, 4, 2, 1, buf, 6), -EINVAL);
	EXPECT_EQ(bb_camera_nv12_to_rgb24(buf, 2, buf, 2, 2, 3, buf, 6), -EINVAL); // odd height
	EXPECT_EQ(bb_camera_nv12_to_rgb24(buf, 2, buf, 2, 2, 2, buf, 5), -EINVAL);
}
