// SPDX-License-Identifier: MIT
// A recorded frame message (FrameHeader + payload) seen as a Frame.
#include <bb/capture/frame_codec.h>

#include <cerrno>
#include <cstring>

namespace bb::capture {

namespace {

// Payload bytes a frame of this format needs and its first-plane stride;
// payloads are packed (no row padding), NV12 chroma right after luma.
bool packedLayout(uint32_t fourcc, uint32_t w, uint32_t h, size_t *bytes, uint32_t *stride)
{
	switch (fourcc) {
	case BB_CAMERA_FOURCC_YUYV:
		*stride = 2 * w;
		*bytes = (size_t)*stride * h;
		return true;
	case BB_CAMERA_FOURCC_NV12:
		*stride = w;
		*bytes = (size_t)w * h + (size_t)w * ((h + 1) / 2);
		return true;
	case BB_CAMERA_FOURCC_RGB3:
		*stride = 3 * w;
		*bytes = (size_t)*stride * h;
		return true;
	case BB_CAMERA_FOURCC_MJPG:
		*stride = 0;
		*bytes = 1;
		return true;
	}
	return false;
}

} // namespace

int frameFromMessage(const uint8_t *data, size_t len, Frame *out)
{
	rec::FrameHeader h;
	if (!data || !out || !rec::parseFrameHeader(data, len, &h) || !h.width || !h.height)
		return -EBADMSG;
	size_t need = 0;
	uint32_t stride = 0;
	if (!packedLayout(h.fourcc, h.width, h.height, &need, &stride))
		return -ENOMSG;
	if (len - h.header_bytes < need)
		return -EBADMSG;
	std::memset(out, 0, sizeof(*out));
	out->frame.hdr.t_meas_ns = h.t_meas_ns;
	out->frame.hdr.seq = h.sequence;
	out->frame.hdr.flags = BB_SAMPLE_VALID;
	out->frame.width = h.width;
	out->frame.height = h.height;
	out->frame.stride = stride;
	out->frame.fourcc = h.fourcc;
	out->frame.sequence = h.sequence;
	out->frame.exposure_us = h.exposure_us;
	out->frame.bytes = (uint32_t)(len - h.header_bytes);
	out->frame.dmabuf_fd = -1;
	out->frame.cpu = data + h.header_bytes;
	out->t_exposure_start_ns = h.t_exposure_start_ns;
	if (h.fourcc == BB_CAMERA_FOURCC_NV12) {
		out->uv_offset = h.width * h.height;
		out->uv_stride = h.width;
	}
	return 0;
}

} // namespace bb::capture
