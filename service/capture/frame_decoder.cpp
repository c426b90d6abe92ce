// SPDX-License-Identifier: MIT
// Any frame a source hands out -> packed RGB24.
#include <bb/capture/frame_codec.h>

#include <bb/camera_convert.h>

#include <turbojpeg.h>

#include <cerrno>
#include <cstring>

namespace bb::capture {

FrameDecoder::~FrameDecoder()
{
	if (tj_)
		tjDestroy(tj_);
}

int FrameDecoder::toRgb(const Frame &f, RgbImage *out)
{
	const bb_frame &fr = f.frame;
	if (!out || !fr.cpu || !fr.width || !fr.height)
		return -EINVAL;
	const uint8_t *p = static_cast<const uint8_t *>(fr.cpu);
	const uint32_t w = fr.width, h = fr.height;

	if (fr.fourcc == BB_CAMERA_FOURCC_MJPG) {
		if (!tj_ && !(tj_ = tjInitDecompress()))
			return -ENOMEM;
		int jw = 0, jh = 0, sub = 0, cs = 0;
		// UVC MJPEG often omits the Huffman tables; libjpeg-turbo then uses
		// the standard ones, so such frames decode here too.
		if (tjDecompressHeader3(tj_, p, fr.bytes, &jw, &jh, &sub, &cs) != 0 || jw <= 0 || jh <= 0)
			return -EBADMSG;
		out->width_px = (uint32_t)jw;
		out->height_px = (uint32_t)jh;
		out->rgb.resize((size_t)jw * jh * 3);
		if (tjDecompress2(tj_, p, fr.bytes, out->rgb.data(), jw, 0, jh, TJPF_RGB, 0) != 0)
			return -EBADMSG;
		return 0;
	}
	out->width_px = w;
	out->height_px = h;
	out->rgb.resize((size_t)w * h * 3);
	switch (fr.fourcc) {
	case BB_CAMERA_FOURCC_YUYV:
		if (fr.bytes < (size_t)fr.stride * (h - 1) + 2 * w)
			return -EINVAL;
		return bb_camera_yuyv_to_rgb24(p, fr.stride, w, h, out->rgb.data(), 3 * w);
	case BB_CAMERA_FOURCC_NV12:
		if (fr.bytes < (size_t)f.uv_offset + (size_t)f.uv_stride * (h / 2 - 1) + w)
			return -EINVAL;
		return bb_camera_nv12_to_rgb24(p, fr.stride, p + f.uv_offset, f.uv_stride, w, h, out->rgb.data(),
					       3 * w);
	case BB_CAMERA_FOURCC_RGB3:
		if (fr.bytes < (size_t)fr.stride * (h - 1) + 3 * w)
			return -EINVAL;
		for (uint32_t r = 0; r < h; r++)
			std::memcpy(out->rgb.data() + (size_t)r * 3 * w, p + (size_t)r * fr.stride, 3 * (size_t)w);
		return 0;
	}
	return -EINVAL;
}

} // namespace bb::capture
