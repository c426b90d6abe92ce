// SPDX-License-Identifier: MIT
#include "bb/render/overlay_renderer.h"

#include "bb/render/egl_offscreen.h"
#include "frame_texture.h"
#include "overlay_shaders.h"
#include "tessellate.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace bb::render {

using overlay::Rgba;
using overlay::Vec2;

namespace {

struct Vertex {
	float x, y, u, v;
	float r, g, b, a;
};

enum class Program { kColour, kTexture, kGlyph };

// How a draw uses the stencil (see the header: each sample blended once).
enum class Stencil {
	kOff,
	kFillMark,  // colour off, invert: odd coverage -> non-zero
	kFillPaint, // where non-zero: paint and reset to zero
	kOnce,      // where != ref: paint and set to ref (one polyline)
	kClear,     // no geometry: clear the stencil (ref ran out)
};

struct Draw {
	Program program;
	Stencil stencil;
	GLint first;
	GLsizei count;
	int ref = 0;
	bool linear = false; // texture sampler filter
};

overlay::Rgba clamped(const Rgba &c)
{
	return {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f),
		std::clamp(c.a, 0.0f, 1.0f)};
}

TextAlign alignFor(overlay::Anchor a)
{
	using overlay::Anchor;
	switch (a) {
	case Anchor::kTopCentre:
	case Anchor::kCentre:
	case Anchor::kBottomCentre: return TextAlign::kCentre;
	case Anchor::kTopRight:
	case Anchor::kCentreRight:
	case Anchor::kBottomRight: return TextAlign::kRight;
	default: return TextAlign::kLeft;
	}
}

} // namespace

struct OverlayRenderer::Impl {
	int w = 0, h = 0, samples = 0;
	Font font;
	FrameTexture frame;
	Rgba background{0, 0, 0, 1};
	std::string error;
	GLuint programs[3] = {};
	GLint size_uniforms[3] = {-1, -1, -1};
	GLuint vao = 0, vbo = 0, samplers[2] = {}; // nearest, linear
	GLuint atlas_tex = 0;
	uint64_t atlas_generation = 0;
	GLuint ms_fbo = 0, ms_colour = 0, stencil_rb = 0;
	GLuint out_fbo = 0, out_tex = 0;
	bool ready = false;

	std::vector<Vertex> vertices;
	std::vector<Draw> draws;
	std::vector<Vec2> scratch;
	std::vector<GlyphQuad> quads;

	void release();
	int createTargets();
	void addTriangles(const std::vector<Vec2> &tri, const Rgba &c, Program p, Stencil s, int ref = 0);
	void addQuad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const Rgba &c,
		     Program p, bool linear);
	void addInset(const overlay::Inset &in);
	int addTexts(const std::vector<overlay::Text> &texts);
	int uploadAtlas();
	void execute();
};

void OverlayRenderer::Impl::release()
{
	frame.release();
	for (GLuint &p : programs) {
		if (p)
			glDeleteProgram(p);
		p = 0;
	}
	if (vao)
		glDeleteVertexArrays(1, &vao);
	if (vbo)
		glDeleteBuffers(1, &vbo);
	if (samplers[0])
		glDeleteSamplers(2, samplers);
	GLuint textures[] = {atlas_tex, out_tex};
	for (GLuint t : textures)
		if (t)
			glDeleteTextures(1, &t);
	GLuint rbs[] = {ms_colour, stencil_rb};
	for (GLuint rb : rbs)
		if (rb)
			glDeleteRenderbuffers(1, &rb);
	GLuint fbos[] = {ms_fbo, out_fbo};
	for (GLuint f : fbos)
		if (f)
			glDeleteFramebuffers(1, &f);
	vao = vbo = samplers[0] = samplers[1] = atlas_tex = out_tex = 0;
	ms_colour = stencil_rb = ms_fbo = out_fbo = 0;
	ready = false;
}

