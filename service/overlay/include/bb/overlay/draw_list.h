// SPDX-License-Identifier: MIT
// What the overlay composer (service/overlay) asks the renderer
// (service/render) to draw over one camera frame: plain data, in pixels of
// the camera image, so the composer can be tested without a GPU and the
// renderer without a scene.
//
// Pixel coordinates follow OpenCV: origin at the top-left corner of the
// image, x to the right, y down, pixel centres on integer coordinates (so
// the image spans -0.5 .. width-0.5). Colours are sRGB, non-premultiplied,
// 0..1, alpha 1 = opaque.
//
// Draw order: fills, then lines, then insets (a magnified view is not to be
// hidden by the sea symbols), then texts; inside each layer in the order of
// the vectors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bb::overlay {

struct Vec2 {
	float x = 0, y = 0;
};

struct Rgba {
	float r = 1, g = 1, b = 1, a = 1;
};

// An anti-aliased polyline of constant width (round or miter joins are the
// renderer's choice; ends are butt).
struct Polyline {
	std::vector<Vec2> points;
	bool closed = false;
	float width_px = 2.0f;
	Rgba colour;
};

// A filled simple polygon (not necessarily convex), translucent when
// colour.a < 1.
struct Polygon {
	std::vector<Vec2> points;
	Rgba colour;
};

enum class Anchor { kTopLeft, kTopCentre, kTopRight, kCentreLeft, kCentre, kCentreRight, kBottomLeft, kBottomCentre, kBottomRight };

// A line of UTF-8 text (\n starts a new line) whose box is anchored at pos.
// A background with alpha > 0 fills the text's box plus padding_px.
struct Text {
	std::string utf8;
	Vec2 pos;
	Anchor anchor = Anchor::kTopLeft;
	float size_px = 18.0f;   // nominal font size (em height)
	Rgba colour;
	Rgba background{0, 0, 0, 0};
	float padding_px = 3.0f;
	bool bold = false;
};

// A magnified view of part of the camera frame (the zoom feature): the
// source rectangle of the *camera image* is drawn, scaled, into the
// destination rectangle of the output, with a border.
struct Inset {
	float src_x = 0, src_y = 0, src_w = 0, src_h = 0; // camera pixels
	float dst_x = 0, dst_y = 0, dst_w = 0, dst_h = 0; // output pixels
	Rgba border;
	float border_px = 2.0f;
};

struct DrawList {
	std::vector<Inset> insets;
	std::vector<Polygon> fills;
	std::vector<Polyline> lines;
	std::vector<Text> texts;
	void clear()
	{
		insets.clear();
		fills.clear();
		lines.clear();
		texts.clear();
	}
};

} // namespace bb::overlay
