// SPDX-License-Identifier: MIT
// FrameSource over the libcamera back end (bb/libcamera_capture.h). Built
// only when libcamera is found (BB_HAVE_LIBCAMERA); see
// bb/capture/source_factory.h for a build-independent way in.
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/libcamera_capture.h>

#include <string>

namespace bb::capture {

class LibcameraFrameSource : public FrameSource {
public:
	// id: libcamera camera id; "" = the first camera.
	LibcameraFrameSource(std::string id, const bb_libcamera_config &cfg);
	~LibcameraFrameSource() override;
	LibcameraFrameSource(const LibcameraFrameSource &) = delete;
	LibcameraFrameSource &operator=(const LibcameraFrameSource &) = delete;

	const char *kind() const override { return "libcamera"; }
	int open() override;
	int start() override;
	int next(Frame *out, int timeout_ms) override;
	int release(const Frame &frame) override;
	void stop() override;
	int recover(uint64_t now_ns) override;
	int fd() const override;
	SourceState state() const override { return state_; }
	SourceCounters counters() const override;
	FrameFormat format() const override { return format_; }
	std::string lastError() const override { return err_; }

private:
	void closeCamera();

	std::string id_;
	bb_libcamera_config cfg_;
	bb_libcamera *cam_ = nullptr;
	SourceState state_ = SourceState::kClosed;
	FrameFormat format_;
	SourceCounters base_;   // counts of earlier (lost) sessions
	uint32_t held_ = 0;
	uint64_t retry_ns_ = 0, retry_interval_ns_ = 0;
	std::string err_;
};

} // namespace bb::capture
