// SPDX-License-Identifier: MIT
#include <bb/live/source_poller.h>

#include <bb/time.h>

#include <algorithm>
#include <poll.h>

namespace bb::live {

int SourcePoller::pass(int max_wait_ms, const Sink &sink, std::ostream &log)
{
	uint64_t now = bb_time_monotonic_ns();
	std::vector<pollfd> fds;
	int timeout_ms = max_wait_ms;
	for (LiveSource *s : sources_) {
		const int fd = s->prepare(now, log);
		if (fd >= 0)
			fds.push_back({fd, POLLIN, 0});
		const uint64_t due = s->due(now);
		if (due != UINT64_MAX)
			timeout_ms = std::min<int>(timeout_ms, due > now ? (int)((due - now) / BB_NS_PER_MS) : 0);
	}
	// Every wait is bounded (house style §4.4.5): max_wait_ms at most.
	poll(fds.data(), fds.size(), timeout_ms);
	now = bb_time_monotonic_ns();
	for (LiveSource *s : sources_) {
		const int ret = s->read(now, sink, log);
		if (ret < 0)
			return ret;
	}
	return 0;
}

bool SourcePoller::allFinished() const
{
	return !sources_.empty() &&
	       std::all_of(sources_.begin(), sources_.end(), [](const LiveSource *s) { return s->finished(); });
}

} // namespace bb::live
