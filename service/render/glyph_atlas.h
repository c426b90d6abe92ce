// SPDX-License-Identifier: MIT
// An 8-bit coverage atlas packed in shelves (rows of glyphs of similar
// height), private to bb_render_text. Glyphs are few (a label font at two or
// three sizes) and never evicted one by one: when the atlas is full, the
// owner clears it and starts a new generation.
#pragma once

#include <cstdint>
#include <vector>

namespace bb::render {

class GlyphAtlas {
public:
	explicit GlyphAtlas(int size_px);

	// Copies a w x h bitmap (pitch bytes per row, row 0 first) in and
	// returns its top-left corner; false when it does not fit.
	bool add(const uint8_t *bitmap, int pitch, int w, int h, int *x, int *y);
	void clear();

	int size() const { return size_; }
	const uint8_t *pixels() const { return pixels_.data(); }
	uint64_t generation() const { return generation_; }
	void takeDirtyRows(int *y0, int *y1);

private:
	struct Shelf {
		int y, h, x; // top, height, first free column
	};
	// One empty pixel between glyphs so a filtering sampler never reads a
	// neighbour (the renderer samples nearest, but a display may scale).
	static constexpr int kGap = 1;
	int size_;
	std::vector<uint8_t> pixels_;
	std::vector<Shelf> shelves_;
	int next_y_ = kGap;
	uint64_t generation_ = 1;
	int dirty_y0_ = 0, dirty_y1_ = 0;
};

} // namespace bb::render
