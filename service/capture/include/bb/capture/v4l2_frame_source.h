// SPDX-License-Identifier: MIT
// FrameSource over the V4L2 driver (bb/v4l2_capture.h).
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/v4l2_capture.h>

#include <string>

namespace bb::capture {

class V4l2FrameSource : public FrameSource {
public:
	// io: nullptr for the real device; tests pass a fake device.
	V4l2FrameSource(std::string path, const bb_v4l2_config &cfg, const bb_v4l2_io *io = nullptr);
	~V4l2FrameSource() override;
	V4l2FrameSource(const V4l2FrameSource &) = delete;
	V4l2FrameSource &operator=(const V4l2FrameSource &) = delete;

	const char *kind() const override { return "v4l2"; }
	int open() override;
	int start() override;
	int next(Frame *out, int timeout_ms) override;
	int release(const Frame &frame) override;
	void stop() override;
	int recover(uint64_t now_ns) override;
	int fd() const override;
	SourceState state() const override;
	SourceCounters counters() const override;
	FrameFormat format() const override;
	std::string lastError() const override;

	// The driver's own view (negotiation details, counters).
	const bb_v4l2_capture *driver() const { return cap_; }

private:
	std::string path_;
	bb_v4l2_config cfg_;
	bb_v4l2_io io_{};
	bool have_io_ = false;
	bb_v4l2_capture *cap_ = nullptr;
	std::string err_;
};

} // namespace bb::capture
