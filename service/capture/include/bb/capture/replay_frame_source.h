// SPDX-License-Identifier: MIT
// FrameSource over a recording: the messages of one /camera/<name>/frames
// channel (encoding bb.camera-frame: FrameHeader + payload) in file order,
// with the timestamps they were recorded with (FrameHeader.t_meas_ns and
// t_exposure_start_ns; t_rx_ns = the message's publish time, when the live
// driver received the buffer). Frames are flagged BB_SAMPLE_REPLAY.
//
// Nothing is decoded: a JPEG frame comes out as fourcc MJPG with the JPEG
// bytes at frame.cpu, a raw one in its own fourcc (use FrameDecoder for
// RGB). Replay never sleeps or paces: timeout_ms is ignored and next()
// returns the next recorded frame at once; the caller schedules by
// hdr.t_meas_ns. Sequence gaps in the recording count as drops.
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/log/mcap_reader.h>

#include <memory>
#include <string>
#include <vector>

namespace bb::capture {

class ReplayFrameSource : public FrameSource {
public:
	// camera: the <name> of /camera/<name>/frames; "" = the first camera
	// channel met in the file. source: copied into frame.hdr.source.
	ReplayFrameSource(std::string path, std::string camera = "", uint16_t source = 0);
	~ReplayFrameSource() override;

	const char *kind() const override { return "replay"; }
	// Opens the MCAP file. 0, -EBADMSG (not MCAP) or an open/read -errno.
	int open() override;
	int start() override;
	int next(Frame *out, int timeout_ms) override;
	int release(const Frame &frame) override;
	void stop() override;
	int recover(uint64_t) override { return -EINVAL; }
	SourceState state() const override { return state_; }
	SourceCounters counters() const override { return counters_; }
	// Known after the first frame (a recording has no stream header).
	FrameFormat format() const override { return format_; }
	std::string lastError() const override { return err_; }

	// The topic being replayed ("" until found).
	const std::string &topic() const { return topic_; }

private:
	std::string path_, camera_, topic_;
	uint16_t source_;
	uint16_t channel_ = 0;
	std::unique_ptr<mcap::Reader> reader_;
	SourceState state_ = SourceState::kClosed;
	SourceCounters counters_;
	FrameFormat format_;
	bool have_seq_ = false;
	uint32_t last_seq_ = 0;
	// Whole messages of the frames handed out; a frame's buffer_index is its
	// slot. Slots are reused once released, so a steady consumer allocates
	// little after warm-up.
	std::vector<std::vector<uint8_t>> slots_;
	std::vector<uint8_t> held_;
	std::string err_;
};

} // namespace bb::capture
