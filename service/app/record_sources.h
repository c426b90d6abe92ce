// SPDX-License-Identifier: MIT
// The recorder's IMU and camera inputs: each opens its device through the
// driver, reads when due, writes the raw bytes (IMU FIFO bursts) or the
// encoded frames to the recording, and keeps retrying a device that is
// missing or fails, without stopping the other inputs.
#pragma once

#include "imu_polling.h"
#include "recorder.h"

#include <bb/capture/frame_codec.h>
#include <bb/imu.h>
#include <bb/log/mcap_writer.h>

#include <memory>
#include <ostream>
#include <vector>

namespace bb::app {

class ImuRecorder
{
public:
	~ImuRecorder();
	// Adds the channel; the bus is opened on the first step. -errno if the
	// channel cannot be added.
	int setup(const Config &cfg, const RecordOptions &opts, mcap::Writer &w, std::ostream &log);
	// Read if due at now; returns -errno only for a failed write.
	int step(uint64_t now_ns, mcap::Writer &w, RecordResult *r, std::ostream &log);
	// When to call step() next (CLOCK_MONOTONIC); UINT64_MAX when not configured.
	uint64_t nextDue() const { return configured_ ? next_ns_ : UINT64_MAX; }
	void finish(RecordResult *r);

private:
	void openBus(uint64_t now_ns, std::ostream &log);

	bool configured_ = false;
	RecordOptions opts_;
	std::string path_;
	uint8_t address_ = 0;
	bb_imu_params params_{};
	const bb_imu_chip *chip_ = nullptr;
	bb_i2c_bus bus_{};
	bool bus_open_ = false;
	bb_imu *imu_ = nullptr;
	uint16_t channel_ = 0;
	uint64_t next_ns_ = 0;
	ImuPollSchedule schedule_;
	int last_state_ = -1;
	uint64_t open_failures_ = 0;
	std::vector<bb_imu_sample> samples_;
	std::unique_ptr<bb_imu_burst> burst_;
};

class CameraRecorder
{
public:
	int setup(const Config &cfg, const RecordOptions &opts, mcap::Writer &w, std::ostream &log);
	// A descriptor to poll, or -1 (none configured, not open, or no fd).
	int fd() const;
	int step(uint64_t now_ns, mcap::Writer &w, RecordResult *r, std::ostream &log);
	uint64_t nextDue() const;
	void finish(RecordResult *r);

private:
	bool configured_ = false;
	bool record_ = true;
	CameraSensorConfig cfg_;
	RecordOptions opts_;
	std::unique_ptr<capture::FrameSource> src_;
	std::unique_ptr<capture::FrameEncoder> enc_;
	bool started_ = false;
	uint64_t next_open_ns_ = 0;
	uint64_t next_poll_ns_ = 0; // sources without a descriptor are polled
	uint64_t open_failures_ = 0;
	uint16_t channel_ = 0;
	std::vector<uint8_t> msg_;
	CameraStats stats_;
};

} // namespace bb::app
