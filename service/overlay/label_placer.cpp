// SPDX-License-Identifier: MIT
#include <bb/overlay/label_placer.h>

namespace bb::overlay {

namespace {

// Slots around the box: right-above, left-above, right-below, left-below,
// right, left, above, below; then the same further out (with a leader).
constexpr int kSlots = 16;

Vec2 slotCorner(int slot, const Box &b, float w, float h)
{
	const float gap = slot < 8 ? 4.0f : 28.0f;
	const float cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
	switch (slot % 8) {
	case 0:
		return {b.x1 + gap, b.y0 - h - gap};
	case 1:
		return {b.x0 - w - gap, b.y0 - h - gap};
	case 2:
		return {b.x1 + gap, b.y1 + gap};
	case 3:
		return {b.x0 - w - gap, b.y1 + gap};
	case 4:
		return {b.x1 + gap, cy - 0.5f * h};
	case 5:
		return {b.x0 - w - gap, cy - 0.5f * h};
	case 6:
		return {cx - 0.5f * w, b.y0 - h - gap};
	default:
		return {cx - 0.5f * w, b.y1 + gap};
	}
}

} // namespace

void LabelPlacer::begin(float width_px, float height_px, const std::vector<Box> &reserved)
{
	w_ = width_px;
	h_ = height_px;
	taken_ = reserved;
	last_slot_.swap(slot_now_);
	slot_now_.clear();
}

void LabelPlacer::occupy(const Box &b)
{
	taken_.push_back(b);
}

bool LabelPlacer::place(uint32_t id, const Box &around, float w, float h, Vec2 *top_left, bool *leader)
{
	auto fits = [&](int slot, Box *out) {
		const Vec2 c = slotCorner(slot, around, w, h);
		const Box b{c.x, c.y, c.x + w, c.y + h};
		if (b.x0 < 0 || b.y0 < 0 || b.x1 > w_ || b.y1 > h_)
			return false;
		for (const Box &t : taken_)
			if (b.overlaps(t))
				return false;
		*out = b;
		return true;
	};
	Box b;
	int chosen = -1;
	// Hysteresis: the slot of the last frame wins while it is free.
	const auto last = last_slot_.find(id);
	if (last != last_slot_.end() && fits(last->second, &b))
		chosen = last->second;
	for (int s = 0; chosen < 0 && s < kSlots; s++)
		if (fits(s, &b))
			chosen = s;
	if (chosen < 0)
		return false;
	taken_.push_back(b);
	slot_now_[id] = chosen;
	*top_left = {b.x0, b.y0};
	*leader = chosen >= 8;
	return true;
}

} // namespace bb::overlay
