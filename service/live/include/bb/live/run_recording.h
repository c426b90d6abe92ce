// SPDX-License-Identifier: MIT
// The recording of `bridgebox run` (outputs.recording): every raw input the
// pipeline gets, and the camera frames (JPEG, as captured, or raw), into
// DIRECTORY/bridgebox-<UTC>.mcap, the same file `bridgebox record` writes.
// A chunk is closed and synced once a second, so a power cut loses at most
// a second; a clean stop closes the file with its index.
#pragma once

#include <bb/live/input_threads.h>

#include <bb/capture/frame_codec.h>
#include <bb/log/mcap_writer.h>

#include <memory>
#include <ostream>
#include <string>

namespace bb::live {

class RunRecording
{
public:
	// Nothing happens unless cfg.outputs.recording.enabled. Returns 0 or
	// -errno (the file cannot be created: run goes on without recording).
	// `version` is the program's, for the file's header.
	int open(const Config &cfg, const std::string &config_path, const std::string &version, std::ostream &log);
	void item(const InputItem &it);
	// True when the frame was recorded (false: not recording frames).
	bool frame(const CameraFrameCopy &f);
	// A frame drawn without a recorded picture (no camera, or the camera
	// not recorded): its time, so that a replay draws and advances alike.
	void blankFrame(uint64_t t_ns);
	void tick(uint64_t now_ns);
	int close();
	bool active() const { return open_; }
	const std::string &path() const { return path_; }
	uint64_t messages() const { return messages_; }

private:
	void fail(int err);

	bool open_ = false;
	std::string path_;
	mcap::Writer w_;
	std::vector<int> serial_ch_, udp_ch_;
	int imu_ch_ = -1, cam_ch_ = -1, blank_ch_ = -1;
	std::unique_ptr<capture::FrameEncoder> enc_;
	std::vector<uint8_t> msg_;
	uint64_t next_flush_ns_ = 0, messages_ = 0;
	std::ostream *log_ = nullptr;
};

} // namespace bb::live
