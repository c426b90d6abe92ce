// SPDX-License-Identifier: MIT
#include <bb/live/input_threads.h>

#include <bb/live/source_poller.h>

#include <sstream>

namespace bb::live {

namespace {

// An input thread's longest wait, so that stop() is seen this soon.
constexpr int kMaxWaitMs = 100;

} // namespace

InputThreads::InputThreads(const Config &cfg, const SourceOptions &o, std::ostream &log) : log_(log)
{
	std::ostringstream setup;
	sources_ = sourcesFromConfig(cfg, o, setup);
	log_ << setup.str();
	camera_configured_ = liveCamera(cfg.sensors.camera);
}

InputThreads::~InputThreads()
{
	stop();
}

void InputThreads::start()
{
	for (const std::unique_ptr<LiveSource> &s : sources_)
		threads_.emplace_back(&InputThreads::sourceThread, this, s.get());
}

void InputThreads::stop()
{
	stop_ = true;
	not_full_.notify_all();
	for (std::thread &t : threads_)
		if (t.joinable())
			t.join();
	threads_.clear();
}

void InputThreads::push(InputItem &&item)
{
	std::unique_lock<std::mutex> l(m_);
	if (q_.size() >= kCapacity) {
		c_.producer_waits++;
		not_full_.wait(l, [&] { return q_.size() < kCapacity || stop_; });
	}
	q_.push_back(std::move(item));
	c_.items++;
	not_empty_.notify_one();
}

void InputThreads::putFrame(const capture::Frame &f)
{
	CameraFrameCopy copy;
	copy.frame = f;
	const uint8_t *px = static_cast<const uint8_t *>(f.frame.cpu);
	copy.pixels.assign(px, px + f.frame.bytes);
	std::lock_guard<std::mutex> l(m_);
	c_.frames++;
	if (have_frame_)
		c_.frames_dropped++; // the pipeline is behind: shed the older frame
	frame_ = std::move(copy);
	have_frame_ = true;
	not_empty_.notify_one();
}

std::vector<InputItem> InputThreads::take(int timeout_ms)
{
	std::unique_lock<std::mutex> l(m_);
	not_empty_.wait_for(l, std::chrono::milliseconds(timeout_ms), [&] { return !q_.empty() || have_frame_; });
	std::vector<InputItem> out(std::make_move_iterator(q_.begin()), std::make_move_iterator(q_.end()));
	q_.clear();
	not_full_.notify_all();
	return out;
}

bool InputThreads::takeFrame(CameraFrameCopy *out)
{
	std::lock_guard<std::mutex> l(m_);
	if (!have_frame_)
		return false;
	std::swap(*out, frame_);
	out->frame.frame.cpu = out->pixels.data();
	have_frame_ = false;
	return true;
}

InputCounters InputThreads::counters()
{
	std::lock_guard<std::mutex> l(m_);
	return c_;
}

void InputThreads::sourceThread(LiveSource *s)
{
	SourcePoller poller;
	poller.add(s);
	std::ostringstream local; // the shared log is written under its lock
	const Sink sink = [this](const Reading &r) {
		if (r.frame)
			putFrame(*r.frame);
		else
			push({r.kind, r.port, r.t_ns, std::vector<uint8_t>(r.data, r.data + r.len)});
		return 0;
	};
	while (!stop_ && !poller.allFinished()) { // a file source ends its thread
		poller.pass(kMaxWaitMs, sink, local);
		if (!local.str().empty()) {
			std::lock_guard<std::mutex> l(log_mutex_);
			log_ << local.str();
			local.str("");
		}
	}
}

} // namespace bb::live
