// SPDX-License-Identifier: MIT
#include "frame_texture.h"

#include "bb/camera.h"
#include "bb/render/egl_offscreen.h"
#include "overlay_shaders.h"

#include <cerrno>
#include <cstring>

namespace bb::render {

int FrameTexture::init(int width_px, int height_px, std::string *error)
{
	release();
	if (width_px <= 0 || height_px <= 0)
		return -EINVAL;
	w_ = width_px;
	h_ = height_px;
	int ret = buildProgram(shaders::kFullscreenVs, shaders::kYuyvFs, &yuyv_prog_, error);
	if (ret == 0)
		ret = buildProgram(shaders::kFullscreenVs, shaders::kNv12Fs, &nv12_prog_, error);
	if (ret < 0)
		return ret;
	glUseProgram(nv12_prog_);
	glUniform1i(glGetUniformLocation(nv12_prog_, "u_y"), 0);
	glUniform1i(glGetUniformLocation(nv12_prog_, "u_uv"), 1);
	glUseProgram(0);
	glGenVertexArrays(1, &vao_);
	return checkGl(error);
}

void FrameTexture::release()
{
	GLuint textures[] = {rgb_tex_, yuyv_tex_, y_tex_, uv_tex_, converted_tex_};
	for (GLuint t : textures)
		if (t)
			glDeleteTextures(1, &t);
	if (converted_fbo_)
		glDeleteFramebuffers(1, &converted_fbo_);
	if (yuyv_prog_)
		glDeleteProgram(yuyv_prog_);
	if (nv12_prog_)
		glDeleteProgram(nv12_prog_);
	if (vao_)
		glDeleteVertexArrays(1, &vao_);
	rgb_tex_ = yuyv_tex_ = y_tex_ = uv_tex_ = converted_tex_ = converted_fbo_ = 0;
	yuyv_prog_ = nv12_prog_ = vao_ = 0;
	current_ = 0;
}

// Uploads w x h texels of bpp bytes with stride bytes per row, creating the
// texture on first use (the size is fixed by init()).
int FrameTexture::upload(GLuint *texture, GLenum internal_format, GLenum format, GLenum type, int w, int h, int bpp,
			 const uint8_t *data, int stride)
{
	if (!*texture) {
		// Integer textures must be sampled nearest; the RGB one is zoomed
		// by the insets, so it filters.
		const GLenum filter = format == GL_RGB ? GL_LINEAR : GL_NEAREST;
		int ret = createTexture(internal_format, w, h, filter, texture);
		if (ret < 0)
			return ret;
	}
	glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
	if (stride % bpp == 0) {
		glPixelStorei(GL_UNPACK_ROW_LENGTH, stride / bpp);
	} else {
		repack_.resize(size_t(w) * h * bpp);
		for (int r = 0; r < h; r++)
			std::memcpy(&repack_[size_t(r) * w * bpp], data + size_t(r) * stride, size_t(w) * bpp);
		data = repack_.data();
		glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
	}
	glBindTexture(GL_TEXTURE_2D, *texture);
	glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, format, type, data);
	glBindTexture(GL_TEXTURE_2D, 0);
	glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
	return checkGl();
}

int FrameTexture::convert(GLuint program, GLuint tex0, GLuint tex1)
{
	if (!converted_tex_) {
		int ret = createTexture(GL_RGBA8, w_, h_, GL_LINEAR, &converted_tex_);
		if (ret == 0)
			ret = createFramebuffer({Attachment{converted_tex_, 0}}, 0, &converted_fbo_);
		if (ret < 0)
			return ret;
	}
	glBindFramebuffer(GL_FRAMEBUFFER, converted_fbo_);
	glViewport(0, 0, w_, h_);
	glDisable(GL_BLEND);
	glDisable(GL_STENCIL_TEST);
	glDisable(GL_SCISSOR_TEST);
	glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
	// Bound only now: creating the target above rebinds GL_TEXTURE_2D.
	glActiveTexture(GL_TEXTURE0);
	glBindTexture(GL_TEXTURE_2D, tex0);
	glActiveTexture(GL_TEXTURE1);
	glBindTexture(GL_TEXTURE_2D, tex1);
	glUseProgram(program);
	glBindVertexArray(vao_);
	glDrawArrays(GL_TRIANGLES, 0, 3);
	glBindVertexArray(0);
	glUseProgram(0);
	glBindTexture(GL_TEXTURE_2D, 0);
	glActiveTexture(GL_TEXTURE0);
	glBindTexture(GL_TEXTURE_2D, 0);
	glBindFramebuffer(GL_FRAMEBUFFER, 0);
	current_ = converted_tex_;
	return checkGl();
}

int FrameTexture::set(const uint8_t *data, uint32_t fourcc, int width_px, int height_px, int stride, int uv_offset,
		      int uv_stride)
{
	if (!data || width_px != w_ || height_px != h_ || !yuyv_prog_ || stride < 0 || uv_offset < 0 || uv_stride < 0)
		return -EINVAL;
	int ret = 0;
	switch (fourcc) {
	case BB_CAMERA_FOURCC_RGB3:
		if (stride == 0)
			stride = 3 * w_;
		if (stride < 3 * w_)
			return -EINVAL;
		ret = upload(&rgb_tex_, GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, w_, h_, 3, data, stride);
		if (ret == 0)
			current_ = rgb_tex_;
		return ret;
	case BB_CAMERA_FOURCC_YUYV:
		if (stride == 0)
			stride = 2 * w_;
		if ((w_ & 1) || stride < 2 * w_)
			return -EINVAL;
		ret = upload(&yuyv_tex_, GL_RGBA8UI, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, w_ / 2, h_, 4, data, stride);
		if (ret < 0)
			return ret;
		return convert(yuyv_prog_, yuyv_tex_, 0);
	case BB_CAMERA_FOURCC_NV12:
		if (stride == 0)
			stride = w_;
		if (uv_offset == 0)
			uv_offset = stride * h_;
		if (uv_stride == 0)
			uv_stride = stride;
		if ((w_ & 1) || (h_ & 1) || stride < w_ || uv_stride < w_ || uv_offset < stride * (h_ - 1) + w_)
			return -EINVAL;
		ret = upload(&y_tex_, GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, w_, h_, 1, data, stride);
		if (ret == 0)
			ret = upload(&uv_tex_, GL_RG8UI, GL_RG_INTEGER, GL_UNSIGNED_BYTE, w_ / 2, h_ / 2, 2,
				     data + uv_offset, uv_stride);
		if (ret < 0)
			return ret;
		return convert(nv12_prog_, y_tex_, uv_tex_);
	default:
		return -EINVAL;
	}
}

} // namespace bb::render