// The single-sample output (a texture, so a display can also sample it)
// and, with MSAA, a multisampled colour buffer resolved into it. Both need
// a stencil; a packed depth-stencil is the one format every ES 3 GPU has.
int OverlayRenderer::Impl::createTargets()
{
	int ret = createTexture(GL_RGBA8, w, h, GL_LINEAR, &out_tex);
	if (ret < 0)
		return ret;
	ret = createRenderbuffer(GL_DEPTH24_STENCIL8, w, h, samples, &stencil_rb);
	if (ret < 0)
		return ret;
	if (samples > 0) {
		ret = createRenderbuffer(GL_RGBA8, w, h, samples, &ms_colour);
		if (ret < 0)
			return ret;
	}
	GLuint *fbos[2] = {&out_fbo, &ms_fbo};
	for (int k = 0; k < (samples > 0 ? 2 : 1); k++) {
		glGenFramebuffers(1, fbos[k]);
		glBindFramebuffer(GL_FRAMEBUFFER, *fbos[k]);
		if (k == 0)
			glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, out_tex, 0);
		else
			glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_colour);
		// The stencil goes where drawing happens: the MSAA buffer if any.
		if ((k == 1) == (samples > 0))
			glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
						  stencil_rb);
		const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
		glBindFramebuffer(GL_FRAMEBUFFER, 0);
		if (status != GL_FRAMEBUFFER_COMPLETE) {
			error = "overlay framebuffer incomplete";
			return -EIO;
		}
	}
	if (samples == 0)
		ms_fbo = 0;
	return checkGl(&error);
}

void OverlayRenderer::Impl::addTriangles(const std::vector<Vec2> &tri, const Rgba &c, Program p, Stencil s, int ref)
{
	if (tri.empty())
		return;
	const GLint first = GLint(vertices.size());
	for (const Vec2 &v : tri)
		vertices.push_back({v.x, v.y, 0, 0, c.r, c.g, c.b, c.a});
	draws.push_back({p, s, first, GLsizei(tri.size()), ref, false});
}

void OverlayRenderer::Impl::addQuad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
				    const Rgba &c, Program p, bool linear)
{
	const GLint first = GLint(vertices.size());
	const Vertex q[6] = {{x0, y0, u0, v0, c.r, c.g, c.b, c.a}, {x1, y0, u1, v0, c.r, c.g, c.b, c.a},
			     {x0, y1, u0, v1, c.r, c.g, c.b, c.a}, {x0, y1, u0, v1, c.r, c.g, c.b, c.a},
			     {x1, y0, u1, v0, c.r, c.g, c.b, c.a}, {x1, y1, u1, v1, c.r, c.g, c.b, c.a}};
	vertices.insert(vertices.end(), q, q + 6);
	// Consecutive quads of one kind share a draw call (the glyphs of a
	// frame are one draw).
	if (!draws.empty() && draws.back().program == p && draws.back().stencil == Stencil::kOff &&
	    draws.back().linear == linear && draws.back().first + draws.back().count == first)
		draws.back().count += 6;
	else
		draws.push_back({p, Stencil::kOff, first, 6, 0, linear});
}

// Rectangles are in draw_list.h's continuous coordinates: pixel i spans
// i - 0.5 .. i + 0.5, and texture coordinate 0..1 spans the whole image.
void OverlayRenderer::Impl::addInset(const overlay::Inset &in)
{
	if (!(in.dst_w > 0 && in.dst_h > 0))
		return;
	const float x0 = in.dst_x, y0 = in.dst_y, x1 = in.dst_x + in.dst_w, y1 = in.dst_y + in.dst_h;
	if (frame.texture() && in.src_w > 0 && in.src_h > 0) {
		const float u0 = (in.src_x + 0.5f) / float(w), u1 = (in.src_x + in.src_w + 0.5f) / float(w);
		const float v0 = (in.src_y + 0.5f) / float(h), v1 = (in.src_y + in.src_h + 0.5f) / float(h);
		addQuad(x0, y0, x1, y1, u0, v0, u1, v1, Rgba{1, 1, 1, 1}, Program::kTexture, true);
	}
	const Rgba c = clamped(in.border);
	const float b = in.border_px;
	if (!(b > 0) || c.a <= 0)
		return;
	// The border lies outside dst, so the zoomed content keeps its size;
	// four rectangles that do not overlap, so translucent borders are even.
	scratch.clear();
	tessellateRect(x0 - b, y0 - b, x1 + b, y0, &scratch);
	tessellateRect(x0 - b, y1, x1 + b, y1 + b, &scratch);
	tessellateRect(x0 - b, y0, x0, y1, &scratch);
	tessellateRect(x1, y0, x1 + b, y1, &scratch);
	addTriangles(scratch, c, Program::kColour, Stencil::kOff);
}

