// SPDX-License-Identifier: MIT
#include <bb/capture/v4l2_frame_source.h>

#include <cerrno>
#include <utility>

namespace bb::capture {

const char *sourceStateName(SourceState s)
{
	switch (s) {
	case SourceState::kClosed:
		return "closed";
	case SourceState::kReady:
		return "ready";
	case SourceState::kStreaming:
		return "streaming";
	case SourceState::kLost:
		return "lost";
	case SourceState::kEnded:
		return "ended";
	}
	return "?";
}

V4l2FrameSource::V4l2FrameSource(std::string path, const bb_v4l2_config &cfg, const bb_v4l2_io *io)
	: path_(std::move(path)), cfg_(cfg)
{
	if (io) {
		io_ = *io;
		have_io_ = true;
	}
}

V4l2FrameSource::~V4l2FrameSource()
{
	bb_v4l2_capture_free(cap_);
}

int V4l2FrameSource::open()
{
	if (!cap_) {
		const int ret = bb_v4l2_capture_new(&cap_, path_.c_str(), &cfg_, have_io_ ? &io_ : nullptr);
		if (ret < 0) {
			err_ = path_ + ": invalid capture configuration";
			return ret;
		}
	}
	err_.clear();
	return bb_v4l2_capture_open(cap_);
}

int V4l2FrameSource::start()
{
	return cap_ ? bb_v4l2_capture_start(cap_) : -EINVAL;
}

int V4l2FrameSource::next(Frame *out, int timeout_ms)
{
	if (!cap_)
		return -EINVAL;
	const int ret = bb_v4l2_capture_dequeue(cap_, timeout_ms, out);
	return ret >= 0 ? 0 : ret;
}

int V4l2FrameSource::release(const Frame &frame)
{
	return cap_ ? bb_v4l2_capture_release(cap_, frame.buffer_index) : -EINVAL;
}

void V4l2FrameSource::stop()
{
	bb_v4l2_capture_stop(cap_);
}

int V4l2FrameSource::recover(uint64_t now_ns)
{
	return cap_ ? bb_v4l2_capture_recover(cap_, now_ns) : -EINVAL;
}

int V4l2FrameSource::fd() const
{
	return bb_v4l2_capture_fd(cap_);
}

SourceState V4l2FrameSource::state() const
{
	switch (bb_v4l2_capture_state(cap_)) {
	case BB_V4L2_READY:
		return SourceState::kReady;
	case BB_V4L2_STREAMING:
		return SourceState::kStreaming;
	case BB_V4L2_LOST:
		return SourceState::kLost;
	case BB_V4L2_CLOSED:
		break;
	}
	return SourceState::kClosed;
}

SourceCounters V4l2FrameSource::counters() const
{
	SourceCounters c;
	if (!cap_)
		return c;
	const bb_v4l2_counters *d = bb_v4l2_capture_counters(cap_);
	c.frames = d->frames;
	c.drops = d->drops;
	c.errors = d->errors;
	c.lost = d->lost;
	c.reopened = d->reopened;
	c.time_estimated = d->time_estimated;
	return c;
}

FrameFormat V4l2FrameSource::format() const
{
	FrameFormat f;
	if (!cap_)
		return f;
	const bb_v4l2_negotiated *n = bb_v4l2_capture_negotiated(cap_);
	f.width_px = n->width_px;
	f.height_px = n->height_px;
	f.fourcc = n->fourcc;
	f.stride = n->fourcc == BB_CAMERA_FOURCC_MJPG ? 0 : n->bytesperline;
	f.fps_hz = n->interval.num ? (double)n->interval.den / n->interval.num : 0;
	f.dmabuf = n->dmabuf;
	return f;
}

std::string V4l2FrameSource::lastError() const
{
	return cap_ ? std::string(bb_v4l2_capture_error(cap_)) : err_;
}

} // namespace bb::capture
