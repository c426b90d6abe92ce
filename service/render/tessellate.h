// SPDX-License-Identifier: MIT
// Polylines and polygons to triangles on the CPU, private to
// bb_overlay_render. Output is a triangle list of positions in output
// pixels. Coverage comes from MSAA, and overlap is harmless: the renderer
// draws each polyline through the stencil so that every sample is blended
// once, even where round joins and segment quads overlap.
#pragma once

#include "bb/overlay/draw_list.h"

#include <vector>

namespace bb::render {

// A polyline of the given width: one quad per segment (butt ends) plus a
// disc at each joint (round joins; at every point when closed). Repeated
// points are skipped; fewer than two distinct points give nothing.
void tessellatePolyline(const std::vector<overlay::Vec2> &points, bool closed, float width_px,
			std::vector<overlay::Vec2> *triangles);

// A triangle fan from the first point, for the stencil "invert" fill that
// handles any simple polygon, convex or not (even-odd rule).
void tessellateFan(const std::vector<overlay::Vec2> &points, std::vector<overlay::Vec2> *triangles);

// Two triangles for an axis-aligned rectangle.
void tessellateRect(float x0, float y0, float x1, float y1, std::vector<overlay::Vec2> *triangles);

} // namespace bb::render
