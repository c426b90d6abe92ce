// SPDX-License-Identifier: MIT
// VideoWriter: RGB frames into an H.264 (or MPEG-4 part 2) video file, for
// `make demo`'s out/demo/*.mp4 (docs/NAV.md, "Video writer").
//
// Codec: libx264 when this FFmpeg has it (yuv420p, CRF 23, preset
// "veryfast"), otherwise FFmpeg's own "mpeg4" at about 0.15 bit per pixel
// (at least 500 kbit/s). Container from the extension: .mp4 (MP4) or .mkv
// (Matroska). Frame N has the presentation time N / fps: timestamps come
// from the frame counter, never from a clock.
//
// Odd sizes are padded, not rejected: 4:2:0 chroma needs even dimensions,
// so a 321x241 input is encoded as 322x242 with the last column and row
// repeated (encodedWidth()/encodedHeight()).
//
// FFmpeg stays behind this header (no FFmpeg types here). FFmpeg's own
// messages go to its av_log; the application chooses their level.
//
// Not thread-safe: one thread owns a writer. After an error the writer is
// failed: write() returns that error again, close() still frees everything.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace bb::output {

struct VideoOptions {
	// "" chooses: "libx264" if present, else "mpeg4". "libx264" or "mpeg4"
	// forces one (-ENOSYS if this FFmpeg lacks it).
	std::string encoder;
	int crf = 23;                      // libx264 constant rate factor, 0..51
	std::string preset = "veryfast";   // libx264 preset
	int64_t mpeg4_bit_rate_bps = 0;    // 0 = 0.15 bit/pixel x fps, >= 500 kbit/s
};

class VideoWriter
{
public:
	VideoWriter();
	~VideoWriter(); // close()s if still open
	VideoWriter(const VideoWriter &) = delete;
	VideoWriter &operator=(const VideoWriter &) = delete;

	// Create (truncate) PATH and write the container header.
	// WIDTH_PX, HEIGHT_PX: 1..16384; FPS: > 0 and <= 1000.
	// Returns 0, or:
	//   -EINVAL  already open, bad size or fps, extension not .mp4/.mkv,
	//            bad options
	//   -ENOSYS  the requested encoder is not in this FFmpeg
	//   -ENOMEM  out of memory
	//   the -errno of creating the file (-ENOENT, -EACCES, ...), or -EIO for
	//   another FFmpeg failure; errorMessage() says which step failed.
	int open(const std::string &path, int width_px, int height_px, double fps,
		 const VideoOptions &opts = {});

	// Encode one frame of width_px x height_px RGB24 pixels (R, G, B bytes,
	// top row first); STRIDE is the bytes from one row to the next
	// (>= 3 * width_px). The pixels are copied: RGB24 may be reused at once.
	// Returns 0, or -EINVAL (not open, RGB24 NULL, stride too small), or the
	// error of the encoder or the file (-errno, else -EIO).
	int write(const uint8_t *rgb24, int stride);

	// Flush the encoder, write the trailer and close the file. Returns 0
	// (also when not open), or the first error of the flush or of any
	// earlier write (the file is closed either way).
	int close();

	// "libx264" or "mpeg4" once open (kept after close); "" before.
	std::string codecName() const;
	// Human text of the last error ("" if none).
	const std::string &errorMessage() const;
	int64_t framesWritten() const;
	int encodedWidth() const;  // width_px rounded up to even; 0 before open
	int encodedHeight() const;

private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

} // namespace bb::output
