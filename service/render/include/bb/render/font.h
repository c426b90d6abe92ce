// SPDX-License-Identifier: MIT
// Text for the AR overlay: FreeType glyphs, laid out on whole pixels, and
// the 8-bit coverage atlas the GL renderer samples. No GL here, so the
// overlay composer can link bb_render_text to measure labels for placement
// and get exactly the box that OverlayRenderer fills: both go through
// layout() below, on the same font files.
//
// Metrics: size_px is the nominal size (the em square, in output pixels),
// quantised to 1/4 px. Glyphs are hinted (FreeType light hinting) and every
// pen position is a whole pixel, so the glyph bitmaps land on the pixel grid
// and text stays crisp; advances are rounded to whole pixels the same way in
// measure() and in the renderer. The box of a text is
//   width  = the widest line (advances, widened by any ink that sticks out)
//   height = ascent + descent + (lines - 1) * line_height
// with ascent/descent/line height from the face's hinted metrics, rounded up
// to whole pixels. "\n" starts a line; other control characters are ignored;
// malformed UTF-8 decodes to U+FFFD; a character the font lacks draws the
// font's .notdef box.
//
// Errors: 0 / -errno (-ENOENT: a font file is missing, -EINVAL: FreeType
// cannot read it, -ENOSPC: the atlas cannot hold one text).
// Thread-safety: every method may be called from any thread (one internal
// mutex); the atlas accessors are meant for the renderer's own Font.
#pragma once

#include "bb/overlay/draw_list.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bb::render {

constexpr const char *kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char *kDefaultBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct TextSize {
	float width_px = 0;       // widest line
	float height_px = 0;      // ascent + descent + (lines - 1) * line_height
	float ascent_px = 0;      // top of the box to the first baseline
	float descent_px = 0;     // last baseline to the bottom of the box
	float line_height_px = 0; // baseline to baseline
	int lines = 0;            // 0 for an empty string; "a\n" has 2
};

// A rectangle in output pixels in draw_list.h's convention (pixel centres
// on integers), so pixel i spans i - 0.5 .. i + 0.5.
struct Box {
	float left = 0, top = 0, right = 0, bottom = 0;
	float width() const { return right - left; }
	float height() const { return bottom - top; }
};

enum class TextAlign { kLeft, kCentre, kRight };

// One glyph bitmap: where it goes relative to the text box's top-left
// corner (whole pixels, y down) and where it is in the atlas.
struct GlyphQuad {
	int x = 0, y = 0, w = 0, h = 0;
	int atlas_x = 0, atlas_y = 0;
};

class Font {
public:
	Font();
	~Font();
	Font(const Font &) = delete;
	Font &operator=(const Font &) = delete;

	// Loads the regular and the bold face (the Debian package
	// fonts-dejavu-core provides the defaults). On failure error, when not
	// null, says which file and why. Errors: -ENOENT (a file is missing),
	// -EINVAL (not a font FreeType can read), -ENOMEM.
	int load(const std::string &regular_path = kDefaultFontPath, const std::string &bold_path = kDefaultBoldFontPath,
		 std::string *error = nullptr);
	bool loaded() const;

	// The size of the text's box (see the top of this file). All zero when
	// nothing is loaded or utf8 is empty, or size_px <= 0.
	TextSize measure(const std::string &utf8, float size_px, bool bold) const;

	// Where a box of the given size goes when its anchor point is at pos:
	// top-left, centre or bottom-right of the box on pos, then snapped to
	// the pixel grid (moved by at most half a pixel) so glyphs stay crisp.
	static Box place(const TextSize &size, overlay::Vec2 pos, overlay::Anchor anchor);
	// measure() + place() for a DrawList text: the box without padding.
	Box box(const overlay::Text &text) const;
	// box() grown by padding_px (rounded to whole pixels): what a background
	// fills.
	Box paddedBox(const overlay::Text &text) const;

	// The glyphs of a text, rasterised into the atlas when new, positioned
	// relative to the box's top-left corner; lines aligned by align inside
	// the box. *size (when not null) is what measure() returns. Errors:
	// -EINVAL (no font loaded), -ENOSPC (the text alone overflows the atlas).
	// When the atlas fills, it is cleared and atlasGeneration() changes:
	// quads from an earlier generation are then stale.
	int layout(const std::string &utf8, float size_px, bool bold, TextAlign align, std::vector<GlyphQuad> *quads,
		   TextSize *size);

	// The coverage atlas: atlasSize() x atlasSize() bytes, row 0 first.
	static constexpr int kAtlasSize = 1024;
	static int atlasSize() { return kAtlasSize; }
	const uint8_t *atlasPixels() const;
	uint64_t atlasGeneration() const;
	// Rows [*y0, *y1) changed since the last call (y0 == y1: none); clears
	// the record. For the renderer's texture upload.
	void takeAtlasDirtyRows(int *y0, int *y1);

private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

// Decodes one UTF-8 code point at s[*i] and advances *i (by at least 1).
// Malformed or overlong sequences, surrogates and values above U+10FFFF
// give U+FFFD and skip one byte.
uint32_t decodeUtf8(const std::string &s, size_t *i);

} // namespace bb::render
