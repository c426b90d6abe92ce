// SPDX-License-Identifier: MIT
// Not a test. render_overlay_demo --golden DIR   writes DIR/overlay-typical.png
//             render_overlay_demo --bench [N [S]] ms per frame at 1920x1080, S MSAA samples (4)
//             render_overlay_demo --png FILE     the 1920x1080 frame, to look at
// The benchmark times render() of typicalList() (finished with glFinish,
// which is what a display's swap waits for), setFrame() of a YUYV frame
// (upload + conversion pass) and readRgb(), each as a median of N frames.
#include "bb/camera.h"
#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"
#include "overlay_scene.h"
#include "png_io.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

using namespace bb::render;

namespace {

double nowMs()
{
	return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v)
{
	std::sort(v.begin(), v.end());
	return v.empty() ? 0 : v[v.size() / 2];
}

int renderTo(int w, int h, const std::string &png)
{
	OverlayRenderer r;
	if (r.init(w, h, 4) < 0) {
		std::fprintf(stderr, "init: %s\n", r.error().c_str());
		return 1;
	}
	const std::vector<uint8_t> frame = test::syntheticFrame(w, h);
	std::vector<uint8_t> rgb;
	if (r.setFrame(frame.data(), BB_CAMERA_FOURCC_RGB3, w, h, w * 3) < 0 || r.render(test::typicalList(w, h)) < 0 ||
	    r.readRgb(&rgb) < 0 || !test::writePng(png, rgb, w, h)) {
		std::fprintf(stderr, "render failed: %s\n", r.error().c_str());
		return 1;
	}
	std::printf("wrote %s\n", png.c_str());
	return 0;
}

int bench(int n, int samples)
{
	constexpr int kW = 1920, kH = 1080;
	OverlayRenderer r;
	if (r.init(kW, kH, samples) < 0) {
		std::fprintf(stderr, "init: %s\n", r.error().c_str());
		return 1;
	}
	// YUYV of the synthetic frame (the chroma does not matter for timing).
	const std::vector<uint8_t> rgb = test::syntheticFrame(kW, kH);
	std::vector<uint8_t> yuyv(size_t(kW) * kH * 2);
	for (size_t i = 0; i < size_t(kW) * kH; i++) {
		yuyv[2 * i] = uint8_t(16 + rgb[3 * i + 1] * 219 / 255);
		yuyv[2 * i + 1] = 128;
	}
	const bb::overlay::DrawList dl = test::typicalList(kW, kH);
	std::vector<double> t_set, t_render, t_read;
	std::vector<uint8_t> out;
	for (int i = 0; i < n + 3; i++) { // 3 warm-up frames (shader JIT, atlas)
		double t0 = nowMs();
		r.setFrame(yuyv.data(), BB_CAMERA_FOURCC_YUYV, kW, kH, kW * 2);
		glFinish();
		double t1 = nowMs();
		r.render(dl);
		glFinish();
		double t2 = nowMs();
		r.readRgb(&out);
		double t3 = nowMs();
		if (i >= 3) {
			t_set.push_back(t1 - t0);
			t_render.push_back(t2 - t1);
			t_read.push_back(t3 - t2);
		}
	}
	std::printf("%s, 1920x1080, MSAA %dx, %zu lines %zu fills %zu texts %zu insets, median of %d frames:\n",
		    reinterpret_cast<const char *>(glGetString(GL_RENDERER)), r.samples(), dl.lines.size(),
		    dl.fills.size(), dl.texts.size(), dl.insets.size(), n);
	std::printf("  setFrame(YUYV) %.2f ms   render() %.2f ms   readRgb() %.2f ms\n", median(t_set),
		    median(t_render), median(t_read));
	return 0;
}

} // namespace

int main(int argc, char **argv)
{
	EglOffscreen egl;
	if (egl.init() < 0) {
		std::fprintf(stderr, "no EGL display / OpenGL ES 3.0 context\n");
		return 77;
	}
	if (argc == 3 && std::strcmp(argv[1], "--golden") == 0)
		return renderTo(640, 360, std::string(argv[2]) + "/overlay-typical.png");
	if (argc == 3 && std::strcmp(argv[1], "--png") == 0)
		return renderTo(1920, 1080, argv[2]);
	if (argc >= 2 && std::strcmp(argv[1], "--bench") == 0)
		return bench(argc >= 3 ? std::max(1, std::atoi(argv[2])) : 30, argc >= 4 ? std::atoi(argv[3]) : 4);
	std::fprintf(stderr, "usage: %s --golden DIR | --png FILE | --bench [N [samples]]\n", argv[0]);
	return 2;
}
