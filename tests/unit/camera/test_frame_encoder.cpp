// SPDX-License-Identifier: MIT
// FrameEncoder: header fields, JPEG from YUYV / NV12 planes round trip
// (decoded JPEG vs the cvtColor-equivalent RGB of the original, PSNR bound),
// MJPEG kept byte for byte, raw frames packed, bad input rejected.
#include <bb/camera_convert.h>
#include <bb/capture/frame_codec.h>
#include <bb/log/channels.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

using namespace bb;
using namespace bb::capture;

namespace {

// A smooth synthetic "scene" (sky gradient, sea, a few objects) as BT.601
// limited-range YUYV with padded rows, like a UVC camera.
struct Yuv {
	uint32_t w, h, stride;
	std::vector<uint8_t> data;
};

cv::Mat sceneRgb(int w, int h)
{
	cv::Mat img(h, w, CV_8UC3);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			cv::Vec3b &p = img.at<cv::Vec3b>(y, x);
			if (y < h / 2)
				p = cv::Vec3b((uint8_t)(120 + 80 * y / h), (uint8_t)(160 + 60 * y / h), 235);
			else
				p = cv::Vec3b(20, (uint8_t)(60 + 40 * x / w), (uint8_t)(90 + 50 * (y - h / 2) / h));
		}
	cv::circle(img, {w / 3, h / 2 + h / 8}, h / 10, cv::Scalar(220, 40, 30), cv::FILLED);
	cv::rectangle(img, {w / 2, h / 2 - h / 6}, {w / 2 + w / 12, h / 2 + h / 20}, cv::Scalar(240, 240, 240),
		      cv::FILLED);
	cv::GaussianBlur(img, img, {5, 5}, 1.2);
	return img;
}

void ycc(const cv::Vec3b &p, int *y, int *u, int *v)
{
	*y = (int)std::lround(16 + (65.481 * p[0] + 128.553 * p[1] + 24.966 * p[2]) / 255);
	*u = (int)std::lround(128 + (-37.797 * p[0] - 74.203 * p[1] + 112.0 * p[2]) / 255);
	*v = (int)std::lround(128 + (112.0 * p[0] - 93.786 * p[1] - 18.214 * p[2]) / 255);
}

Yuv toYuyv(const cv::Mat &rgb, uint32_t pad)
{
	Yuv o{(uint32_t)rgb.cols, (uint32_t)rgb.rows, (uint32_t)rgb.cols * 2 + pad, {}};
	o.data.assign((size_t)o.stride * o.h, 0);
	for (int r = 0; r < rgb.rows; r++)
		for (int x = 0; x < rgb.cols; x += 2) {
			int y0, y1, u0, u1, v0, v1;
			ycc(rgb.at<cv::Vec3b>(r, x), &y0, &u0, &v0);
			ycc(rgb.at<cv::Vec3b>(r, x + 1), &y1, &u1, &v1);
			uint8_t *d = o.data.data() + (size_t)r * o.stride + 2 * x;
			d[0] = (uint8_t)y0, d[1] = (uint8_t)((u0 + u1 + 1) / 2), d[2] = (uint8_t)y1,
			d[3] = (uint8_t)((v0 + v1 + 1) / 2);
		}
	return o;
}

Yuv toNv12(const cv::Mat &rgb)
{
	Yuv o{(uint32_t)rgb.cols, (uint32_t)rgb.rows, (uint32_t)rgb.cols, {}};
	o.data.assign((size_t)o.w * o.h * 3 / 2, 0);
	for (int r = 0; r < rgb.rows; r++)
		for (int x = 0; x < rgb.cols; x++) {
			int y, u, v;
			ycc(rgb.at<cv::Vec3b>(r, x), &y, &u, &v);
			o.data[(size_t)r * o.w + x] = (uint8_t)y;
			if (!(r & 1) && !(x & 1)) {
				o.data[(size_t)o.w * o.h + (size_t)(r / 2) * o.w + x] = (uint8_t)u;
				o.data[(size_t)o.w * o.h + (size_t)(r / 2) * o.w + x + 1] = (uint8_t)v;
			}
		}
	return o;
}

Frame frameOf(const Yuv &y, uint32_t fourcc)
{
	Frame f{};
	f.frame.hdr.t_meas_ns = 123456789000ull;
	f.frame.hdr.t_rx_ns = 123470000000ull;
	f.frame.hdr.seq = 77;
	f.frame.hdr.flags = BB_SAMPLE_VALID;
	f.frame.width = y.w;
	f.frame.height = y.h;
	f.frame.stride = y.stride;
	f.frame.fourcc = fourcc;
	f.frame.sequence = 12;
	f.frame.exposure_us = 8000;
	f.frame.bytes = (uint32_t)y.data.size();
	f.frame.dmabuf_fd = -1;
	f.frame.cpu = y.data.data();
	f.t_exposure_start_ns = 123452789000ull;
	if (fourcc == BB_CAMERA_FOURCC_NV12) {
		f.uv_offset = y.w * y.h;
		f.uv_stride = y.w;
	}
	return f;
}

