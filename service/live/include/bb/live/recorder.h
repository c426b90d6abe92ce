// SPDX-License-Identifier: MIT
// The recorder: reads every configured live source (serial ports, UDP, the
// IMU's FIFO, the camera) through one SourcePoller and writes what it read,
// raw and timestamped, to an MCAP file. `bridgebox record` runs it; tests
// run it in a thread against pseudo-terminals, the register model of the
// IMU and the fake V4L2 device.
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/config/config_types.h>
#include <bb/i2c_bus.h>
#include <bb/live/backends.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace bb::live {

// What the recorder has done so far, for a test (or a status page) watching
// it from another thread: tests wait for these instead of sleeping.
struct RecordProgress {
	std::atomic<uint64_t> passes{0};        // poll-loop passes completed
	std::atomic<uint64_t> messages{0};      // messages written
	std::atomic<uint64_t> serial_bytes{0};  // serial bytes written
	std::atomic<uint32_t> ports_open{0};    // serial ports open at the last pass
	std::atomic<uint64_t> open_failures{0}; // serial open attempts that failed
};

struct RecordOptions {
	std::string out_path;
	std::string config_path;      // for relative file-source paths and the bb.config record
	double duration_s = 0.0;      // 0: until stopped (or until every file source ended)
	uint64_t reopen_interval_ns = 1000000000; // retry a vanished device this often
	// How the IMU's bus and the camera are opened; tests put models here.
	OpenImuBus open_imu_bus;
	OpenCamera open_camera;
	std::string version = "bridgebox"; // the program's, for the file's header
	RecordProgress *progress = nullptr; // updated once a pass when set
};

struct ImuStats {
	bool configured = false;
	uint64_t bursts = 0, bytes = 0, samples = 0, samples_lost = 0, bus_errors = 0;
	std::string state; // the driver's state at the end: OK, RETRYING, REINIT, FAILED
};

struct CameraStats {
	bool configured = false;
	uint64_t frames = 0, drops = 0, bytes = 0, encode_errors = 0, lost = 0;
	std::string state;
};

struct PortStats {
	std::string name;
	uint64_t bytes = 0;
	uint64_t reads = 0;
	uint64_t reopens = 0;     // times the device came back after vanishing
	uint64_t open_failures = 0;
	bool is_file = false;
	// What the input layer made of the bytes (as `replay` will count them).
	uint64_t sentences = 0, decoded = 0, rejected = 0, fixes = 0;
};

struct RecordResult {
	std::vector<PortStats> ports;
	ImuStats imu;
	CameraStats camera;
	uint64_t messages = 0;
};

// Record until *stop becomes true, the duration elapses, or every source is
// a file that has been read to its end. Returns 0, or -errno when the output
// cannot be written (then `log` says why). A device that cannot be opened or
// vanishes is not an error: it is retried and counted.
int runRecorder(const Config &cfg, const RecordOptions &opts, const std::atomic<bool> *stop,
		RecordResult *result, std::ostream &log);

} // namespace bb::live
