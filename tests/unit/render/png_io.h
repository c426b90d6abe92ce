// SPDX-License-Identifier: MIT
// Tiny libpng (simplified API) helpers for the render tests: RGB24 only.
#pragma once

#include <png.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bb::render::test {

inline bool writePng(const std::string &path, const std::vector<uint8_t> &rgb, int w, int h)
{
	png_image img{};
	img.version = PNG_IMAGE_VERSION;
	img.width = png_uint_32(w);
	img.height = png_uint_32(h);
	img.format = PNG_FORMAT_RGB;
	return png_image_write_to_file(&img, path.c_str(), 0, rgb.data(), 0, nullptr) != 0;
}

inline bool readPng(const std::string &path, std::vector<uint8_t> *rgb, int *w, int *h)
{
	png_image img{};
	img.version = PNG_IMAGE_VERSION;
	if (!png_image_begin_read_from_file(&img, path.c_str()))
		return false;
	img.format = PNG_FORMAT_RGB;
	rgb->resize(PNG_IMAGE_SIZE(img));
	*w = int(img.width);
	*h = int(img.height);
	return png_image_finish_read(&img, nullptr, rgb->data(), 0, nullptr) != 0;
}

} // namespace bb::render::test