// Decode a recorded message back to RGB through the replay path's decoder.
cv::Mat decodeMessage(const std::vector<uint8_t> &msg, rec::FrameHeader *h)
{
	EXPECT_TRUE(rec::parseFrameHeader(msg.data(), msg.size(), h));
	Frame f;
	EXPECT_EQ(frameFromMessage(msg.data(), msg.size(), &f), 0);
	FrameDecoder dec;
	RgbImage img;
	EXPECT_EQ(dec.toRgb(f, &img), 0);
	return cv::Mat((int)img.height_px, (int)img.width_px, CV_8UC3, img.rgb.data()).clone();
}

cv::Mat reference(const Yuv &y, uint32_t fourcc)
{
	cv::Mat rgb((int)y.h, (int)y.w, CV_8UC3);
	if (fourcc == BB_CAMERA_FOURCC_YUYV)
		bb_camera_yuyv_to_rgb24(y.data.data(), y.stride, y.w, y.h, rgb.data, (uint32_t)rgb.step);
	else
		bb_camera_nv12_to_rgb24(y.data.data(), y.w, y.data.data() + (size_t)y.w * y.h, y.w, y.w, y.h, rgb.data,
					(uint32_t)rgb.step);
	return rgb;
}

} // namespace

TEST(FrameEncoder, YuyvToJpegRoundTrip)
{
	// GIVEN a 640x360 YUYV frame with padded rows
	const cv::Mat rgb = sceneRgb(640, 360);
	const Yuv yuyv = toYuyv(rgb, 64);
	const Frame f = frameOf(yuyv, BB_CAMERA_FOURCC_YUYV);

	// WHEN encoded at quality 85 and decoded again
	FrameEncoder enc({RecordFormat::kJpeg, 85});
	std::vector<uint8_t> msg;
	ASSERT_EQ(enc.encode(f, &msg), 0);
	rec::FrameHeader h;
	const cv::Mat back = decodeMessage(msg, &h);

	// THEN the header carries the frame's facts and the pixels survive
	EXPECT_EQ(h.fourcc, BB_CAMERA_FOURCC_MJPG);
	EXPECT_EQ(h.width, 640u);
	EXPECT_EQ(h.height, 360u);
	EXPECT_EQ(h.sequence, 77u);
	EXPECT_EQ(h.t_meas_ns, f.frame.hdr.t_meas_ns);
	EXPECT_EQ(h.t_exposure_start_ns, f.t_exposure_start_ns);
	EXPECT_EQ(h.exposure_us, 8000u);
	EXPECT_LT(msg.size(), yuyv.data.size() / 5); // it did compress
	ASSERT_EQ(back.size(), rgb.size());
	const double psnr = cv::PSNR(back, reference(yuyv, BB_CAMERA_FOURCC_YUYV));
	std::printf("YUYV 640x360 -> JPEG q85: %zu bytes, PSNR %.1f dB vs cvtColor RGB\n", msg.size(), psnr);
	EXPECT_GT(psnr, 36.0);
	// The range expansion is right: no global brightness offset.
	const cv::Scalar m1 = cv::mean(back), m2 = cv::mean(reference(yuyv, BB_CAMERA_FOURCC_YUYV));
	for (int c = 0; c < 3; c++)
		EXPECT_NEAR(m1[c], m2[c], 1.5) << "channel " << c;
}

TEST(FrameEncoder, Nv12ToJpegRoundTrip)
{
	const cv::Mat rgb = sceneRgb(320, 240);
	const Yuv nv12 = toNv12(rgb);
	FrameEncoder enc;
	std::vector<uint8_t> msg;
	ASSERT_EQ(enc.encode(frameOf(nv12, BB_CAMERA_FOURCC_NV12), &msg), 0);
	rec::FrameHeader h;
	const cv::Mat back = decodeMessage(msg, &h);
	EXPECT_EQ(h.fourcc, BB_CAMERA_FOURCC_MJPG);
	const double psnr = cv::PSNR(back, reference(nv12, BB_CAMERA_FOURCC_NV12));
	std::printf("NV12 320x240 -> JPEG q85: %zu bytes, PSNR %.1f dB\n", msg.size(), psnr);
	EXPECT_GT(psnr, 36.0);
}

