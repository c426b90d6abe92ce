// SPDX-License-Identifier: MIT
// bb_render_text without GL: loading, UTF-8, measure(), place() and the
// glyph layout the renderer draws.
#include "bb/render/font.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

using namespace bb::render;
using bb::overlay::Anchor;

namespace {

class FontTest : public ::testing::Test {
protected:
	void SetUp() override
	{
		std::string error;
		ASSERT_EQ(font.load(kDefaultFontPath, kDefaultBoldFontPath, &error), 0)
			<< error << " (apt install fonts-dejavu-core)";
	}
	Font font;
};

} // namespace

TEST(Font, MissingFileIsEnoentWithThePath)
{
	// GIVEN a path that does not exist WHEN loading THEN -ENOENT names it
	Font f;
	std::string error;
	EXPECT_EQ(f.load("/nonexistent/NoSuchFont.ttf", kDefaultBoldFontPath, &error), -ENOENT);
	EXPECT_NE(error.find("/nonexistent/NoSuchFont.ttf"), std::string::npos) << error;
	EXPECT_FALSE(f.loaded());
	EXPECT_EQ(f.measure("abc", 18, false).width_px, 0);
	std::vector<GlyphQuad> quads;
	EXPECT_EQ(f.layout("abc", 18, false, TextAlign::kLeft, &quads, nullptr), -EINVAL);
	// A file that is not a font is -EINVAL.
	EXPECT_EQ(f.load(BB_SOURCE_DIR "/CMakeLists.txt", kDefaultBoldFontPath, &error), -EINVAL);
}

TEST(Font, Utf8Decoding)
{
	const std::string s = "a\xc2\xb0\xe2\x82\xac\xf0\x9f\x9a\xa2"; // a ° € 🚢
	size_t i = 0;
	EXPECT_EQ(decodeUtf8(s, &i), 0x61u);
	EXPECT_EQ(decodeUtf8(s, &i), 0xb0u);
	EXPECT_EQ(decodeUtf8(s, &i), 0x20acu);
	EXPECT_EQ(decodeUtf8(s, &i), 0x1f6a2u);
	EXPECT_EQ(i, s.size());
	// Truncated, overlong, stray continuation and surrogate: U+FFFD, one
	// byte at a time, never past the end.
	for (const std::string &bad : {std::string("\xc2"), std::string("\xc0\xaf"), std::string("\x80"),
				      std::string("\xed\xa0\x80")}) {
		size_t k = 0;
		EXPECT_EQ(decodeUtf8(bad, &k), 0xfffdu);
		EXPECT_EQ(k, 1u);
	}
}

TEST_F(FontTest, WidthGrowsWithText)
{
	const TextSize a = font.measure("Buoy", 18, false);
	const TextSize b = font.measure("Buoy 2", 18, false);
	const TextSize c = font.measure("Buoy 2  0.8 nm", 18, false);
	EXPECT_GT(a.width_px, 20);
	EXPECT_GT(b.width_px, a.width_px);
	EXPECT_GT(c.width_px, b.width_px);
	EXPECT_EQ(a.lines, 1);
	// Whole pixels everywhere (crisp text, exact boxes).
	EXPECT_EQ(c.width_px, std::floor(c.width_px));
	EXPECT_EQ(c.height_px, std::floor(c.height_px));
	// Bigger and bolder is wider.
	EXPECT_GT(font.measure("Buoy", 36, false).width_px, 1.8f * a.width_px);
	EXPECT_GT(font.measure("Buoy", 18, true).width_px, a.width_px);
	// DejaVu Sans: ascent + descent = 1.164 em.
	EXPECT_NEAR(a.height_px, 1.164f * 18, 1.5f);
	EXPECT_EQ(a.height_px, a.ascent_px + a.descent_px);
	EXPECT_EQ(font.measure("", 18, false).lines, 0);
	EXPECT_EQ(font.measure("", 18, false).width_px, 0);
}

TEST_F(FontTest, MultiLineHeight)
{
	const TextSize one = font.measure("Buoy 3", 16, false);
	const TextSize two = font.measure("Buoy 3\n1.6 nm", 16, false);
	const TextSize three = font.measure("a\nb\n", 16, false);
	EXPECT_EQ(two.lines, 2);
	EXPECT_EQ(three.lines, 3);
	EXPECT_EQ(two.height_px, one.height_px + one.line_height_px);
	EXPECT_EQ(three.height_px, one.height_px + 2 * one.line_height_px);
	// The widest line sets the width.
	EXPECT_EQ(font.measure("ab\nabcdef", 16, false).width_px, font.measure("abcdef", 16, false).width_px);
}

