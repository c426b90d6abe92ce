// SPDX-License-Identifier: MIT
// The one device lifecycle of every live source, for `run` and `record`
// alike: open when due; a failed open is counted, logged once and retried
// every reopen interval; a device that vanishes is closed, counted and
// reopened the same way; a file source that ends is finished. A back end
// never retries by itself (before this, `run` retried the IMU leaking the
// bus descriptor while `record` gave up).
#pragma once

#include <bb/live/source.h>

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

namespace bb::live {

struct LifecycleOptions {
	uint64_t reopen_interval_ns = 1000000000;
	std::string log_prefix = "record: "; // "run: " in `bridgebox run`
};

class LiveSource
{
public:
	LiveSource(std::string name, ingest::InputKind kind, uint16_t port, std::unique_ptr<Backend> backend,
		   const LifecycleOptions &o);
	~LiveSource();
	LiveSource(const LiveSource &) = delete;
	LiveSource &operator=(const LiveSource &) = delete;

	// Open when due. Returns the descriptor to poll, or -1.
	int prepare(uint64_t now_ns, std::ostream &log);
	// When read() has something to do without a readable descriptor (the
	// next open attempt, a paced file, the IMU's schedule); UINT64_MAX never.
	uint64_t due(uint64_t now_ns) const;
	// Read what is there into `sink`. Returns the readings delivered, or
	// the sink's -errno; a vanished device or an ended file is handled here.
	int read(uint64_t now_ns, const Sink &sink, std::ostream &log);

	bool isOpen() const { return state_ == State::kOpen; }
	bool finished() const { return state_ == State::kFinished; }
	ingest::InputKind kind() const { return kind_; }
	uint16_t port() const { return port_; }
	const std::string &name() const { return name_; }
	SourceStats stats() const;

private:
	enum class State { kClosed, kOpen, kFinished };
	void scheduleReopen(uint64_t now_ns);

	std::string name_;
	ingest::InputKind kind_;
	uint16_t port_;
	std::unique_ptr<Backend> b_;
	LifecycleOptions o_;
	State state_ = State::kClosed;
	bool ever_opened_ = false;
	uint64_t next_open_ns_ = 0;
	SourceStats s_;
};

} // namespace bb::live