// Backgrounds and glyphs of all texts. Every glyph of the frame must come
// from one atlas generation: if the atlas was cleared half way, lay the
// texts out once more (the second time they start in an empty atlas).
int OverlayRenderer::Impl::addTexts(const std::vector<overlay::Text> &texts)
{
	const size_t v0 = vertices.size(), d0 = draws.size();
	const float s = float(Font::atlasSize());
	for (int attempt = 0; attempt < 2; attempt++) {
		vertices.resize(v0);
		draws.resize(d0);
		const uint64_t generation = font.atlasGeneration();
		int ret = 0;
		for (const overlay::Text &t : texts) {
			TextSize size;
			const int r = font.layout(t.utf8, t.size_px, t.bold, alignFor(t.anchor), &quads, &size);
			if (r < 0) {
				ret = r;
				continue;
			}
			if (size.lines == 0)
				continue;
			const Box box = Font::place(size, t.pos, t.anchor);
			const Rgba bg = clamped(t.background);
			if (bg.a > 0) {
				const float pad = std::max(0.0f, std::round(t.padding_px));
				addQuad(box.left - pad, box.top - pad, box.right + pad, box.bottom + pad, 0, 0, 0, 0, bg,
					Program::kColour, false);
			}
			const Rgba c = clamped(t.colour);
			for (const GlyphQuad &q : quads) {
				const float x = box.left + float(q.x), y = box.top + float(q.y);
				addQuad(x, y, x + float(q.w), y + float(q.h), float(q.atlas_x) / s, float(q.atlas_y) / s,
					float(q.atlas_x + q.w) / s, float(q.atlas_y + q.h) / s, c, Program::kGlyph, false);
			}
		}
		if (font.atlasGeneration() == generation)
			return ret;
	}
	vertices.resize(v0);
	draws.resize(d0);
	error = "the frame's text does not fit the glyph atlas";
	return -ENOSPC;
}

int OverlayRenderer::Impl::uploadAtlas()
{
	int y0 = 0, y1 = 0;
	font.takeAtlasDirtyRows(&y0, &y1);
	if (y0 == y1)
		return 0;
	const int s = Font::atlasSize();
	glBindTexture(GL_TEXTURE_2D, atlas_tex);
	glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
	glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
	glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, s, y1 - y0, GL_RED, GL_UNSIGNED_BYTE,
			font.atlasPixels() + size_t(y0) * s);
	glBindTexture(GL_TEXTURE_2D, 0);
	return checkGl(&error);
}

void OverlayRenderer::Impl::execute()
{
	glBindVertexArray(vao);
	glBindBuffer(GL_ARRAY_BUFFER, vbo);
	glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STREAM_DRAW);
	glActiveTexture(GL_TEXTURE0);
	glEnable(GL_BLEND);
	glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
	glStencilMask(0xff);
	Program current = Program(-1);
	for (const Draw &d : draws) {
		if (d.stencil == Stencil::kClear) {
			glDisable(GL_STENCIL_TEST);
			glClearStencil(0);
			glClear(GL_STENCIL_BUFFER_BIT);
			continue;
		}
		if (d.program != current) {
			current = d.program;
			glUseProgram(programs[int(current)]);
		}
		if (d.program == Program::kTexture) {
			glBindTexture(GL_TEXTURE_2D, frame.texture());
			glBindSampler(0, samplers[d.linear ? 1 : 0]);
		} else if (d.program == Program::kGlyph) {
			glBindTexture(GL_TEXTURE_2D, atlas_tex);
			glBindSampler(0, samplers[0]);
		}
		const bool colour = d.stencil != Stencil::kFillMark;
		glColorMask(colour, colour, colour, colour);
		switch (d.stencil) {
		case Stencil::kOff: glDisable(GL_STENCIL_TEST); break;
		case Stencil::kFillMark:
			glEnable(GL_STENCIL_TEST);
			glStencilFunc(GL_ALWAYS, 0, 0xff);
			glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
			break;
		case Stencil::kFillPaint:
			glEnable(GL_STENCIL_TEST);
			glStencilFunc(GL_NOTEQUAL, 0, 0xff);
			glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
			break;
		case Stencil::kOnce:
			glEnable(GL_STENCIL_TEST);
			glStencilFunc(GL_NOTEQUAL, d.ref, 0xff);
			glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
			break;
		case Stencil::kClear: break;
		}
		glDrawArrays(GL_TRIANGLES, d.first, d.count);
	}
	glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
	glDisable(GL_STENCIL_TEST);
	glDisable(GL_BLEND);
	glBindSampler(0, 0);
	glBindTexture(GL_TEXTURE_2D, 0);
	glUseProgram(0);
	glBindVertexArray(0);
}

OverlayRenderer::OverlayRenderer() : impl_(std::make_unique<Impl>()) {}

OverlayRenderer::~OverlayRenderer()
{
	// Without a current context the names belong to nobody we can reach;
	// deleting them then would hit another context's objects.
	if (impl_->ready || impl_->vao)
		impl_->release();
}

