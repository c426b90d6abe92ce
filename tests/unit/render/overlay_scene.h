// SPDX-License-Identifier: MIT
// A synthetic camera frame and a typical AR DrawList, shared by the golden
// test and render_overlay_demo (golden writer and benchmark). Everything
// scales with the image size, so the golden is small and the benchmark
// full HD.
#pragma once

#include "bb/overlay/draw_list.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace bb::render::test {

// Sky over sea with a horizon at 45 % height, a checkerboard "ship" to zoom
// into, and a little texture so insets show magnification.
inline std::vector<uint8_t> syntheticFrame(int w, int h)
{
	std::vector<uint8_t> rgb(size_t(w) * h * 3);
	const int horizon = int(0.45 * h);
	const int bx0 = int(0.62 * w), bx1 = int(0.70 * w), by0 = horizon - int(0.06 * h), by1 = horizon + 2;
	const int cell = std::max(2, w / 160);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			uint8_t *p = &rgb[(size_t(y) * w + x) * 3];
			int r, g, b;
			if (y < horizon) {
				const double t = double(y) / horizon;
				r = int(90 + 80 * t), g = int(140 + 60 * t), b = int(210 - 10 * t);
			} else {
				const double t = double(y - horizon) / (h - horizon);
				const int wave = int(12 * std::sin(x * 0.21 + y * 0.9) * (0.3 + t));
				r = int(30 + 20 * t) + wave / 2, g = int(70 + 30 * t) + wave, b = int(100 + 20 * t) + wave;
			}
			if (x >= bx0 && x < bx1 && y >= by0 && y < by1) {
				const bool dark = ((x - bx0) / cell + (y - by0) / cell) % 2;
				r = g = b = dark ? 40 : 230;
				if (!dark && (x - bx0) / cell % 3 == 0)
					r = 220, g = 60, b = 50;
			}
			p[0] = uint8_t(std::clamp(r, 0, 255));
			p[1] = uint8_t(std::clamp(g, 0, 255));
			p[2] = uint8_t(std::clamp(b, 0, 255));
		}
	return rgb;
}

// What the composer draws on a typical lookout frame: a horizon line,
// heading ticks, two buoy markers with labels, a ship box with a zoom
// inset, a translucent danger area, and a status line.
inline overlay::DrawList typicalList(int w, int h)
{
	using namespace overlay;
	const float s = float(w) / 1280.0f; // everything was laid out at 1280x720
	// Text stays readable on small images (the golden): never below 11 px.
	const auto text_px = [s](float px) { return std::max(11.0f, px * s); };
	const float horizon = std::floor(0.45f * float(h));
	DrawList dl;
	// The zoom: the ship's box, three times, keeping its aspect ratio.
	const float sw = 0.08f * w + 8, sh = 0.06f * h + 10;
	dl.insets.push_back({0.62f * w - 4, horizon - 0.06f * h - 4, sw, sh, 0.02f * w, 0.62f * h, 3 * sw, 3 * sh,
			     Rgba{1, 0.85f, 0.2f, 1}, 2 * s});
	// A danger area (shallows): concave, translucent.
	dl.fills.push_back({{{0.45f * w, 0.97f * h}, {0.62f * w, 0.60f * h}, {0.80f * w, 0.72f * h}, {0.74f * w, 0.92f * h},
			     {0.62f * w, 0.78f * h}},
			    Rgba{0.9f, 0.1f, 0.1f, 0.35f}});
	dl.lines.push_back({{{0, horizon + 0.5f}, {float(w) - 1, horizon - 3.5f * s}}, false, 1.5f * s, Rgba{0, 1, 0.6f, 0.8f}});
	for (int k = 0; k <= 12; k++) {
		const float x = float(w) * k / 12.0f;
		const float len = (k % 3 == 0 ? 18 : 9) * s;
		dl.lines.push_back({{{x, 8 * s}, {x, 8 * s + len}}, false, 2 * s, Rgba{1, 1, 1, 0.9f}});
	}
	const Vec2 buoys[2] = {{0.12f * w, horizon + 0.08f * h}, {0.26f * w, horizon + 0.03f * h}};
	const Rgba buoy_colour[2] = {{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.3f, 1}};
	const char *labels[2] = {"Buoy 2  0.8 nm", "Buoy 3\n1.6 nm  273°"};
	for (int k = 0; k < 2; k++) {
		const Vec2 b = buoys[k];
		const float r = 10 * s;
		dl.lines.push_back({{{b.x - r, b.y}, {b.x, b.y - r}, {b.x + r, b.y}, {b.x, b.y + r}}, true, 2.5f * s, buoy_colour[k]});
		dl.lines.push_back({{{b.x, b.y - r}, {b.x, b.y - 4 * r}}, false, 1 * s, buoy_colour[k]});
		dl.texts.push_back({labels[k], {b.x, b.y - 4 * r - 2}, Anchor::kBottomCentre, text_px(16), Rgba{1, 1, 1, 1},
				    Rgba{0, 0, 0, 0.55f}, 3 * s, false});
	}
	const float x0 = 0.62f * w - 4, y0 = horizon - 0.06f * h - 4, x1 = 0.70f * w + 4, y1 = horizon + 6;
	dl.lines.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true, 2 * s, Rgba{1, 0.85f, 0.2f, 1}});
	dl.texts.push_back({"MV NORTHERN STAR  CPA 0.4 nm", {x1, y1 + 4 * s}, Anchor::kTopRight, text_px(15),
			    Rgba{1, 0.85f, 0.2f, 1}, Rgba{0, 0, 0, 0.55f}, 3 * s, true});
	dl.texts.push_back({"HDG 273.4°  SOG 11.2 kn  GNSS RTK", {float(w) - 8 * s, float(h) - 8 * s}, Anchor::kBottomRight,
			    text_px(14), Rgba{1, 1, 1, 1}, Rgba{0, 0, 0, 0.6f}, 4 * s, false});
	dl.texts.push_back({"ZOOM x3", {0.02f * w + 6 * s, 0.62f * h + 4 * s}, Anchor::kTopLeft, text_px(13),
			    Rgba{1, 0.85f, 0.2f, 1}, Rgba{0, 0, 0, 0}, 0, true});
	return dl;
}

} // namespace bb::render::test
