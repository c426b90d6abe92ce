// SPDX-License-Identifier: MIT
// The camera through service/capture (V4L2 or libcamera): its descriptor is
// polled when it has one, else it is read every 5 ms. A lost stream is the
// capture source's own to recover (as the IMU driver re-initialises its
// chip); a device that is gone (-ENODEV) goes back to the lifecycle.
#include <bb/live/backends.h>

#include <bb/capture/source_factory.h>
#include <bb/time.h>

#include <cerrno>

namespace bb::live {

namespace {

constexpr uint64_t kPollNs = 5 * BB_NS_PER_MS; // sources without a descriptor
constexpr int kMaxFramesPerRead = 8;           // what is ready now, a few frames at most

class CameraBackend : public Backend
{
public:
	CameraBackend(const CameraSensorConfig &c, OpenCamera open_camera) : c_(c), open_camera_(std::move(open_camera)) {}
	~CameraBackend() override { close(); }

	std::string describe() const override { return c_.device; }

	int open(uint64_t, std::string *why) override
	{
		src_ = open_camera_ ? open_camera_(c_, why) : capture::makeFrameSource(c_, 0, why);
		int ret = src_ ? src_->open() : -ENODEV;
		if (ret == 0)
			ret = src_->start();
		if (ret < 0) {
			if (src_)
				*why = src_->lastError();
			src_.reset();
			return ret;
		}
		note_ = src_->lastError(); // a negotiation compromise worth saying
		next_poll_ns_ = 0;
		return 0;
	}

	int fd() const override { return src_ ? src_->fd() : -1; }

	uint64_t due(uint64_t) const override { return src_ && src_->fd() < 0 ? next_poll_ns_ : UINT64_MAX; }

	int read(uint64_t now_ns, const Sink &sink, std::string *note) override
	{
		if (!note_.empty())
			note->swap(note_);
		if (src_->fd() < 0) {
			if (now_ns < next_poll_ns_)
				return 0;
			next_poll_ns_ = now_ns + kPollNs;
		}
		if (src_->state() == capture::SourceState::kLost) {
			if (src_->recover(now_ns) == 0)
				*note = c_.device + " is back";
			return 0;
		}
		int count = 0;
		for (int k = 0; k < kMaxFramesPerRead; k++) {
			capture::Frame f;
			const int ret = src_->next(&f, 0);
			if (ret == -ENODEV)
				return -ENODEV;
			if (ret < 0)
				break;
			Reading r;
			r.kind = ingest::InputKind::kFrame;
			r.t_ns = f.frame.hdr.t_meas_ns;
			r.frame = &f;
			const int sret = sink(r);
			src_->release(f);
			if (sret < 0)
				return sret;
			count++;
		}
		return count;
	}

	void close() override
	{
		if (!src_)
			return;
		last_ = src_->counters();
		state_ = capture::sourceStateName(src_->state());
		src_->stop();
		src_.reset();
	}

	void stats(SourceStats *s) const override
	{
		const capture::SourceCounters c = src_ ? src_->counters() : last_;
		s->drops = c.drops;
		s->lost = c.lost;
		s->state = src_ ? capture::sourceStateName(src_->state()) : state_;
	}

private:
	CameraSensorConfig c_;
	OpenCamera open_camera_;
	std::unique_ptr<capture::FrameSource> src_;
	uint64_t next_poll_ns_ = 0;
	std::string note_, state_;
	capture::SourceCounters last_{};
};

} // namespace

std::unique_ptr<Backend> makeCameraBackend(const CameraSensorConfig &c, OpenCamera open_camera)
{
	return std::make_unique<CameraBackend>(c, std::move(open_camera));
}

} // namespace bb::live
