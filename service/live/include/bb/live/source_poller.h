// SPDX-License-Identifier: MIT
// The one poll model of live sources: a pass opens what is due, waits in
// poll(2) for a descriptor or the earliest due time (never longer than the
// caller's bound), then reads every open source. `record` runs one poller
// over all its sources in one thread; `run` runs one poller per source,
// each in its own thread (input_threads.h), so a slow camera copy cannot
// delay an IMU read.
#pragma once

#include <bb/live/live_source.h>

#include <ostream>
#include <vector>

namespace bb::live {

class SourcePoller
{
public:
	void add(LiveSource *s) { sources_.push_back(s); }
	// One pass. Returns 0, or the first sink error (-errno).
	int pass(int max_wait_ms, const Sink &sink, std::ostream &log);
	// True when there are sources and every one is a file source that ended.
	bool allFinished() const;
	const std::vector<LiveSource *> &sources() const { return sources_; }

private:
	std::vector<LiveSource *> sources_;
};

} // namespace bb::live
