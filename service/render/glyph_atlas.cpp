// SPDX-License-Identifier: MIT
#include "glyph_atlas.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace bb::render {

GlyphAtlas::GlyphAtlas(int size_px) : size_(size_px), pixels_(size_t(size_px) * size_px, 0) {}

bool GlyphAtlas::add(const uint8_t *bitmap, int pitch, int w, int h, int *x, int *y)
{
	if (w > size_ - kGap || h > size_ - kGap)
		return false;
	// The lowest shelf that is tall enough but not much taller (keeps small
	// glyphs off the tall shelves), else a new shelf.
	Shelf *best = nullptr;
	for (Shelf &s : shelves_)
		if (s.h >= h && s.h <= h + h / 4 + 2 && s.x + w + kGap <= size_ && (!best || s.h < best->h))
			best = &s;
	if (!best) {
		if (next_y_ + h + kGap > size_)
			return false;
		shelves_.push_back({next_y_, h, kGap});
		next_y_ += h + kGap;
		best = &shelves_.back();
	}
	*x = best->x;
	*y = best->y;
	best->x += w + kGap;
	for (int r = 0; r < h; r++)
		std::memcpy(&pixels_[size_t(*y + r) * size_ + *x], bitmap + std::ptrdiff_t(r) * pitch, size_t(w));
	if (h > 0) {
		if (dirty_y0_ == dirty_y1_) {
			dirty_y0_ = *y;
			dirty_y1_ = *y + h;
		} else {
			dirty_y0_ = std::min(dirty_y0_, *y);
			dirty_y1_ = std::max(dirty_y1_, *y + h);
		}
	}
	return true;
}

void GlyphAtlas::clear()
{
	std::fill(pixels_.begin(), pixels_.end(), 0);
	shelves_.clear();
	next_y_ = kGap;
	generation_++;
	dirty_y0_ = 0;
	dirty_y1_ = size_;
}

void GlyphAtlas::takeDirtyRows(int *y0, int *y1)
{
	*y0 = dirty_y0_;
	*y1 = dirty_y1_;
	dirty_y0_ = dirty_y1_ = 0;
}

} // namespace bb::render
