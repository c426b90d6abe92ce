// SPDX-License-Identifier: MIT
// OverlayRenderer on llvmpipe: every primitive of a DrawList over a
// synthetic 1280x720 camera frame, checked as pixel facts.
#include "bb/camera.h"
#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>

using namespace bb::render;
using namespace bb::overlay;

namespace {

constexpr int kW = 1280, kH = 720;

struct Px {
	int r, g, b;
};

// A smooth frame: every pixel's value is known, and neighbours differ a
// little so that a misplaced background would show.
std::vector<uint8_t> frame()
{
	std::vector<uint8_t> rgb(size_t(kW) * kH * 3);
	for (int y = 0; y < kH; y++)
		for (int x = 0; x < kW; x++) {
			uint8_t *p = &rgb[(size_t(y) * kW + x) * 3];
			p[0] = uint8_t(40 + x * 100 / kW);
			p[1] = uint8_t(60 + y * 100 / kH);
			p[2] = uint8_t(120 + ((x / 7 + y / 5) % 3) * 10);
		}
	// A checkerboard of 4 px cells at (800..864, 500..564) for the inset.
	for (int y = 500; y < 564; y++)
		for (int x = 800; x < 864; x++) {
			uint8_t *p = &rgb[(size_t(y) * kW + x) * 3];
			const bool white = ((x - 800) / 4 + (y - 500) / 4) % 2 == 0;
			p[0] = p[1] = p[2] = white ? 250 : 10;
		}
	return rgb;
}

class OverlayRender : public ::testing::Test {
protected:
	void SetUp() override
	{
		const int ret = egl.init();
		if (ret == -ENODEV)
			GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
		ASSERT_EQ(ret, 0);
		ASSERT_EQ(r.init(kW, kH, 4), 0) << r.error();
		in = frame();
		ASSERT_EQ(r.setFrame(in.data(), BB_CAMERA_FOURCC_RGB3, kW, kH, kW * 3), 0) << r.error();
	}
	Px at(int x, int y) const
	{
		const uint8_t *p = &out[(size_t(y) * kW + x) * 3];
		return {p[0], p[1], p[2]};
	}
	Px frameAt(int x, int y) const
	{
		const uint8_t *p = &in[(size_t(y) * kW + x) * 3];
		return {p[0], p[1], p[2]};
	}
	bool unchanged(int x, int y) const
	{
		const Px a = at(x, y), b = frameAt(x, y);
		return a.r == b.r && a.g == b.g && a.b == b.b;
	}
	void draw(const DrawList &dl)
	{
		ASSERT_EQ(r.render(dl), 0) << r.error();
		ASSERT_EQ(r.readRgb(&out), 0);
		ASSERT_EQ(out.size(), size_t(kW) * kH * 3);
	}
	EglOffscreen egl;
	OverlayRenderer r;
	std::vector<uint8_t> in, out;
};

::testing::AssertionResult near(Px a, Px e, int tol)
{
	if (std::abs(a.r - e.r) <= tol && std::abs(a.g - e.g) <= tol && std::abs(a.b - e.b) <= tol)
		return ::testing::AssertionSuccess();
	return ::testing::AssertionFailure() << "(" << a.r << "," << a.g << "," << a.b << ") vs expected (" << e.r << ","
					     << e.g << "," << e.b << ") +-" << tol;
}

} // namespace

TEST_F(OverlayRender, EmptyListIsTheFrameExactly)
{
	draw(DrawList{});
	EXPECT_EQ(out, in) << "background must be the camera frame, pixel for pixel, top row first";
	EXPECT_EQ(r.samples(), 4);
}

