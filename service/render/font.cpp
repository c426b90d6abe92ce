// SPDX-License-Identifier: MIT
#include "bb/render/font.h"

#include "glyph_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_SIZES_H

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstddef>
#include <cmath>
#include <map>
#include <mutex>
#include <sys/stat.h>
#include <unordered_map>

namespace bb::render {

namespace {

// Light hinting: vertical-only snapping (FreeType's v40 interpreter does
// little else anyway), which keeps DejaVu's shapes while putting stems and
// x-height on the pixel grid. The same flags for measuring and drawing.
constexpr FT_Int32 kLoadFlags = FT_LOAD_TARGET_LIGHT | FT_LOAD_RENDER;

// Sizes are quantised so that a composer animating a label's size cannot
// fill the atlas with near-identical glyphs.
int quantiseSize(float size_px) { return int(std::lround(double(size_px) * 4.0)); }

struct SizeMetrics {
	FT_Size size = nullptr;
	int ascent = 0, descent = 0, line_height = 0;
};

struct Glyph {
	int advance = 0;             // whole pixels
	int left = 0, top = 0;       // bitmap origin relative to the pen (y up)
	int w = 0, h = 0;            // bitmap size
	std::vector<uint8_t> bitmap; // kept so a cleared atlas can be refilled
	int atlas_x = 0, atlas_y = 0;
	uint64_t generation = 0;     // atlas generation the position is valid for
};

struct Line {
	size_t begin, end; // byte range in the string
	int left, right;   // ink/advance extent, pen starts at 0
};

} // namespace

struct Font::Impl {
	std::mutex mutex;
	FT_Library library = nullptr;
	FT_Face faces[2] = {nullptr, nullptr}; // regular, bold
	std::map<int, SizeMetrics> sizes[2];   // by quantised size
	std::unordered_map<uint64_t, Glyph> glyphs;
	GlyphAtlas atlas{kAtlasSize};