int OverlayRenderer::init(int width_px, int height_px, int msaa_samples, const std::string &font_path,
			  const std::string &bold_font_path)
{
	Impl &m = *impl_;
	m.release();
	m.error.clear();
	if (width_px <= 0 || height_px <= 0 || msaa_samples < 0 || width_px > 16384 || height_px > 16384)
		return -EINVAL;
	int ret = m.font.load(font_path, bold_font_path, &m.error);
	if (ret < 0)
		return ret;
	m.w = width_px;
	m.h = height_px;
	GLint max_samples = 0;
	glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
	m.samples = std::min(msaa_samples, int(max_samples));
	const char *fs[3] = {shaders::kColourFs, shaders::kTextureFs, shaders::kGlyphFs};
	for (int k = 0; k < 3; k++) {
		ret = buildProgram(shaders::kQuadVs, fs[k], &m.programs[k], &m.error);
		if (ret < 0)
			return ret;
		m.size_uniforms[k] = glGetUniformLocation(m.programs[k], "u_size");
		glUseProgram(m.programs[k]);
		glUniform2f(m.size_uniforms[k], float(m.w), float(m.h));
	}
	glUseProgram(0);
	if ((ret = m.frame.init(m.w, m.h, &m.error)) < 0 || (ret = m.createTargets()) < 0)
		return ret;
	ret = createTexture(GL_R8, Font::atlasSize(), Font::atlasSize(), GL_NEAREST, &m.atlas_tex);
	if (ret < 0)
		return ret;
	glGenSamplers(2, m.samplers);
	for (int k = 0; k < 2; k++) {
		const GLint f = k ? GL_LINEAR : GL_NEAREST;
		glSamplerParameteri(m.samplers[k], GL_TEXTURE_MIN_FILTER, f);
		glSamplerParameteri(m.samplers[k], GL_TEXTURE_MAG_FILTER, f);
		glSamplerParameteri(m.samplers[k], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
		glSamplerParameteri(m.samplers[k], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
	}
	glGenVertexArrays(1, &m.vao);
	glGenBuffers(1, &m.vbo);
	glBindVertexArray(m.vao);
	glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
	glEnableVertexAttribArray(0);
	glEnableVertexAttribArray(1);
	glEnableVertexAttribArray(2);
	glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void *>(0));
	glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void *>(2 * sizeof(float)));
	glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void *>(4 * sizeof(float)));
	glBindVertexArray(0);
	glBindBuffer(GL_ARRAY_BUFFER, 0);
	// The whole atlas goes up on the first render (the font's load cleared
	// it, which marks every row dirty).
	ret = checkGl(&m.error);
	if (ret < 0)
		return ret;
	m.ready = true;
	return 0;
}

int OverlayRenderer::setFrame(const uint8_t *data, uint32_t fourcc, int width_px, int height_px, int stride,
			      int uv_offset, int uv_stride)
{
	if (!impl_->ready)
		return -EINVAL;
	const int ret = impl_->frame.set(data, fourcc, width_px, height_px, stride, uv_offset, uv_stride);
	if (ret == -EINVAL)
		impl_->error = "setFrame: bad frame (size must be " + std::to_string(impl_->w) + "x" +
			       std::to_string(impl_->h) + ")";
	return ret;
}

int OverlayRenderer::setFrameDmabuf(int fd, uint32_t fourcc, int width_px, int height_px, int stride, int uv_offset,
				    int uv_stride)
{
	(void)fd, (void)fourcc, (void)width_px, (void)height_px, (void)stride, (void)uv_offset, (void)uv_stride;
	impl_->error = "dmabuf import is not implemented; map the buffer and use setFrame()";
	return -ENOTSUP;
}

void OverlayRenderer::clearFrame(overlay::Rgba background)
{
	impl_->frame.clear();
	impl_->background = clamped(background);
}