TEST_F(FontTest, DegreeSignDecodesToItsGlyph)
{
	// GIVEN "273°" WHEN measured THEN the ° adds its own (narrow) advance,
	// not the .notdef box and not the two bytes' worth of Latin-1 glyphs
	const float base = font.measure("273", 18, false).width_px;
	const float deg = font.measure("273\xc2\xb0", 18, false).width_px;
	const float latin1 = font.measure("273\xc3\x82\xc2\xb0", 18, false).width_px; // "273Â°"
	EXPECT_GT(deg, base + 3);
	EXPECT_LT(deg, base + 12);
	EXPECT_GT(latin1, deg + 5);
	std::vector<GlyphQuad> quads;
	ASSERT_EQ(font.layout("\xc2\xb0", 18, false, TextAlign::kLeft, &quads, nullptr), 0);
	ASSERT_EQ(quads.size(), 1u);
	// The ring sits high, well above the baseline.
	EXPECT_LT(quads[0].y + quads[0].h, int(font.measure("\xc2\xb0", 18, false).ascent_px) - 4);
}

TEST_F(FontTest, LayoutInkStaysInsideTheMeasuredBox)
{
	for (const char *text : {"Buoy 2  0.8 nm", "jgpqy|()[]", "W\nlong second line\nAV", "HDG 273.4\xc2\xb0"})
		for (bool bold : {false, true})
			for (TextAlign align : {TextAlign::kLeft, TextAlign::kCentre, TextAlign::kRight}) {
				std::vector<GlyphQuad> quads;
				TextSize size;
				ASSERT_EQ(font.layout(text, 17.5f, bold, align, &quads, &size), 0);
				const TextSize m = font.measure(text, 17.5f, bold);
				EXPECT_EQ(size.width_px, m.width_px);
				EXPECT_EQ(size.height_px, m.height_px);
				ASSERT_FALSE(quads.empty());
				int right = 0;
				for (const GlyphQuad &q : quads) {
					EXPECT_GE(q.x, 0) << text;
					EXPECT_GE(q.y, 0) << text;
					EXPECT_LE(q.x + q.w, int(m.width_px)) << text;
					EXPECT_LE(q.y + q.h, int(m.height_px)) << text;
					right = std::max(right, q.x + q.w);
				}
				// Left-aligned text touches neither side by more than the
				// advance slack; right-aligned ends at the box's right.
				if (align == TextAlign::kRight) {
					EXPECT_GE(right, int(m.width_px) - 3) << text;
				}
			}
}

TEST_F(FontTest, AtlasHoldsTheGlyphBitmaps)
{
	std::vector<GlyphQuad> quads;
	ASSERT_EQ(font.layout("H", 24, false, TextAlign::kLeft, &quads, nullptr), 0);
	ASSERT_EQ(quads.size(), 1u);
	const GlyphQuad &q = quads[0];
	// The H's left stem: a column of fully covered pixels.
	const uint8_t *a = font.atlasPixels();
	const int s = Font::atlasSize();
	int full = 0;
	for (int y = 0; y < q.h; y++)
		for (int x = 0; x < q.w; x++)
			full += a[size_t(q.atlas_y + y) * s + q.atlas_x + x] == 255;
	EXPECT_GT(full, 2 * q.h) << "hinted stems should be solid";
	int y0 = 0, y1 = 0;
	font.takeAtlasDirtyRows(&y0, &y1);
	EXPECT_LT(y0, y1);
	font.takeAtlasDirtyRows(&y0, &y1);
	EXPECT_EQ(y0, y1);
}

TEST_F(FontTest, PlaceAnchorsTheBox)
{
	const TextSize size = font.measure("Label", 18, false);
	const struct {
		Anchor anchor;
		float fx, fy;
	} cases[] = {{Anchor::kTopLeft, 0, 0},       {Anchor::kTopCentre, 0.5f, 0},    {Anchor::kTopRight, 1, 0},
		     {Anchor::kCentreLeft, 0, 0.5f}, {Anchor::kCentre, 0.5f, 0.5f},    {Anchor::kCentreRight, 1, 0.5f},
		     {Anchor::kBottomLeft, 0, 1},    {Anchor::kBottomCentre, 0.5f, 1}, {Anchor::kBottomRight, 1, 1}};
	for (const auto &c : cases) {
		const bb::overlay::Vec2 pos{300.3f, 200.8f};
		const Box b = Font::place(size, pos, c.anchor);
		EXPECT_NEAR(b.left + c.fx * b.width(), pos.x, 0.5f);
		EXPECT_NEAR(b.top + c.fy * b.height(), pos.y, 0.5f);
		EXPECT_EQ(b.width(), size.width_px);
		EXPECT_EQ(b.height(), size.height_px);
		// Edges on the pixel grid: n - 0.5.
		EXPECT_EQ(b.left + 0.5f, std::round(b.left + 0.5f));
		EXPECT_EQ(b.top + 0.5f, std::round(b.top + 0.5f));
	}
	bb::overlay::Text t;
	t.utf8 = "Label";
	t.pos = {10, 10};
	t.padding_px = 3;
	const Box plain = font.box(t), padded = font.paddedBox(t);
	EXPECT_EQ(padded.left, plain.left - 3);
	EXPECT_EQ(padded.bottom, plain.bottom + 3);
}
