// SPDX-License-Identifier: MIT
// Golden image: typicalList() over syntheticFrame() at 640x360, compared
// with tests/data/render/overlay-typical.png with a tolerance (another Mesa
// or the Pi's V3D rasterises and resolves MSAA a little differently).
// After an intended change: `render_overlay_demo --golden tests/data/render`,
// look at the picture, ship it with the change.
#include "bb/camera.h"
#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"
#include "overlay_scene.h"
#include "png_io.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>

using namespace bb::render;

TEST(RenderGolden, TypicalOverlayMatchesGoldenPng)
{
	EglOffscreen egl;
	const int ret = egl.init();
	if (ret == -ENODEV)
		GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
	ASSERT_EQ(ret, 0);
	constexpr int kW = 640, kH = 360;
	OverlayRenderer r;
	ASSERT_EQ(r.init(kW, kH, 4), 0) << r.error();
	const std::vector<uint8_t> frame = test::syntheticFrame(kW, kH);
	ASSERT_EQ(r.setFrame(frame.data(), BB_CAMERA_FOURCC_RGB3, kW, kH, kW * 3), 0);
	ASSERT_EQ(r.render(test::typicalList(kW, kH)), 0) << r.error();
	std::vector<uint8_t> actual, expect;
	ASSERT_EQ(r.readRgb(&actual), 0);
	int w = 0, h = 0;
	const std::string path = std::string(BB_TEST_DATA_DIR) + "/render/overlay-typical.png";
	ASSERT_TRUE(test::readPng(path, &expect, &w, &h)) << path;
	ASSERT_EQ(w, kW);
	ASSERT_EQ(h, kH);
	double sum = 0;
	size_t far = 0;
	for (size_t i = 0; i < actual.size(); i += 3) {
		int worst = 0;
		for (int k = 0; k < 3; k++) {
			const int d = std::abs(int(actual[i + k]) - int(expect[i + k]));
			sum += d;
			worst = std::max(worst, d);
		}
		far += worst > 32;
	}
	const double mean = sum / double(actual.size());
	const double far_fraction = double(far) / double(actual.size() / 3);
	EXPECT_LT(mean, 1.0);
	EXPECT_LT(far_fraction, 0.003);
	if (mean >= 1.0 || far_fraction >= 0.003) {
		test::writePng("overlay-typical.actual.png", actual, kW, kH);
		std::printf("wrote overlay-typical.actual.png (mean diff %.2f, %.2f%% of pixels off by > 32)\n", mean,
			    100 * far_fraction);
	}
}
