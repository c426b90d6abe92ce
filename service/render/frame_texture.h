// SPDX-License-Identifier: MIT
// The camera frame as an RGB texture, private to bb_overlay_render. RGB24
// is uploaded as it is; YUYV and NV12 are uploaded raw into integer
// textures and converted once per frame by a shader pass into an RGBA8
// texture, so that render() (background, insets with bilinear zoom) always
// samples plain RGB. Texture row r is image row r (top first).
#pragma once

#include <GLES3/gl3.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bb::render {

class FrameTexture {
public:
	~FrameTexture() { release(); }
	int init(int width_px, int height_px, std::string *error);
	void release();
	int set(const uint8_t *data, uint32_t fourcc, int width_px, int height_px, int stride, int uv_offset,
		int uv_stride);
	void clear() { current_ = 0; }
	GLuint texture() const { return current_; } // 0: no frame

private:
	int upload(GLuint *texture, GLenum internal_format, GLenum format, GLenum type, int w, int h, int bpp,
		   const uint8_t *data, int stride);
	int convert(GLuint program, GLuint tex0, GLuint tex1);

	int w_ = 0, h_ = 0;
	GLuint current_ = 0;
	GLuint rgb_tex_ = 0;                    // RGB24 frames
	GLuint yuyv_tex_ = 0, y_tex_ = 0, uv_tex_ = 0; // raw YUV planes
	GLuint converted_tex_ = 0, converted_fbo_ = 0;
	GLuint yuyv_prog_ = 0, nv12_prog_ = 0, vao_ = 0;
	std::vector<uint8_t> repack_; // rows whose stride GL cannot express
};

} // namespace bb::render
