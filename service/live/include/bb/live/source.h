// SPDX-License-Identifier: MIT
// A live source's ops table: one configured input (a serial port or file
// source, a UDP socket, the IMU on I2C, the camera) as a back end that can
// open, say what to poll, read and close, and nothing more. Retrying,
// counting and logging of opens belong to the one device lifecycle
// (live_source.h) that `bridgebox run` and `bridgebox record` share
// (house style §3.5: a small ops table, one file per back end, a null one).
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/ingest/raw_input.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace bb::live {

// One thing a source read: bytes of a port at their receive time, an IMU
// FIFO burst at its read time, or a camera frame (then data is empty).
struct Reading {
	ingest::InputKind kind = ingest::InputKind::kSerial;
	uint16_t port = 0;      // index among the configured inputs of its kind
	uint64_t t_ns = 0;      // CLOCK_MONOTONIC: t_rx, the burst's t_read, or the frame's t_meas
	const uint8_t *data = nullptr;
	size_t len = 0;
	const capture::Frame *frame = nullptr; // valid only during the sink call
};

// Takes each reading; returns 0, or -errno to stop reading (a failed write).
using Sink = std::function<int(const Reading &)>;

struct SourceStats {
	std::string name;
	bool is_file = false, open = false, finished = false;
	uint64_t reads = 0, bytes = 0;            // readings delivered, bytes in them
	uint64_t open_failures = 0, vanished = 0, reopens = 0;
	// Filled by the back end: IMU samples, lost samples and bus errors;
	// camera drops and losses; the driver's own state ("OK", "STREAMING").
	uint64_t samples = 0, samples_lost = 0, errors = 0, drops = 0, lost = 0;
	std::string state;
};

class Backend
{
public:
	virtual ~Backend() = default;
	// What is opened, for log lines: "/dev/ttyUSB0", "/dev/i2c-1", "0.0.0.0:10110".
	virtual std::string describe() const = 0;
	// 0, or -errno with *why saying what failed. A failed open leaves
	// nothing open (no descriptor, no bus), so that retrying cannot leak.
	virtual int open(uint64_t now_ns, std::string *why) = 0;
	// A descriptor to poll for input, or -1 (then read at due()).
	virtual int fd() const = 0;
	// When to read without a readable descriptor; UINT64_MAX for never.
	virtual uint64_t due(uint64_t now_ns) const = 0;
	// Read what is there now, each reading to `sink`. Returns the number of
	// readings, -ENODEV when the device went away, -ENODATA when a file
	// source has ended, or the sink's error. *note: a line worth logging
	// (a driver state change), if any.
	virtual int read(uint64_t now_ns, const Sink &sink, std::string *note) = 0;
	virtual void close() = 0;
	virtual bool isFile() const { return false; }
	virtual void stats(SourceStats *) const {}
};

} // namespace bb::live