TEST_F(OverlayRender, LinesFollowTheirPathAndNothingElse)
{
	DrawList dl;
	dl.lines.push_back({{{100, 100}, {500, 100}}, false, 4, Rgba{1, 0, 0, 1}});       // horizontal, red
	dl.lines.push_back({{{100, 200}, {400, 400}}, false, 1.5f, Rgba{0, 1, 0, 1}});    // diagonal, green
	dl.lines.push_back({{{600, 100}, {700, 250}, {560, 250}}, true, 6, Rgba{1, 1, 0, 1}}); // closed triangle
	dl.lines.push_back({{{900, 50}, {900, 300}}, false, 10, Rgba{0, 0, 1, 1}});       // wide, vertical
	draw(dl);
	// GIVEN opaque lines WHEN rendered THEN the centre line has their colour
	for (int x = 110; x <= 490; x += 20)
		EXPECT_TRUE(near(at(x, 100), {255, 0, 0}, 0)) << x;
	for (int y = 60; y <= 290; y += 10) {
		EXPECT_TRUE(near(at(900, y), {0, 0, 255}, 0)) << y;
		EXPECT_TRUE(near(at(896, y), {0, 0, 255}, 0)) << y; // 10 px wide: 895..905
		EXPECT_TRUE(unchanged(890, y)) << y;
		EXPECT_TRUE(unchanged(910, y)) << y;
	}
	// The thin diagonal: greenest pixel in each column is on the path.
	for (int x = 120; x <= 380; x += 20) {
		const double yc = 200 + (x - 100) * 200.0 / 300.0;
		int best_y = 0, best_g = -1;
		for (int y = int(yc) - 6; y <= int(yc) + 6; y++)
			if (at(x, y).g - at(x, y).r > best_g)
				best_g = at(x, y).g - at(x, y).r, best_y = y;
		EXPECT_LE(std::abs(best_y - yc), 1.0) << x;
		EXPECT_GT(at(x, best_y).g, 200) << x;
		EXPECT_TRUE(unchanged(x, int(yc) + 6)) << x;
		EXPECT_TRUE(unchanged(x, int(yc) - 6)) << x;
	}
	// The triangle: its edges, its joins (round), and an untouched inside.
	EXPECT_TRUE(near(at(630, 250), {255, 255, 0}, 0));
	EXPECT_TRUE(near(at(700, 250), {255, 255, 0}, 0)); // a join
	EXPECT_TRUE(near(at(600, 100), {255, 255, 0}, 0)); // the closing join
	EXPECT_TRUE(unchanged(630, 220));
	// Anti-aliasing: the 4 px line's edges at y = 98 and 102 cover the
	// pixels beside it by half, so they are blends, not frame or red.
	const Px edge = at(300, 98);
	EXPECT_GT(edge.r, frameAt(300, 98).r + 60);
	EXPECT_LT(edge.r, 250);
	EXPECT_TRUE(unchanged(300, 96));
	EXPECT_TRUE(unchanged(300, 104));
	// Far from everything: the frame.
	EXPECT_TRUE(unchanged(1100, 600));
	EXPECT_TRUE(unchanged(300, 300));
}

TEST_F(OverlayRender, TranslucentLinesBlendOnceWhereTheyOverlap)
{
	DrawList dl;
	// One polyline that crosses itself (an X plus a joint): every sample
	// of it is blended once, so the crossing is no darker than the rest.
	dl.lines.push_back({{{100, 500}, {300, 700}, {300, 500}, {100, 700}}, false, 8, Rgba{1, 1, 1, 0.5f}});
	draw(dl);
	const auto expect = [&](int x, int y) {
		const Px f = frameAt(x, y);
		return Px{int(std::lround(0.5 * 255 + 0.5 * f.r)), int(std::lround(0.5 * 255 + 0.5 * f.g)),
			  int(std::lround(0.5 * 255 + 0.5 * f.b))};
	};
	EXPECT_TRUE(near(at(200, 600), expect(200, 600), 3)) << "the crossing";
	EXPECT_TRUE(near(at(150, 550), expect(150, 550), 3));
	EXPECT_TRUE(near(at(300, 650), expect(300, 650), 3));
	EXPECT_TRUE(near(at(300, 700 - 2), expect(300, 698), 3)) << "the joint";
}

TEST_F(OverlayRender, TranslucentConcavePolygon)
{
	DrawList dl;
	// An L: concave, so a plain triangle fan would spill into the notch.
	const Rgba c{0.1f, 0.2f, 0.9f, 0.4f};
	dl.fills.push_back({{{200, 300}, {400, 300}, {400, 350}, {250, 350}, {250, 500}, {200, 500}}, c});
	draw(dl);
	for (const auto &[x, y] : {std::pair{210, 310}, {390, 340}, {220, 490}, {240, 400}}) {
		const Px f = frameAt(x, y);
		const Px e{int(std::lround(0.4 * 0.1 * 255 + 0.6 * f.r)), int(std::lround(0.4 * 0.2 * 255 + 0.6 * f.g)),
			   int(std::lround(0.4 * 0.9 * 255 + 0.6 * f.b))};
		EXPECT_TRUE(near(at(x, y), e, 3)) << x << "," << y;
	}
	EXPECT_TRUE(unchanged(300, 420)) << "the notch of the L";
	EXPECT_TRUE(unchanged(395, 450));
	EXPECT_TRUE(unchanged(190, 400));
	EXPECT_TRUE(unchanged(300, 290));
}