	~Impl() { unload(); }
	void unload()
	{
		glyphs.clear();
		for (auto &m : sizes)
			m.clear(); // FT_Done_Face frees its sizes
		for (FT_Face &f : faces) {
			if (f)
				FT_Done_Face(f);
			f = nullptr;
		}
		if (library)
			FT_Done_FreeType(library);
		library = nullptr;
	}
	const SizeMetrics *sizeFor(bool bold, int size_q);
	Glyph *glyphFor(bool bold, int size_q, uint32_t cp);
	int lines(const std::string &utf8, bool bold, int size_q, std::vector<Line> *out, TextSize *size);
};

const SizeMetrics *Font::Impl::sizeFor(bool bold, int size_q)
{
	FT_Face face = faces[bold ? 1 : 0];
	auto it = sizes[bold].find(size_q);
	if (it != sizes[bold].end()) {
		FT_Activate_Size(it->second.size);
		return &it->second;
	}
	// One FT_Size per size: switching sizes on one FT_Size would rerun the
	// TrueType prep program every time labels of two sizes alternate.
	SizeMetrics m;
	if (FT_New_Size(face, &m.size) != 0)
		return nullptr;
	FT_Activate_Size(m.size);
	if (FT_Set_Char_Size(face, 0, FT_F26Dot6(size_q) * 16, 72, 72) != 0) {
		FT_Done_Size(m.size);
		return nullptr;
	}
	const FT_Size_Metrics &sm = m.size->metrics;
	m.ascent = int((sm.ascender + 63) >> 6);
	m.descent = int((-sm.descender + 63) >> 6);
	m.line_height = std::max(int((sm.height + 32) >> 6), m.ascent + m.descent);
	return &(sizes[bold][size_q] = m);
}

Glyph *Font::Impl::glyphFor(bool bold, int size_q, uint32_t cp)
{
	const uint64_t key = (uint64_t(bold) << 63) | (uint64_t(uint32_t(size_q)) << 32) | cp;
	auto it = glyphs.find(key);
	if (it != glyphs.end())
		return &it->second;
	if (!sizeFor(bold, size_q))
		return nullptr;
	FT_Face face = faces[bold ? 1 : 0];
	// Index 0 is .notdef: a visible box for a character the font lacks.
	if (FT_Load_Glyph(face, FT_Get_Char_Index(face, cp), kLoadFlags) != 0)
		return nullptr;
	const FT_GlyphSlot slot = face->glyph;
	Glyph g;
	g.advance = int((slot->advance.x + 32) >> 6);
	g.left = slot->bitmap_left;
	g.top = slot->bitmap_top;
	g.w = int(slot->bitmap.width);
	g.h = int(slot->bitmap.rows);
	if (slot->bitmap.pixel_mode != FT_PIXEL_MODE_GRAY)
		g.w = g.h = 0; // not an outline font; draw nothing rather than garbage
	g.bitmap.resize(size_t(g.w) * g.h);
	for (int r = 0; r < g.h; r++)
		std::copy_n(slot->bitmap.buffer + std::ptrdiff_t(r) * slot->bitmap.pitch, g.w, &g.bitmap[size_t(r) * g.w]);
	return &(glyphs[key] = std::move(g));
}

// Splits into lines and measures each with the same pen arithmetic that
// layout() uses to place glyphs.
int Font::Impl::lines(const std::string &utf8, bool bold, int size_q, std::vector<Line> *out, TextSize *size)
{
	*size = TextSize{};
	out->clear();
	const SizeMetrics *sm = faces[0] && faces[1] && size_q > 0 ? sizeFor(bold, size_q) : nullptr;
	if (!sm)
		return -EINVAL;
	if (utf8.empty())
		return 0;
	size_t begin = 0;
	int width = 0;
	for (;;) {
		size_t end = utf8.find('\n', begin);
		if (end == std::string::npos)
			end = utf8.size();
		Line line{begin, end, 0, 0};
		int pen = 0;
		for (size_t i = begin; i < end;) {
			const uint32_t cp = decodeUtf8(utf8, &i);
			if (cp < 0x20 || cp == 0x7f)
				continue;
			const Glyph *g = glyphFor(bold, size_q, cp);
			if (!g)
				continue;
			if (g->w > 0) {
				line.left = std::min(line.left, pen + g->left);
				line.right = std::max(line.right, pen + g->left + g->w);
			}
			pen += g->advance;
		}
		line.right = std::max(line.right, pen);
		width = std::max(width, line.right - line.left);
		out->push_back(line);
		if (end == utf8.size())
			break;
		begin = end + 1;
	}
	const SizeMetrics *m = sizeFor(bold, size_q);
	size->lines = int(out->size());
	size->width_px = float(width);
	size->ascent_px = float(m->ascent);
	size->descent_px = float(m->descent);
	size->line_height_px = float(m->line_height);
	size->height_px = float(m->ascent + m->descent + (size->lines - 1) * m->line_height);
	return 0;
}

Font::Font() : impl_(std::make_unique<Impl>()) {}
Font::~Font() = default;

int Font::load(const std::string &regular_path, const std::string &bold_path, std::string *error)
{
	std::lock_guard<std::mutex> lock(impl_->mutex);
	impl_->unload();
	impl_->atlas.clear();
	const std::string *paths[2] = {&regular_path, &bold_path};
	for (const std::string *p : paths) {
		struct stat st;
		if (stat(p->c_str(), &st) != 0) {
			const int ret = -errno;
			if (error)
				*error = "font " + *p + " not found (install fonts-dejavu-core)";
			return ret == -ENOENT || ret == -ENOTDIR ? -ENOENT : ret;
		}
	}
	if (FT_Init_FreeType(&impl_->library) != 0) {
		impl_->library = nullptr;
		if (error)
			*error = "FreeType initialisation failed";
		return -ENOMEM;
	}
	for (int k = 0; k < 2; k++) {
		if (FT_New_Face(impl_->library, paths[k]->c_str(), 0, &impl_->faces[k]) != 0 ||
		    !FT_IS_SCALABLE(impl_->faces[k])) {
			if (error)
				*error = "font " + *paths[k] + ": not a scalable font FreeType can read";
			impl_->unload();
			return -EINVAL;
		}
	}
	return 0;
}

bool Font::loaded() const
{
	std::lock_guard<std::mutex> lock(impl_->mutex);
	return impl_->faces[0] && impl_->faces[1];
}

TextSize Font::measure(const std::string &utf8, float size_px, bool bold) const
{
	std::lock_guard<std::mutex> lock(impl_->mutex);
	std::vector<Line> lines;
	TextSize size;
	impl_->lines(utf8, bold, quantiseSize(size_px), &lines, &size);
	return size;
}

Box Font::place(const TextSize &size, overlay::Vec2 pos, overlay::Anchor anchor)
{
	using overlay::Anchor;
	float fx = 0, fy = 0;
	switch (anchor) {
	case Anchor::kTopLeft: break;
	case Anchor::kTopCentre: fx = 0.5f; break;
	case Anchor::kTopRight: fx = 1; break;
	case Anchor::kCentreLeft: fy = 0.5f; break;
	case Anchor::kCentre: fx = fy = 0.5f; break;
	case Anchor::kCentreRight: fx = 1, fy = 0.5f; break;
	case Anchor::kBottomLeft: fy = 1; break;
	case Anchor::kBottomCentre: fx = 0.5f, fy = 1; break;
	case Anchor::kBottomRight: fx = fy = 1; break;
	}
	// Pixel i spans i - 0.5 .. i + 0.5, so a grid-aligned edge is at n - 0.5.
	const float x = pos.x - fx * size.width_px, y = pos.y - fy * size.height_px;
	Box b;
	b.left = std::floor(x + 1.0f) - 0.5f;
	b.top = std::floor(y + 1.0f) - 0.5f;
	b.right = b.left + size.width_px;
	b.bottom = b.top + size.height_px;
	return b;
}

Box Font::box(const overlay::Text &text) const
{
	return place(measure(text.utf8, text.size_px, text.bold), text.pos, text.anchor);
}

Box Font::paddedBox(const overlay::Text &text) const
{
	Box b = box(text);
	const float pad = std::max(0.0f, std::round(text.padding_px));
	b.left -= pad;
	b.top -= pad;
	b.right += pad;
	b.bottom += pad;
	return b;
}

int Font::layout(const std::string &utf8, float size_px, bool bold, TextAlign align, std::vector<GlyphQuad> *quads,
		 TextSize *size)
{
	if (!quads)
		return -EINVAL;
	std::lock_guard<std::mutex> lock(impl_->mutex);
	const int size_q = quantiseSize(size_px);
	std::vector<Line> lines;
	TextSize ts;
	int ret = impl_->lines(utf8, bold, size_q, &lines, &ts);
	if (size)
		*size = ts;
	quads->clear();
	if (ret < 0)
		return ret;
	const SizeMetrics *m = impl_->sizeFor(bold, size_q);
	// Two passes at most: if the atlas fills up half way, it is cleared
	// and this text starts again in the new generation.
	for (int attempt = 0; attempt < 2; attempt++) {
		quads->clear();
		bool full = false;
		for (size_t k = 0; k < lines.size() && !full; k++) {
			const Line &line = lines[k];
			const int lw = line.right - line.left, w = int(ts.width_px);
			int x = -line.left;
			if (align == TextAlign::kCentre)
				x += (w - lw) / 2;
			else if (align == TextAlign::kRight)
				x += w - lw;
			const int baseline = m->ascent + int(k) * m->line_height;
			for (size_t i = line.begin; i < line.end;) {
				const uint32_t cp = decodeUtf8(utf8, &i);
				if (cp < 0x20 || cp == 0x7f)
					continue;
				// unordered_map keeps element addresses stable across
				// inserts, so g stays valid while later glyphs are added.
				Glyph *g = impl_->glyphFor(bold, size_q, cp);
				if (!g)
					continue;
				if (g->w > 0 && g->h > 0) {
					if (g->generation != impl_->atlas.generation()) {
						if (!impl_->atlas.add(g->bitmap.data(), g->w, g->w, g->h, &g->atlas_x,
								      &g->atlas_y)) {
							full = true;
							break;
						}
						g->generation = impl_->atlas.generation();
					}
					quads->push_back({x + g->left, baseline - g->top, g->w, g->h, g->atlas_x, g->atlas_y});
				}
				x += g->advance;
			}
		}
		if (!full)
			return 0;
		impl_->atlas.clear();
	}
	quads->clear();
	return -ENOSPC;
}

const uint8_t *Font::atlasPixels() const { return impl_->atlas.pixels(); }

uint64_t Font::atlasGeneration() const
{
	std::lock_guard<std::mutex> lock(impl_->mutex);
	return impl_->atlas.generation();
}

void Font::takeAtlasDirtyRows(int *y0, int *y1)
{
	std::lock_guard<std::mutex> lock(impl_->mutex);
	impl_->atlas.takeDirtyRows(y0, y1);
}

} // namespace bb::render
