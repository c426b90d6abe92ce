// SPDX-License-Identifier: MIT
#include <bb/capture/replay_frame_source.h>

#include <bb/capture/frame_codec.h>
#include <bb/log/channels.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace bb::capture {

namespace {

constexpr const char *kTopicSuffix = "/frames";

// "/camera/<name>/frames" -> true, and *name.
bool cameraName(const std::string &topic, std::string *name)
{
	const std::string prefix = "/camera/";
	const size_t sl = std::strlen(kTopicSuffix);
	if (topic.size() <= prefix.size() + sl || topic.compare(0, prefix.size(), prefix) != 0 ||
	    topic.compare(topic.size() - sl, sl, kTopicSuffix) != 0)
		return false;
	*name = topic.substr(prefix.size(), topic.size() - prefix.size() - sl);
	return name->find('/') == std::string::npos;
}

} // namespace

ReplayFrameSource::ReplayFrameSource(std::string path, std::string camera, uint16_t source)
	: path_(std::move(path)), camera_(std::move(camera)), source_(source)
{
}

ReplayFrameSource::~ReplayFrameSource() = default;

int ReplayFrameSource::open()
{
	if (state_ != SourceState::kClosed)
		return -EBUSY;
	reader_ = std::make_unique<mcap::Reader>();
	const int ret = reader_->open(path_);
	if (ret < 0) {
		err_ = path_ + ": " + (ret == -EBADMSG ? std::string("not an MCAP recording") : std::strerror(-ret));
		reader_.reset();
		return ret;
	}
	err_.clear();
	channel_ = 0;
	topic_.clear();
	have_seq_ = false;
	state_ = SourceState::kReady;
	return 0;
}

int ReplayFrameSource::start()
{
	if (state_ != SourceState::kReady)
		return -EINVAL;
	state_ = SourceState::kStreaming;
	return 0;
}

int ReplayFrameSource::next(Frame *out, int timeout_ms)
{
	(void)timeout_ms; // replay is paced by the caller, never by waiting
	if (state_ == SourceState::kEnded)
		return -ENODATA;
	if (state_ != SourceState::kStreaming || !out)
		return -EINVAL;
	mcap::Message msg;
	for (;;) {
		const int ret = reader_->next(&msg);
		if (ret < 0) {
			err_ = path_ + ": read error: " + std::strerror(-ret);
			state_ = SourceState::kEnded;
			return -ENODATA;
		}
		if (ret == 0) {
			if (!channel_)
				err_ = path_ + ": no frames of camera \"" + camera_ + "\" in the recording";
			state_ = SourceState::kEnded;
			return -ENODATA;
		}
		if (!channel_) {
			const auto it = reader_->channels().find(msg.channel_id);
			std::string name;
			if (it == reader_->channels().end() || it->second.message_encoding != rec::kFrameEncoding ||
			    !cameraName(it->second.topic, &name) || (!camera_.empty() && name != camera_))
				continue;
			channel_ = msg.channel_id;
			topic_ = it->second.topic;
		}
		if (msg.channel_id != channel_)
			continue;

		Frame f;
		if (frameFromMessage(msg.data.data(), msg.data.size(), &f) < 0) {
			counters_.errors++; // a damaged or unknown record: skip it, keep replaying
			continue;
		}
		const uint32_t seq = f.frame.sequence;
		if (have_seq_ && (int32_t)(seq - last_seq_) > 1)
			counters_.drops += seq - last_seq_ - 1;
		have_seq_ = true;
		last_seq_ = seq;

		size_t slot = 0;
		while (slot < held_.size() && held_[slot])
			slot++;
		if (slot == held_.size()) {
			held_.push_back(0);
			slots_.emplace_back();
		}
		// The message moves into the slot (no copy); the reader gets the
		// slot's old vector back, so its allocation is reused.
		const size_t offset = static_cast<const uint8_t *>(f.frame.cpu) - msg.data.data();
		std::vector<uint8_t> &buf = slots_[slot];
		buf.swap(msg.data);
		held_[slot] = 1;

		*out = f;
		out->frame.hdr.t_rx_ns = msg.publish_time_ns;
		out->frame.hdr.source = source_;
		out->frame.hdr.flags = BB_SAMPLE_VALID | BB_SAMPLE_REPLAY;
		out->frame.cpu = buf.data() + offset;
		out->buffer_index = (uint32_t)slot;
		format_.width_px = f.frame.width;
		format_.height_px = f.frame.height;
		format_.fourcc = f.frame.fourcc;
		format_.stride = f.frame.stride;
		counters_.frames++;
		return 0;
	}
}

int ReplayFrameSource::release(const Frame &frame)
{
	if (frame.buffer_index >= held_.size() || !held_[frame.buffer_index])
		return -EINVAL;
	held_[frame.buffer_index] = 0;
	return 0;
}

void ReplayFrameSource::stop()
{
	reader_.reset();
	state_ = SourceState::kClosed;
}

} // namespace bb::capture