TEST_F(OverlayRender, TextAtEachAnchorStaysInsideItsMeasuredBox)
{
	const Anchor anchors[9] = {Anchor::kTopLeft,    Anchor::kTopCentre,    Anchor::kTopRight,
				   Anchor::kCentreLeft, Anchor::kCentre,       Anchor::kCentreRight,
				   Anchor::kBottomLeft, Anchor::kBottomCentre, Anchor::kBottomRight};
	DrawList dl;
	for (int k = 0; k < 9; k++) {
		Text t;
		t.utf8 = k == 4 ? "Buoy 3\n1.6 nm 273\xc2\xb0" : "Buoy 2 0.8 nm";
		t.pos = {200.0f + 400.0f * (k % 3), 150.0f + 200.0f * (k / 3)};
		t.anchor = anchors[k];
		t.size_px = 20;
		t.colour = {1, 1, 1, 1};
		t.background = {0.2f, 0.2f, 0.2f, 1};
		t.padding_px = 4;
		t.bold = k % 2;
		dl.texts.push_back(t);
	}
	draw(dl);
	const Font &font = r.font();
	for (int k = 0; k < 9; k++) {
		const Text &t = dl.texts[k];
		const Box box = font.box(t), pad = font.paddedBox(t);
		// The anchor point of the box is where pos says (to half a pixel).
		const float fx = (k % 3) * 0.5f, fy = (k / 3) * 0.5f;
		EXPECT_NEAR(box.left + fx * box.width(), t.pos.x, 0.5f) << k;
		EXPECT_NEAR(box.top + fy * box.height(), t.pos.y, 0.5f) << k;
		// Pixel index ranges (edges at n - 0.5).
		const int bx0 = int(box.left + 0.5f), bx1 = int(box.right + 0.5f);
		const int by0 = int(box.top + 0.5f), by1 = int(box.bottom + 0.5f);
		const int px0 = int(pad.left + 0.5f), px1 = int(pad.right + 0.5f);
		const int py0 = int(pad.top + 0.5f), py1 = int(pad.bottom + 0.5f);
		int text_px = 0, stray = 0, bg_wrong = 0;
		for (int y = py0 - 2; y < py1 + 2; y++)
			for (int x = px0 - 2; x < px1 + 2; x++) {
				const bool in_pad = x >= px0 && x < px1 && y >= py0 && y < py1;
				const bool in_box = x >= bx0 && x < bx1 && y >= by0 && y < by1;
				const Px p = at(x, y);
				if (!in_pad) {
					bg_wrong += !unchanged(x, y); // just outside: the frame
					continue;
				}
				const bool grey = p.r == 51 && p.g == 51 && p.b == 51;
				if (!grey) {
					text_px++;
					stray += !in_box;
				}
			}
		EXPECT_GT(text_px, 100) << k;
		EXPECT_EQ(stray, 0) << "text pixels outside the measured box, text " << k;
		EXPECT_EQ(bg_wrong, 0) << "background box larger than paddedBox(), text " << k;
		// The background fills the padding exactly: corners are grey.
		EXPECT_TRUE(near(at(px0, py0), {51, 51, 51}, 0)) << k;
		EXPECT_TRUE(near(at(px1 - 1, py1 - 1), {51, 51, 51}, 0)) << k;
		// Crisp: some glyph pixels are pure white (hinted stems).
		int white = 0;
		for (int y = by0; y < by1; y++)
			for (int x = bx0; x < bx1; x++)
				white += at(x, y).r == 255 && at(x, y).g == 255;
		EXPECT_GT(white, 20) << k;
	}
}

