// SPDX-License-Identifier: MIT
// The AR overlay renderer: the camera frame as background, then a
// bb::overlay::DrawList over it, with OpenGL ES 3.0, into an offscreen
// framebuffer the size of the camera frame (overlay coordinates are camera
// pixels; nothing is resampled except the insets' zoom). The result is read
// back (readRgb) or shown on a display (framebuffer(), Display::present).
//
// - Coordinates: draw_list.h's (OpenCV) convention, origin top-left, y down,
//   pixel centres on integers. Internally GL row 0 is the bottom image row,
//   so the framebuffer is the right way up for a display blit.
// - Anti-aliasing: MSAA (4x by default; V3D resolves 4x in tile memory at
//   little cost). Polylines and polygons are tessellated on the CPU and
//   drawn through the stencil so every sample is blended exactly once: a
//   translucent line has no darker joins, a non-convex polygon needs no
//   triangulation.
// - Blending: in sRGB (gamma) space, non-premultiplied colours:
//   out = a * colour + (1 - a) * below, like OpenCV's addWeighted.
// - Text: bb::render::Font (FreeType), glyphs on whole pixels from an R8
//   atlas; the box is exactly Font::box() of the same text.
// - Camera frames: RGB24 is uploaded as a texture; YUYV and NV12 are
//   uploaded raw (integer textures) and converted by a shader with the exact
//   integer arithmetic of OpenCV / bb_camera_*_to_rgb24 (BT.601 limited).
//
// Requires a current EGL context with OpenGL ES 3.0 (EglOffscreen, or a
// Display's) for every call, the same context as for init().
// Errors: 0 / -errno: -EINVAL (bad argument, frame size != init size),
// -ENOENT (a font file is missing), -EIO (GL error), -ENOTSUP (dmabuf
// import not available), -ENOSPC (the glyph atlas cannot hold the frame's
// text; the rest is drawn). error() has a message for the last failure.
// Thread-safety: one thread, the one the context is current on.
#pragma once

#include "bb/overlay/draw_list.h"
#include "bb/render/font.h"

#include <GLES3/gl3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bb::render {

class OverlayRenderer {
public:
	OverlayRenderer();
	~OverlayRenderer(); // frees GL objects; the context must still be current
	OverlayRenderer(const OverlayRenderer &) = delete;
	OverlayRenderer &operator=(const OverlayRenderer &) = delete;

	// Creates the programs, the framebuffers (width x height, msaa_samples
	// clamped to GL_MAX_SAMPLES, 0 = no MSAA) and loads the fonts. May be
	// called again to change the size. Errors: -EINVAL, -ENOENT, -EIO.
	int init(int width_px, int height_px, int msaa_samples = 4, const std::string &font_path = kDefaultFontPath,
		 const std::string &bold_font_path = kDefaultBoldFontPath);

	// The camera frame for the following render() calls (copied into a
	// texture; data may be freed on return). fourcc: BB_CAMERA_FOURCC_RGB3
	// (RGB24), _YUYV or _NV12 (bb/camera.h). stride: bytes per line (0 =
	// tight). NV12: uv_offset is the bytes from data to the UV plane (0 =
	// stride * height), uv_stride its bytes per line (0 = stride).
	// width/height must equal init()'s. Errors: -EINVAL (null data, size,
	// odd width for YUV, short stride, unknown fourcc), -EIO.
	int setFrame(const uint8_t *data, uint32_t fourcc, int width_px, int height_px, int stride, int uv_offset = 0,
		     int uv_stride = 0);

	// Zero-copy import of a V4L2/libcamera dmabuf via EGLImage
	// (EGL_EXT_image_dma_buf_import). Not implemented yet: returns -ENOTSUP
	// always (and is documented to, without the extension, e.g. llvmpipe);
	// callers fall back to mapping the buffer and calling setFrame().
	int setFrameDmabuf(int fd, uint32_t fourcc, int width_px, int height_px, int stride, int uv_offset = 0,
			   int uv_stride = 0);

	// No camera frame: the background is this colour (insets show it too).
	void clearFrame(overlay::Rgba background);

	// Draws background and list into the framebuffer. Errors: -EINVAL
	// (before init), -EIO, -ENOSPC (text dropped; the rest is drawn).
	int render(const overlay::DrawList &list);

	// The last render() as tightly packed RGB24, top image row first.
	int readRgb(std::vector<uint8_t> *rgb);

	// The single-sample framebuffer holding the result (GL row 0 = bottom
	// image row) and its colour texture, for a display blit or a later pass.
	GLuint framebuffer() const;
	GLuint texture() const;
	int width() const;
	int height() const;
	int samples() const; // MSAA samples in use

	// The renderer's font, for measuring in the same process.
	const Font &font() const;
	const std::string &error() const;

private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

// Blits framebuffer src (sw x sh) into dst (dw x dh, 0 = the default
// framebuffer) scaled to fit with the aspect ratio kept, black bars
// around. Errors: -EINVAL, -EIO.
int blitLetterboxed(GLuint src, int sw, int sh, GLuint dst, int dw, int dh);

} // namespace bb::render
