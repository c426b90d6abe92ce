// SPDX-License-Identifier: MIT
// The input threads of `bridgebox run`: one per live source (serial port,
// UDP socket, IMU, camera), each a SourcePoller over its one source, so a
// slow source cannot delay another. Sensor data goes into one bounded
// queue in arrival order; producers wait when it is full, so no IMU or NMEA
// byte is ever dropped (a waiting producer is counted). Camera frames go
// into a one-frame mailbox: a frame the pipeline has not taken when the
// next one arrives is dropped and counted (overload sheds frames, never
// sensor data).
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/config/config_types.h>
#include <bb/ingest/raw_input.h>
#include <bb/live/config_sources.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace bb::live {

// A raw input as an input thread read it; the bytes are owned here until
// the main thread has fed and recorded them.
struct InputItem {
	ingest::InputKind kind = ingest::InputKind::kSerial;
	uint16_t port = 0;
	uint64_t t_ns = 0;
	std::vector<uint8_t> bytes;

	ingest::RawInput raw() const
	{
		ingest::RawInput in;
		in.kind = kind;
		in.port = port;
		in.t_ns = t_ns;
		in.data = bytes.data();
		in.len = bytes.size();
		return in;
	}
};

struct CameraFrameCopy {
	capture::Frame frame{};          // frame.cpu points into pixels
	std::vector<uint8_t> pixels;
};

struct InputCounters {
	uint64_t items = 0, producer_waits = 0, frames = 0, frames_dropped = 0;
};

class InputThreads
{
public:
	// The sources of cfg, opened and retried by the shared lifecycle
	// (log lines start "run: ").
	InputThreads(const Config &cfg, const SourceOptions &o, std::ostream &log);
	~InputThreads(); // stops and joins
	void start();
	void stop();
	// Everything queued, waiting up to timeout_ms for the first item.
	std::vector<InputItem> take(int timeout_ms);
	// The newest frame, if one arrived since the last call.
	bool takeFrame(CameraFrameCopy *out);
	InputCounters counters();
	bool hasCamera() const { return camera_configured_; }

private:
	void push(InputItem &&item);
	void putFrame(const capture::Frame &f);
	void sourceThread(LiveSource *s);

	std::vector<std::unique_ptr<LiveSource>> sources_;
	std::ostream &log_;
	std::mutex log_mutex_;
	std::atomic<bool> stop_{false};
	std::vector<std::thread> threads_;
	std::mutex m_;
	std::condition_variable not_empty_, not_full_;
	std::deque<InputItem> q_;
	bool have_frame_ = false;
	CameraFrameCopy frame_;
	InputCounters c_;
	bool camera_configured_ = false;
	static constexpr size_t kCapacity = 20000;
};

} // namespace bb::live
