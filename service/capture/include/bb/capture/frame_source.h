// SPDX-License-Identifier: MIT
// One interface for every camera back end: V4L2, libcamera, replay of a
// recording (docs/CAMERA.md). A source hands out frames by reference (the
// pixels stay in the back end's buffer) and takes them back with release().
//
// Life cycle:  open() -> start() -> { next(), release() }... -> stop()
// A live source whose device disappears goes to kLost; the caller keeps its
// own loop and calls recover(now_ns) now and then, which reopens on a backoff
// schedule driven by the caller's clock. Nothing here sleeps or reads a
// clock except to stamp frames at the driver edge.
//
// Constructors never fail; open() reports. Not thread-safe: one capture
// thread owns a source. Errors are 0 / -errno as in the drivers.
#pragma once

#include <bb/camera.h>

#include <cstdint>
#include <string>

namespace bb::capture {

// A frame: struct bb_frame (timestamps, size, fourcc, pixels by pointer
// and/or dmabuf) plus the exposure start, the buffer handle and the NV12
// chroma plane. See bb/camera.h for the timestamp rules.
using Frame = bb_camera_frame;

enum class SourceState {
	kClosed,    // constructed, or stopped
	kReady,     // opened and negotiated
	kStreaming,
	kLost,      // the device went away; recover() reopens it
	kEnded,     // replay: the recording has no more frames
};

const char *sourceStateName(SourceState s);

struct SourceCounters {
	uint64_t frames = 0;         // frames handed out by next()
	uint64_t drops = 0;          // frames missing from the sequence numbers
	uint64_t errors = 0;         // corrupt frames skipped (driver error flag, bad record)
	uint64_t lost = 0;           // times the device went away
	uint64_t reopened = 0;       // successful recoveries
	uint64_t time_estimated = 0; // frames whose timestamps are flagged BB_SAMPLE_TIME_EST
};

// What the source delivers after open().
struct FrameFormat {
	uint32_t width_px = 0;
	uint32_t height_px = 0;
	uint32_t fourcc = 0;     // BB_CAMERA_FOURCC_*
	uint32_t stride = 0;     // bytes per line of the first plane; 0 for MJPG
	double fps_hz = 0;       // 0: not known
	bool dmabuf = false;     // frames carry a dmabuf fd
};

class FrameSource {
public:
	virtual ~FrameSource() = default;

	// "v4l2", "libcamera", "replay".
	virtual const char *kind() const = 0;

	// Open and negotiate. Returns 0 or -errno; lastError() says why.
	virtual int open() = 0;
	// Start streaming. Returns 0 or -errno.
	virtual int start() = 0;

	// Next frame, waiting up to timeout_ms (0: just poll; the source never
	// waits longer). Returns 0 with *out filled, or:
	//   -EAGAIN   nothing yet (or every buffer is held: release some)
	//   -ENODEV   the device went away (state kLost; see recover())
	//   -ENODATA  replay only: the recording has no more frames (kEnded)
	//   -EINVAL   not streaming;  other -errno from the back end
	virtual int next(Frame *out, int timeout_ms) = 0;

	// Give a frame from next() back. Returns 0 or -EINVAL (not held).
	virtual int release(const Frame &frame) = 0;

	virtual void stop() = 0;

	// In kLost: reopen and restart when the backoff allows, judged by
	// now_ns (the caller's CLOCK_MONOTONIC). Returns 0 (streaming again),
	// -EAGAIN (not due yet), -EBUSY (frames of the lost stream still held),
	// -EINVAL (not lost), or the error of the failed attempt.
	virtual int recover(uint64_t now_ns) = 0;

	// A descriptor to poll for POLLIN in an event loop, or -1.
	virtual int fd() const { return -1; }

	virtual SourceState state() const = 0;
	virtual SourceCounters counters() const = 0;
	virtual FrameFormat format() const = 0;
	// The last failure, or what negotiation changed; "" if nothing.
	virtual std::string lastError() const = 0;
};

} // namespace bb::capture