TEST(FrameEncoder, LowerQualityIsSmallerAndWorse)
{
	const Yuv yuyv = toYuyv(sceneRgb(320, 240), 0);
	const Frame f = frameOf(yuyv, BB_CAMERA_FOURCC_YUYV);
	std::vector<uint8_t> hi, lo;
	FrameEncoder e95({RecordFormat::kJpeg, 95}), e20({RecordFormat::kJpeg, 20});
	ASSERT_EQ(e95.encode(f, &hi), 0);
	ASSERT_EQ(e20.encode(f, &lo), 0);
	EXPECT_LT(lo.size(), hi.size());
	rec::FrameHeader h;
	const cv::Mat ref = reference(yuyv, BB_CAMERA_FOURCC_YUYV);
	EXPECT_GT(cv::PSNR(decodeMessage(hi, &h), ref), cv::PSNR(decodeMessage(lo, &h), ref));
}

TEST(FrameEncoder, MjpegIsStoredAsItCame)
{
	std::vector<uint8_t> jpeg;
	cv::imencode(".jpg", sceneRgb(64, 48), jpeg);
	Yuv y{64, 48, 0, jpeg};
	Frame f = frameOf(y, BB_CAMERA_FOURCC_MJPG);
	FrameEncoder enc({RecordFormat::kRaw, 85}); // format does not matter for MJPG
	std::vector<uint8_t> msg;
	ASSERT_EQ(enc.encode(f, &msg), 0);
	ASSERT_EQ(msg.size(), sizeof(rec::FrameHeader) + jpeg.size());
	EXPECT_EQ(std::memcmp(msg.data() + sizeof(rec::FrameHeader), jpeg.data(), jpeg.size()), 0);
}

TEST(FrameEncoder, RawFramesArePackedWithoutPadding)
{
	const cv::Mat rgb = sceneRgb(16, 8);
	const Yuv yuyv = toYuyv(rgb, 12);
	FrameEncoder raw({RecordFormat::kRaw, 85});
	std::vector<uint8_t> msg;
	ASSERT_EQ(raw.encode(frameOf(yuyv, BB_CAMERA_FOURCC_YUYV), &msg), 0);
	ASSERT_EQ(msg.size(), sizeof(rec::FrameHeader) + 16 * 2 * 8);
	rec::FrameHeader h;
	ASSERT_TRUE(rec::parseFrameHeader(msg.data(), msg.size(), &h));
	EXPECT_EQ(h.fourcc, BB_CAMERA_FOURCC_YUYV);
	for (int r = 0; r < 8; r++)
		EXPECT_EQ(std::memcmp(msg.data() + h.header_bytes + r * 32, yuyv.data.data() + r * yuyv.stride, 32), 0);
	// And it decodes to exactly the cvtColor RGB.
	const cv::Mat back = decodeMessage(msg, &h);
	EXPECT_EQ(cv::norm(back, reference(yuyv, BB_CAMERA_FOURCC_YUYV), cv::NORM_INF), 0);

	const Yuv nv12 = toNv12(rgb);
	ASSERT_EQ(raw.encode(frameOf(nv12, BB_CAMERA_FOURCC_NV12), &msg), 0);
	ASSERT_EQ(msg.size(), sizeof(rec::FrameHeader) + 16 * 8 * 3 / 2);
	EXPECT_EQ(std::memcmp(msg.data() + sizeof(rec::FrameHeader), nv12.data.data(), nv12.data.size()), 0);
}

TEST(FrameEncoder, RejectsBadFrames)
{
	const Yuv yuyv = toYuyv(sceneRgb(16, 8), 0);
	FrameEncoder enc;
	std::vector<uint8_t> msg;
	Frame f = frameOf(yuyv, BB_CAMERA_FOURCC_YUYV);
	f.frame.bytes = 100; // shorter than 16x8 YUYV
	EXPECT_EQ(enc.encode(f, &msg), -EINVAL);
	f = frameOf(yuyv, BB_CAMERA_FOURCC('G', 'R', 'E', 'Y'));
	EXPECT_EQ(enc.encode(f, &msg), -EINVAL);
	f = frameOf(yuyv, BB_CAMERA_FOURCC_YUYV);
	f.frame.cpu = nullptr;
	EXPECT_EQ(enc.encode(f, &msg), -EINVAL);
	FrameEncoder bad_q({RecordFormat::kJpeg, 0});
	EXPECT_EQ(bad_q.encode(frameOf(yuyv, BB_CAMERA_FOURCC_YUYV), &msg), -EINVAL);
}