int OverlayRenderer::render(const overlay::DrawList &list)
{
	Impl &m = *impl_;
	if (!m.ready)
		return -EINVAL;
	m.vertices.clear();
	m.draws.clear();
	// The frame as an opaque quad: blending with alpha 1 replaces exactly.
	// Nearest sampling, so every output pixel is its camera pixel.
	if (m.frame.texture())
		m.addQuad(-0.5f, -0.5f, float(m.w) - 0.5f, float(m.h) - 0.5f, 0, 0, 1, 1, Rgba{1, 1, 1, 1},
			  Program::kTexture, false);
	for (const overlay::Polygon &p : list.fills) {
		const Rgba c = clamped(p.colour);
		if (c.a <= 0)
			continue;
		m.scratch.clear();
		tessellateFan(p.points, &m.scratch);
		m.addTriangles(m.scratch, c, Program::kColour, Stencil::kFillMark);
		m.addTriangles(m.scratch, c, Program::kColour, Stencil::kFillPaint);
	}
	// Fills leave the stencil at zero; polylines count up from 1.
	int ref = 0;
	for (const overlay::Polyline &l : list.lines) {
		const Rgba c = clamped(l.colour);
		if (c.a <= 0)
			continue;
		m.scratch.clear();
		tessellatePolyline(l.points, l.closed, l.width_px, &m.scratch);
		if (m.scratch.empty())
			continue;
		if (++ref > 255) {
			m.draws.push_back({Program::kColour, Stencil::kClear, 0, 0, 0, false});
			ref = 1;
		}
		m.addTriangles(m.scratch, c, Program::kColour, Stencil::kOnce, ref);
	}
	// Insets over the sea symbols (a magnified view is not to be hidden by
	// the grid or the track), under the labels.
	for (const overlay::Inset &in : list.insets)
		m.addInset(in);
	const int text_ret = m.addTexts(list.texts);
	int ret = m.uploadAtlas();
	if (ret < 0)
		return ret;

	glBindFramebuffer(GL_FRAMEBUFFER, m.samples > 0 ? m.ms_fbo : m.out_fbo);
	glViewport(0, 0, m.w, m.h);
	glDisable(GL_SCISSOR_TEST);
	glDisable(GL_DEPTH_TEST);
	glDisable(GL_CULL_FACE);
	glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
	glStencilMask(0xff);
	glClearStencil(0);
	glClearColor(m.background.r, m.background.g, m.background.b, 1);
	glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
	m.execute();
	if (m.samples > 0) {
		glBindFramebuffer(GL_READ_FRAMEBUFFER, m.ms_fbo);
		glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.out_fbo);
		glBlitFramebuffer(0, 0, m.w, m.h, 0, 0, m.w, m.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
	}
	glBindFramebuffer(GL_FRAMEBUFFER, 0);
	ret = checkGl(&m.error);
	return ret < 0 ? ret : text_ret;
}

int OverlayRenderer::readRgb(std::vector<uint8_t> *rgb)
{
	Impl &m = *impl_;
	if (!m.ready || !rgb)
		return -EINVAL;
	std::vector<uint8_t> gl_rows;
	const int ret = render::readRgb(m.out_fbo, 0, m.w, m.h, &gl_rows);
	if (ret < 0)
		return ret;
	// GL row 0 is the bottom image row.
	const size_t row = size_t(m.w) * 3;
	rgb->resize(row * m.h);
	for (int y = 0; y < m.h; y++)
		std::memcpy(rgb->data() + size_t(y) * row, gl_rows.data() + size_t(m.h - 1 - y) * row, row);
	return 0;
}

GLuint OverlayRenderer::framebuffer() const { return impl_->out_fbo; }
GLuint OverlayRenderer::texture() const { return impl_->out_tex; }
int OverlayRenderer::width() const { return impl_->w; }
int OverlayRenderer::height() const { return impl_->h; }
int OverlayRenderer::samples() const { return impl_->samples; }
const Font &OverlayRenderer::font() const { return impl_->font; }
const std::string &OverlayRenderer::error() const { return impl_->error; }

int blitLetterboxed(GLuint src, int sw, int sh, GLuint dst, int dw, int dh)
{
	if (sw <= 0 || sh <= 0 || dw <= 0 || dh <= 0)
		return -EINVAL;
	// Fit inside dst: the scale of the tighter axis, centred.
	const double scale = std::min(double(dw) / sw, double(dh) / sh);
	const int w = int(std::lround(sw * scale)), h = int(std::lround(sh * scale));
	const int x = (dw - w) / 2, y = (dh - h) / 2;
	glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst);
	glViewport(0, 0, dw, dh);
	glDisable(GL_SCISSOR_TEST);
	glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
	glClearColor(0, 0, 0, 1);
	glClear(GL_COLOR_BUFFER_BIT);
	glBindFramebuffer(GL_READ_FRAMEBUFFER, src);
	glBlitFramebuffer(0, 0, sw, sh, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT,
			  w == sw && h == sh ? GL_NEAREST : GL_LINEAR);
	glBindFramebuffer(GL_FRAMEBUFFER, 0);
	return checkGl();
}

} // namespace bb::render
