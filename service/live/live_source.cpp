// SPDX-License-Identifier: MIT
#include <bb/live/live_source.h>

#include <bb/time.h>

#include <cerrno>

namespace bb::live {

LiveSource::LiveSource(std::string name, ingest::InputKind kind, uint16_t port, std::unique_ptr<Backend> backend,
		       const LifecycleOptions &o)
	: name_(std::move(name)), kind_(kind), port_(port), b_(std::move(backend)), o_(o)
{
	s_.name = name_;
}

LiveSource::~LiveSource()
{
	if (state_ == State::kOpen)
		b_->close();
}

void LiveSource::scheduleReopen(uint64_t now_ns)
{
	state_ = State::kClosed;
	next_open_ns_ = now_ns + o_.reopen_interval_ns;
}

int LiveSource::prepare(uint64_t now_ns, std::ostream &log)
{
	if (state_ == State::kClosed && now_ns >= next_open_ns_) {
		std::string why;
		if (b_->open(now_ns, &why) < 0) {
			// Said once; the counter tells how often it was tried since.
			if (s_.open_failures++ == 0)
				log << o_.log_prefix << name_ << ": cannot open " << b_->describe() << ": " << why
				    << " (retrying every " << o_.reopen_interval_ns / BB_NS_PER_MS << " ms)\n";
			scheduleReopen(now_ns);
		} else {
			state_ = State::kOpen;
			s_.is_file = b_->isFile();
			if (ever_opened_)
				s_.reopens++;
			if (ever_opened_ || s_.open_failures)
				log << o_.log_prefix << name_ << ": " << b_->describe() << " is open\n";
			ever_opened_ = true;
		}
	}
	return state_ == State::kOpen ? b_->fd() : -1;
}

uint64_t LiveSource::due(uint64_t now_ns) const
{
	switch (state_) {
	case State::kClosed:
		return next_open_ns_;
	case State::kOpen:
		return b_->due(now_ns);
	default:
		return UINT64_MAX;
	}
}

int LiveSource::read(uint64_t now_ns, const Sink &sink, std::ostream &log)
{
	if (state_ != State::kOpen)
		return 0;
	// The sink's error is told apart from the back end's own codes here.
	int sink_err = 0;
	const Sink counted = [&](const Reading &r) {
		s_.reads++;
		s_.bytes += r.len;
		const int ret = sink(r);
		if (ret < 0)
			sink_err = ret;
		return ret;
	};
	std::string note;
	const int n = b_->read(now_ns, counted, &note);
	if (!note.empty())
		log << o_.log_prefix << name_ << ": " << note << "\n";
	if (sink_err < 0)
		return sink_err;
	if (n == -ENODEV) {
		b_->close();
		s_.vanished++;
		log << o_.log_prefix << name_ << ": " << b_->describe() << " vanished; reopening\n";
		scheduleReopen(now_ns);
		return 0;
	}
	if (n == -ENODATA) { // a file source read to its end
		b_->close();
		state_ = State::kFinished;
		return 0;
	}
	return n < 0 ? 0 : n;
}

SourceStats LiveSource::stats() const
{
	SourceStats s = s_;
	s.open = state_ == State::kOpen;
	s.finished = state_ == State::kFinished;
	b_->stats(&s);
	return s;
}

} // namespace bb::live
