// SPDX-License-Identifier: MIT
// Greedy label placement without overlaps, steady from frame to frame: each
// label tries the slot it had in the last frame first, then the slots
// around its anchor in a fixed order, then slots further out with a leader
// line. A label that fits nowhere is hidden (and counted) rather than drawn
// over another.
#pragma once

#include <bb/overlay/draw_list.h>

#include <cstdint>
#include <map>
#include <vector>

namespace bb::overlay {

struct Box {
	float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
	bool overlaps(const Box &o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

class LabelPlacer
{
public:
	// Start a frame in an image of this size; `reserved` are screen areas
	// labels must keep off (the heading tape, the panel, the banner).
	void begin(float width_px, float height_px, const std::vector<Box> &reserved);
	// Mark an area as taken (a target's box) without placing a label.
	void occupy(const Box &b);
	// Place a label of size w x h for object `id` around the box `around`.
	// Returns true and the label's top-left corner; *leader tells whether a
	// leader line should join it to the box.
	bool place(uint32_t id, const Box &around, float w, float h, Vec2 *top_left, bool *leader);

private:
	float w_ = 0, h_ = 0;
	std::vector<Box> taken_;
	std::map<uint32_t, int> last_slot_, slot_now_;
};

} // namespace bb::overlay
