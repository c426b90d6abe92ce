// SPDX-License-Identifier: MIT
// The shader's YUYV / NV12 conversion against drivers/camera's
// bb_camera_*_to_rgb24 (which matches OpenCV's cvtColor to the bit), on
// frames with padded strides and values across the whole byte range.
#include "bb/camera.h"
#include "bb/camera_convert.h"
#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

using namespace bb::render;

namespace {

constexpr int kW = 640, kH = 360;

std::vector<uint8_t> noise(size_t n, uint32_t seed)
{
	std::vector<uint8_t> v(n);
	for (uint8_t &b : v) {
		seed = seed * 1664525u + 1013904223u;
		b = uint8_t(seed >> 24);
	}
	return v;
}

class FrameYuv : public ::testing::Test {
protected:
	void SetUp() override
	{
		const int ret = egl.init();
		if (ret == -ENODEV)
			GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
		ASSERT_EQ(ret, 0);
		ASSERT_EQ(r.init(kW, kH, 4), 0) << r.error();
	}
	void compare(const std::vector<uint8_t> &expect)
	{
		std::vector<uint8_t> out;
		ASSERT_EQ(r.render(bb::overlay::DrawList{}), 0);
		ASSERT_EQ(r.readRgb(&out), 0);
		ASSERT_EQ(out.size(), expect.size());
		int worst = 0;
		size_t differ = 0;
		for (size_t i = 0; i < out.size(); i++) {
			const int d = std::abs(int(out[i]) - int(expect[i]));
			worst = std::max(worst, d);
			differ += d != 0;
		}
		for (size_t i = 0; i < out.size() && worst > 2; i += 3 * 997)
			if (out[i] != expect[i]) {
				std::printf("px %zu: got %d %d %d want %d %d %d\n", i / 3, out[i], out[i + 1], out[i + 2], expect[i],
				       expect[i + 1], expect[i + 2]);
				break;
			}
		EXPECT_LE(worst, 2) << "vs bb_camera conversion (OpenCV arithmetic)";
		// The shader uses the same integer arithmetic: expect equality.
		EXPECT_EQ(differ, 0u);
	}
	EglOffscreen egl;
	OverlayRenderer r;
};

} // namespace

TEST_F(FrameYuv, YuyvMatchesCpuConversion)
{
	const int stride = kW * 2 + 64; // padded lines, as V4L2 may deliver
	std::vector<uint8_t> yuyv = noise(size_t(stride) * kH, 1);
	// Smooth rows too: noise alone never shows a flipped or shifted image.
	for (int y = 0; y < 40; y++)
		for (int x = 0; x < kW * 2; x++)
			yuyv[size_t(y) * stride + x] = uint8_t((x % 2 == 0) ? x / 2 * 255 / kW : 128 + y);
	std::vector<uint8_t> expect(size_t(kW) * kH * 3);
	ASSERT_EQ(bb_camera_yuyv_to_rgb24(yuyv.data(), stride, kW, kH, expect.data(), kW * 3), 0);
	ASSERT_EQ(r.setFrame(yuyv.data(), BB_CAMERA_FOURCC_YUYV, kW, kH, stride), 0) << r.error();
	compare(expect);
}

TEST_F(FrameYuv, Nv12MatchesCpuConversion)
{
	const int stride = kW + 32, uv_stride = kW + 48, uv_offset = stride * kH + 4096;
	std::vector<uint8_t> buf = noise(size_t(uv_offset) + size_t(uv_stride) * kH / 2, 2);
	std::vector<uint8_t> expect(size_t(kW) * kH * 3);
	ASSERT_EQ(bb_camera_nv12_to_rgb24(buf.data(), stride, buf.data() + uv_offset, uv_stride, kW, kH, expect.data(),
					  kW * 3),
		  0);
	ASSERT_EQ(r.setFrame(buf.data(), BB_CAMERA_FOURCC_NV12, kW, kH, stride, uv_offset, uv_stride), 0) << r.error();
	compare(expect);
	// Tight NV12 with the defaults (UV right after Y, same stride).
	std::vector<uint8_t> tight = noise(size_t(kW) * kH * 3 / 2, 3);
	ASSERT_EQ(bb_camera_nv12_to_rgb24(tight.data(), kW, tight.data() + kW * kH, kW, kW, kH, expect.data(), kW * 3), 0);
	ASSERT_EQ(r.setFrame(tight.data(), BB_CAMERA_FOURCC_NV12, kW, kH, 0), 0) << r.error();
	compare(expect);
}

TEST_F(FrameYuv, Rgb24WithOddStride)
{
	const int stride = kW * 3 + 5; // not a multiple of 3: repacked on upload
	std::vector<uint8_t> buf = noise(size_t(stride) * kH, 4), expect(size_t(kW) * kH * 3);
	for (int y = 0; y < kH; y++)
		std::copy_n(&buf[size_t(y) * stride], kW * 3, &expect[size_t(y) * kW * 3]);
	ASSERT_EQ(r.setFrame(buf.data(), BB_CAMERA_FOURCC_RGB3, kW, kH, stride), 0) << r.error();
	compare(expect);
}

TEST_F(FrameYuv, OddWidthIsRejected)
{
	OverlayRenderer odd;
	ASSERT_EQ(odd.init(kW - 1, kH, 0), 0);
	std::vector<uint8_t> buf(size_t(kW) * kH * 2);
	EXPECT_EQ(odd.setFrame(buf.data(), BB_CAMERA_FOURCC_YUYV, kW - 1, kH, 0), -EINVAL);
	EXPECT_EQ(odd.setFrame(buf.data(), BB_CAMERA_FOURCC_NV12, kW - 1, kH, 0), -EINVAL);
}
