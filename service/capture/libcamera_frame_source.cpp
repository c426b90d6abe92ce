// SPDX-License-Identifier: MIT
// FrameSource over bb/libcamera_capture.h. libcamera reports a vanished
// camera through Camera::disconnected; recovery closes the camera and opens
// it again by id, on the same backoff schedule as the V4L2 driver.
#include <bb/capture/libcamera_frame_source.h>

#include <bb/v4l2_capture.h> // BB_V4L2_RETRY_*_NS: one backoff policy for both

#include <algorithm>
#include <cerrno>
#include <utility>

namespace bb::capture {

LibcameraFrameSource::LibcameraFrameSource(std::string id, const bb_libcamera_config &cfg)
	: id_(std::move(id)), cfg_(cfg), retry_interval_ns_(BB_V4L2_RETRY_MIN_NS)
{
}

LibcameraFrameSource::~LibcameraFrameSource()
{
	closeCamera();
}

void LibcameraFrameSource::closeCamera()
{
	if (!cam_)
		return;
	const struct bb_libcamera_counters *c = bb_libcamera_get_counters(cam_);
	base_.frames += c->frames;
	base_.drops += c->drops;
	base_.errors += c->errors;
	base_.time_estimated += c->time_estimated;
	bb_libcamera_close(cam_);
	cam_ = nullptr;
	held_ = 0;
}

int LibcameraFrameSource::open()
{
	if (cam_)
		return -EBUSY;
	char err[256];
	const int ret = bb_libcamera_open(&cam_, id_.c_str(), &cfg_, err, sizeof(err));
	if (ret < 0) {
		err_ = err;
		return ret;
	}
	err_.clear();
	format_ = FrameFormat{};
	bb_libcamera_format(cam_, &format_.width_px, &format_.height_px, &format_.stride, &format_.fourcc);
	format_.fps_hz = cfg_.fps_hz;
	format_.dmabuf = true;
	if (format_.width_px != cfg_.width_px || format_.height_px != cfg_.height_px)
		err_ = "asked for " + std::to_string(cfg_.width_px) + "x" + std::to_string(cfg_.height_px) +
		       ", pipeline chose " + std::to_string(format_.width_px) + "x" + std::to_string(format_.height_px);
	state_ = SourceState::kReady;
	return 0;
}

int LibcameraFrameSource::start()
{
	if (!cam_ || state_ != SourceState::kReady)
		return -EINVAL;
	const int ret = bb_libcamera_start(cam_);
	if (ret < 0) {
		err_ = bb_libcamera_error(cam_);
		return ret;
	}
	state_ = SourceState::kStreaming;
	return 0;
}

int LibcameraFrameSource::next(Frame *out, int timeout_ms)
{
	if (state_ == SourceState::kLost)
		return -ENODEV;
	if (!cam_ || state_ != SourceState::kStreaming)
		return -EINVAL;
	const int ret = bb_libcamera_dequeue(cam_, timeout_ms, out);
	if (ret == -ENODEV) {
		err_ = bb_libcamera_error(cam_);
		state_ = SourceState::kLost;
		base_.lost++;
		retry_interval_ns_ = BB_V4L2_RETRY_MIN_NS;
		retry_ns_ = 0; // first attempt whenever the caller next asks
		return ret;
	}
	if (ret < 0)
		return ret;
	held_++;
	return 0;
}

int LibcameraFrameSource::release(const Frame &frame)
{
	if (!cam_)
		return -EINVAL;
	const int ret = bb_libcamera_release(cam_, frame.buffer_index);
	if (ret != -EINVAL && held_)
		held_--;
	return state_ == SourceState::kLost ? 0 : ret;
}

void LibcameraFrameSource::stop()
{
	closeCamera();
	state_ = SourceState::kClosed;
}

int LibcameraFrameSource::recover(uint64_t now_ns)
{
	if (state_ != SourceState::kLost)
		return -EINVAL;
	if (now_ns < retry_ns_)
		return -EAGAIN;
	if (held_)
		return -EBUSY;
	closeCamera();
	int ret = open();
	if (ret == 0)
		ret = start();
	if (ret < 0) {
		closeCamera();
		state_ = SourceState::kLost;
		retry_ns_ = now_ns + retry_interval_ns_;
		retry_interval_ns_ = std::min<uint64_t>(retry_interval_ns_ * 2, BB_V4L2_RETRY_MAX_NS);
		return ret;
	}
	base_.reopened++;
	retry_interval_ns_ = BB_V4L2_RETRY_MIN_NS;
	return 0;
}

int LibcameraFrameSource::fd() const
{
	return bb_libcamera_fd(cam_);
}

SourceCounters LibcameraFrameSource::counters() const
{
	SourceCounters c = base_;
	if (cam_) {
		const struct bb_libcamera_counters *d = bb_libcamera_get_counters(cam_);
		c.frames += d->frames;
		c.drops += d->drops;
		c.errors += d->errors;
		c.time_estimated += d->time_estimated;
	}
	return c;
}

} // namespace bb::capture
