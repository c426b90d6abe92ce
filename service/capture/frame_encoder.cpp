// SPDX-License-Identifier: MIT
// Captured frame -> recorded message (FrameHeader + JPEG or raw pixels).
#include <bb/capture/frame_codec.h>

#include <turbojpeg.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace bb::capture {

namespace {

// BT.601 limited range (Y 16..235, C 16..240, what cameras send) to the full
// range JFIF assumes. Folding this into the copy that splits the planes
// costs one table lookup a byte, and a decoded recording then has the
// colours of cvtColor(COLOR_YUV2RGB_*) on the live frame.
struct RangeTables {
	std::array<uint8_t, 256> y, c;
	RangeTables()
	{
		for (int i = 0; i < 256; i++) {
			const int yv = ((i - 16) * 255 * 2 + 219) / (2 * 219);
			const int cv = 128 + ((i - 128) * 255 * 2 + (i >= 128 ? 224 : -224)) / (2 * 224);
			y[i] = (uint8_t)(yv < 0 ? 0 : yv > 255 ? 255 : yv);
			c[i] = (uint8_t)(cv < 0 ? 0 : cv > 255 ? 255 : cv);
		}
	}
};
const RangeTables kRange;

void appendHeader(const Frame &f, uint32_t fourcc, std::vector<uint8_t> *msg)
{
	const rec::FrameHeader h = frameHeader(f, fourcc);
	msg->resize(sizeof(h));
	std::memcpy(msg->data(), &h, sizeof(h));
}

// Rows of bytes_per_line from src (stride apart) appended to msg, packed.
void appendRows(std::vector<uint8_t> *msg, const uint8_t *src, size_t stride, size_t bytes_per_line, size_t rows)
{
	const size_t at = msg->size();
	msg->resize(at + bytes_per_line * rows);
	uint8_t *d = msg->data() + at;
	for (size_t r = 0; r < rows; r++, d += bytes_per_line)
		std::memcpy(d, src + r * stride, bytes_per_line);
}

// Bytes the frame's buffer must hold for its format, or 0 if unknown.
size_t neededBytes(const Frame &f)
{
	const bb_frame &fr = f.frame;
	switch (fr.fourcc) {
	case BB_CAMERA_FOURCC_YUYV:
		return (size_t)fr.stride * (fr.height - 1) + 2 * fr.width;
	case BB_CAMERA_FOURCC_RGB3:
		return (size_t)fr.stride * (fr.height - 1) + 3 * fr.width;
	case BB_CAMERA_FOURCC_NV12:
		return (size_t)f.uv_offset + (size_t)f.uv_stride * ((fr.height + 1) / 2 - 1) + fr.width;
	case BB_CAMERA_FOURCC_MJPG:
		return 1;
	}
	return 0;
}

} // namespace

rec::FrameHeader frameHeader(const Frame &f, uint32_t fourcc)
{
	rec::FrameHeader h{};
	std::memcpy(h.magic, "BBFR", 4);
	h.version = 1;
	h.header_bytes = sizeof(h);
	h.sequence = f.frame.hdr.seq;
	h.fourcc = fourcc;
	h.width = f.frame.width;
	h.height = f.frame.height;
	h.t_exposure_start_ns = f.t_exposure_start_ns;
	h.exposure_us = f.frame.exposure_us;
	h.t_meas_ns = f.frame.hdr.t_meas_ns;
	return h;
}

FrameEncoder::FrameEncoder(const EncoderOptions &opts) : opts_(opts) {}

FrameEncoder::~FrameEncoder()
{
	if (tj_)
		tjDestroy(tj_);
}

int FrameEncoder::encode(const Frame &f, std::vector<uint8_t> *message)
{
	const bb_frame &fr = f.frame;
	if (!message || !fr.cpu || !fr.width || !fr.height)
		return -EINVAL;
	const size_t need = neededBytes(f);
	if (!need || fr.bytes < need)
		return -EINVAL;
	const uint8_t *p = static_cast<const uint8_t *>(fr.cpu);

	if (fr.fourcc == BB_CAMERA_FOURCC_MJPG) {
		// Already JPEG: the camera's own bytes are the best record of it.
		appendHeader(f, BB_CAMERA_FOURCC_MJPG, message);
		message->insert(message->end(), p, p + fr.bytes);
		return 0;
	}
	if (opts_.format == RecordFormat::kJpeg)
		return encodeJpegFromYuv(f, message);

	appendHeader(f, fr.fourcc, message);
	switch (fr.fourcc) {
	case BB_CAMERA_FOURCC_YUYV:
		appendRows(message, p, fr.stride, 2 * (size_t)fr.width, fr.height);
		break;
	case BB_CAMERA_FOURCC_RGB3:
		appendRows(message, p, fr.stride, 3 * (size_t)fr.width, fr.height);
		break;
	case BB_CAMERA_FOURCC_NV12:
		appendRows(message, p, fr.stride, fr.width, fr.height);
		appendRows(message, p + f.uv_offset, f.uv_stride, fr.width, (fr.height + 1) / 2);
		break;
	}
	return 0;
}