TEST_F(OverlayRender, InsetShowsTheMagnifiedFrame)
{
	DrawList dl;
	// GIVEN the checkerboard's 16x16 top-left cells (4 px each) zoomed 4x
	// into (100..164)*... i.e. 64 px -> 256 px
	Inset in;
	in.src_x = 799.5f, in.src_y = 499.5f, in.src_w = 64, in.src_h = 64; // pixel edges
	in.dst_x = 99.5f, in.dst_y = 99.5f, in.dst_w = 256, in.dst_h = 256;
	in.border = {1, 0.5f, 0, 1};
	in.border_px = 3;
	dl.insets.push_back(in);
	draw(dl);
	// THEN each 16 px output cell has its source cell's colour at its centre
	for (int cy = 0; cy < 16; cy++)
		for (int cx = 0; cx < 16; cx++) {
			const Px p = at(100 + cx * 16 + 8, 100 + cy * 16 + 8);
			const int e = (cx + cy) % 2 == 0 ? 250 : 10;
			EXPECT_TRUE(near(p, {e, e, e}, 2)) << cx << "," << cy;
		}
	// The border: outside dst, 3 px, orange; the frame beyond it.
	EXPECT_TRUE(near(at(98, 200), {255, 128, 0}, 1));
	EXPECT_TRUE(near(at(97, 200), {255, 128, 0}, 1));
	EXPECT_TRUE(near(at(200, 356), {255, 128, 0}, 1));
	EXPECT_TRUE(unchanged(95, 200));
	EXPECT_TRUE(unchanged(200, 360));
	// The source region itself is not touched.
	EXPECT_TRUE(unchanged(810, 510));
}

TEST_F(OverlayRender, DrawOrderAndClearFrame)
{
	DrawList dl;
	dl.fills.push_back({{{100, 100}, {200, 100}, {200, 200}, {100, 200}}, Rgba{0, 0, 1, 1}});
	dl.lines.push_back({{{90, 150}, {210, 150}}, false, 4, Rgba{1, 0, 0, 1}});
	draw(dl);
	// Lines are drawn over fills (draw_list.h's layer order).
	EXPECT_TRUE(near(at(150, 150), {255, 0, 0}, 0));
	EXPECT_TRUE(near(at(150, 120), {0, 0, 255}, 0));
	// Without a frame: the plain background colour.
	r.clearFrame(Rgba{0.5f, 0.25f, 0, 1});
	draw(DrawList{});
	EXPECT_TRUE(near(at(0, 0), {128, 64, 0}, 1));
	EXPECT_TRUE(near(at(kW - 1, kH - 1), {128, 64, 0}, 1));
}

TEST_F(OverlayRender, BadArguments)
{
	EXPECT_EQ(r.setFrame(nullptr, BB_CAMERA_FOURCC_RGB3, kW, kH, 0), -EINVAL);
	EXPECT_EQ(r.setFrame(in.data(), BB_CAMERA_FOURCC_RGB3, kW / 2, kH, 0), -EINVAL) << "size differs from init";
	EXPECT_EQ(r.setFrame(in.data(), BB_CAMERA_FOURCC_MJPG, kW, kH, 0), -EINVAL);
	EXPECT_EQ(r.setFrame(in.data(), BB_CAMERA_FOURCC_RGB3, kW, kH, kW), -EINVAL) << "stride too short";
	EXPECT_EQ(r.setFrameDmabuf(-1, BB_CAMERA_FOURCC_NV12, kW, kH, kW), -ENOTSUP);
	OverlayRenderer fresh;
	EXPECT_EQ(fresh.render(DrawList{}), -EINVAL) << "render before init";
	EXPECT_EQ(fresh.init(0, 10), -EINVAL);
	EXPECT_EQ(fresh.init(64, 64, 4, "/nonexistent.ttf"), -ENOENT);
	EXPECT_NE(fresh.error().find("/nonexistent.ttf"), std::string::npos);
	// Degenerate primitives draw nothing and fail nothing.
	DrawList dl;
	dl.lines.push_back({{{10, 10}}, false, 2, Rgba{}});
	dl.lines.push_back({{{10, 10}, {10, 10}}, false, 2, Rgba{}});
	dl.lines.push_back({{{10, 10}, {50, 10}}, false, 0, Rgba{}});
	dl.fills.push_back({{{10, 10}, {20, 20}}, Rgba{}});
	dl.texts.push_back({});
	dl.insets.push_back({});
	draw(dl);
	EXPECT_EQ(out, in);
}
