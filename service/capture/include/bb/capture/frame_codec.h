// SPDX-License-Identifier: MIT
// Frames to and from their recorded form (docs/CAMERA.md, "Recording").
//
// FrameEncoder turns a captured frame into the message of a
// /camera/<name>/frames channel: a bb::rec::FrameHeader then the payload.
//   JPEG (default): libjpeg-turbo at the configured quality. YUYV and NV12
//     are compressed straight from their Y/Cb/Cr planes (no RGB pass),
//     4:2:0, after a table lookup from BT.601 limited to JPEG's full range
//     so that a decoder shows the colours cvtColor would. MJPG frames are
//     stored as they came. The header fourcc is MJPG.
//   Raw: the pixels in the frame's own fourcc, rows packed without padding.
// Write the message with log_time = frame.hdr.t_meas_ns and publish_time =
// frame.hdr.t_rx_ns (bb/log/channels.h).
//
// FrameDecoder is the other way: any frame a source hands out (MJPG, YUYV,
// NV12, RGB3) to packed RGB24, TurboJPEG for JPEG and bb/camera_convert.h
// for YUV.
//
// Both keep their TurboJPEG handle and scratch buffers between frames. Not
// thread-safe: one per thread.
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/log/channels.h>

#include <cstdint>
#include <vector>

namespace bb::capture {

enum class RecordFormat { kJpeg, kRaw };

struct EncoderOptions {
	RecordFormat format = RecordFormat::kJpeg;
	int jpeg_quality = 85; // 1..100 (sensors.camera.record_jpeg_quality)
};

class FrameEncoder {
public:
	explicit FrameEncoder(const EncoderOptions &opts = {});
	~FrameEncoder();
	FrameEncoder(const FrameEncoder &) = delete;
	FrameEncoder &operator=(const FrameEncoder &) = delete;

	// Replaces *message with FrameHeader + payload. Returns 0, or -EINVAL
	// (no pixels, bad size, unknown fourcc, frame.bytes too small, quality
	// out of range), -ENOMEM, -EPROTO (libjpeg-turbo failed).
	int encode(const Frame &frame, std::vector<uint8_t> *message);

	const EncoderOptions &options() const { return opts_; }

private:
	int encodeJpegFromYuv(const Frame &frame, std::vector<uint8_t> *message);

	EncoderOptions opts_;
	void *tj_ = nullptr;
	std::vector<uint8_t> planes_; // Y, Cb, Cr scratch planes
};

// The FrameHeader of a frame (fourcc as given). Exposed for tests and tools.
rec::FrameHeader frameHeader(const Frame &frame, uint32_t fourcc);

// The other way: a recorded message as a Frame pointing into data (which
// must outlive it): size, fourcc, packed strides, NV12 plane offset,
// sequence, exposure and timestamps from the header (t_rx_ns is left 0: it
// is the message's publish time). Returns 0, or -EBADMSG (not a version-1
// frame record, or a payload too short for its size and fourcc), -ENOMSG
// (a fourcc other than MJPG, YUYV, NV12, RGB3).
int frameFromMessage(const uint8_t *data, size_t len, Frame *out);

struct RgbImage {
	uint32_t width_px = 0, height_px = 0;
	std::vector<uint8_t> rgb; // R G B, width_px * 3 bytes a line
};

class FrameDecoder {
public:
	FrameDecoder() = default;
	~FrameDecoder();
	FrameDecoder(const FrameDecoder &) = delete;
	FrameDecoder &operator=(const FrameDecoder &) = delete;

	// Returns 0, or -EINVAL (unknown fourcc, no pixels, size mismatch),
	// -EBADMSG (a corrupt JPEG), -ENOMEM.
	int toRgb(const Frame &frame, RgbImage *out);

private:
	void *tj_ = nullptr;
};

} // namespace bb::capture