int FrameEncoder::encodeJpegFromYuv(const Frame &f, std::vector<uint8_t> *message)
{
	const bb_frame &fr = f.frame;
	if (opts_.jpeg_quality < 1 || opts_.jpeg_quality > 100)
		return -EINVAL;
	if (fr.fourcc != BB_CAMERA_FOURCC_YUYV && fr.fourcc != BB_CAMERA_FOURCC_NV12)
		return -EINVAL; // RGB3 frames are recorded raw
	if (!tj_ && !(tj_ = tjInitCompress()))
		return -ENOMEM;

	const uint32_t w = fr.width, h = fr.height, cw = (w + 1) / 2, ch = (h + 1) / 2;
	planes_.resize((size_t)w * h + 2 * (size_t)cw * ch);
	uint8_t *yp = planes_.data(), *up = yp + (size_t)w * h, *vp = up + (size_t)cw * ch;
	const uint8_t *src = static_cast<const uint8_t *>(fr.cpu);

	if (fr.fourcc == BB_CAMERA_FOURCC_YUYV) {
		// 4:2:2 -> 4:2:0: average the chroma of each pair of rows.
		for (uint32_t r = 0; r < h; r++) {
			const uint8_t *s = src + (size_t)r * fr.stride;
			uint8_t *yd = yp + (size_t)r * w;
			for (uint32_t x = 0; x < w; x++)
				yd[x] = kRange.y[s[2 * x]];
		}
		for (uint32_t r = 0; r < ch; r++) {
			const uint8_t *s0 = src + (size_t)(2 * r) * fr.stride;
			const uint8_t *s1 = 2 * r + 1 < h ? s0 + fr.stride : s0;
			uint8_t *ud = up + (size_t)r * cw, *vd = vp + (size_t)r * cw;
			for (uint32_t x = 0; x < w / 2; x++) {
				ud[x] = kRange.c[(s0[4 * x + 1] + s1[4 * x + 1] + 1) >> 1];
				vd[x] = kRange.c[(s0[4 * x + 3] + s1[4 * x + 3] + 1) >> 1];
			}
		}
	} else {
		for (uint32_t r = 0; r < h; r++) {
			const uint8_t *s = src + (size_t)r * fr.stride;
			uint8_t *yd = yp + (size_t)r * w;
			for (uint32_t x = 0; x < w; x++)
				yd[x] = kRange.y[s[x]];
		}
		for (uint32_t r = 0; r < ch; r++) {
			const uint8_t *s = src + f.uv_offset + (size_t)r * f.uv_stride;
			uint8_t *ud = up + (size_t)r * cw, *vd = vp + (size_t)r * cw;
			for (uint32_t x = 0; x < w / 2; x++) {
				ud[x] = kRange.c[s[2 * x]];
				vd[x] = kRange.c[s[2 * x + 1]];
			}
		}
	}

	const unsigned char *planes[3] = {yp, up, vp};
	const int strides[3] = {(int)w, (int)cw, (int)cw};
	appendHeader(f, BB_CAMERA_FOURCC_MJPG, message);
	const size_t at = message->size();
	unsigned long size = tjBufSize((int)w, (int)h, TJSAMP_420);
	message->resize(at + size);
	unsigned char *dst = message->data() + at;
	// Into our own buffer, sized for the worst case: no TurboJPEG-owned
	// memory changes hands. FASTDCT: the integer DCT, as the simulator uses.
	if (tjCompressFromYUVPlanes(tj_, planes, (int)w, strides, (int)h, TJSAMP_420, &dst, &size,
				    opts_.jpeg_quality, TJFLAG_NOREALLOC | TJFLAG_FASTDCT) != 0) {
		message->clear();
		return -EPROTO;
	}
	message->resize(at + size);
	return 0;
}

} // namespace bb::capture
