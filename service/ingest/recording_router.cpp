// SPDX-License-Identifier: MIT
#include <bb/ingest/recording_router.h>

#include <bb/config/config.h>
#include <bb/log/channels.h>

#include <cerrno>
#include <cstdlib>

namespace bb::ingest {

namespace {

std::string metaValue(const mcap::Channel &ch, const char *key)
{
	const auto it = ch.metadata.find(key);
	return it == ch.metadata.end() ? std::string() : it->second;
}

bool isSensorEncoding(const std::string &e)
{
	return e == rec::kSerialEncoding || e == rec::kUdpEncoding || e == rec::kImuFifoEncoding ||
	       e == rec::kFrameEncoding;
}

} // namespace

RecordingRouter::Route RecordingRouter::resolve(const mcap::Channel &ch)
{
	Route r;
	const std::string &e = ch.message_encoding;
	const std::string input = metaValue(ch, kInputMetadataKey);
	std::string why;
	if (e == rec::kSerialEncoding || e == rec::kUdpEncoding) {
		const bool serial = e == rec::kSerialEncoding;
		r.proto.kind = serial ? InputKind::kSerial : InputKind::kUdp;
		if (input.empty())
			why = "no 'input' metadata names its port";
		bool found = false;
		const size_t n = serial ? cfg_.sensors.serial.size() : cfg_.sensors.udp.size();
		for (size_t i = 0; i < n && !found && !input.empty(); i++) {
			const std::string &name = serial ? cfg_.sensors.serial[i].name : cfg_.sensors.udp[i].name;
			if (name == input) {
				r.proto.port = (uint16_t)i;
				found = true;
			}
		}
		if (!found && why.empty())
			why = "port '" + input + "' is not in the recording's configuration";
		r.ok = found;
	} else if (e == rec::kImuFifoEncoding) {
		r.proto.kind = InputKind::kImu;
		r.ok = !have_imu_ && cfg_.sensors.imu.enabled;
		why = have_imu_ ? "a second IMU (the box fuses one)" : "the IMU is disabled in the recording's configuration";
		have_imu_ = have_imu_ || r.ok;
	} else if (e == rec::kFrameEncoding) {
		r.proto.kind = InputKind::kFrame;
		r.ok = !have_camera_;
		why = "a second camera (the overlay draws on the first)";
		have_camera_ = true;
	} else if (e == kTickEncoding) {
		r.proto.kind = InputKind::kTick;
		r.ok = true;
	} else if (e == kBlankFrameEncoding) {
		r.proto.kind = InputKind::kBlankFrame;
		r.ok = true;
	} else {
		return r; // truth, or another tool's channel: not an input of the box
	}
	if (!r.ok)
		unrouted_[ch.id] = {ch.topic, why, 0};
	return r;
}

bool RecordingRouter::route(const mcap::Message &m, const std::map<uint16_t, mcap::Channel> &channels, RawInput *out)
{
	auto it = routes_.find(m.channel_id);
	if (it == routes_.end()) {
		const auto ch = channels.find(m.channel_id);
		if (ch == channels.end())
			return false; // a message before its channel: not ours to guess
		it = routes_.emplace(m.channel_id, resolve(ch->second)).first;
	}
	if (!it->second.ok) {
		auto u = unrouted_.find(m.channel_id);
		if (u != unrouted_.end())
			u->second.messages++;
		return false;
	}
	*out = it->second.proto;
	out->t_ns = m.log_time_ns;
	out->t_publish_ns = m.publish_time_ns;
	out->data = m.data.data();
	out->len = m.data.size();
	return true;
}

bool RecordingRouter::routeOf(uint16_t channel_id, RawInput *proto) const
{
	const auto it = routes_.find(channel_id);
	if (it == routes_.end() || !it->second.ok)
		return false;
	*proto = it->second.proto;
	return true;
}

int recordedConfig(const std::vector<std::pair<std::string, mcap::KeyValues>> &metadata, Config *cfg,
		   std::string *why)
{
	const std::string *yaml = nullptr;
	for (const auto &[name, kv] : metadata) {
		const auto y = kv.find("yaml");
		if (name == rec::kConfigMetadata && y != kv.end())
			yaml = &y->second; // the last one: a reload in `run` records the new config
	}
	if (!yaml) {
		*why = "the recording has no bb.config metadata (which ports, lever arms, noise)";
		return -ENOENT;
	}
	std::vector<ConfigError> errors;
	if (loadConfigString(*yaml, "(recorded bb.config)", *cfg, errors) < 0) {
		*why = "its bb.config does not load: " + (errors.empty() ? std::string("?") : errors[0].format());
		return -EINVAL;
	}
	return 0;
}

Config configFromChannels(const std::map<uint16_t, mcap::Channel> &channels)
{
	Config cfg;
	cfg.sensors.serial.clear();
	cfg.sensors.udp.clear();
	for (const auto &[id, ch] : channels) {
		const std::string input = metaValue(ch, kInputMetadataKey);
		if (input.empty() || !isSensorEncoding(ch.message_encoding))
			continue;
		const std::string baud = metaValue(ch, "baud_bd"), latency = metaValue(ch, "latency_ms");
		if (ch.message_encoding == rec::kSerialEncoding) {
			SerialPortConfig p;
			p.name = input;
			if (!baud.empty())
				p.baud_bd = std::atoi(baud.c_str());
			if (!latency.empty())
				p.latency_ms = std::atoi(latency.c_str());
			cfg.sensors.serial.push_back(p);
		} else if (ch.message_encoding == rec::kUdpEncoding) {
			UdpInputConfig u;
			u.name = input;
			if (!latency.empty())
				u.latency_ms = std::atoi(latency.c_str());
			cfg.sensors.udp.push_back(u);
		}
	}
	for (const auto &[id, ch] : channels) {
		if (ch.message_encoding != rec::kImuFifoEncoding)
			continue;
		// The FIFO's scale follows the ranges the chip was programmed with.
		cfg.sensors.imu.enabled = true;
		const std::string odr = metaValue(ch, "odr_hz"), ag = metaValue(ch, "accel_range_g"),
				  gd = metaValue(ch, "gyro_range_dps");
		if (!odr.empty())
			cfg.sensors.imu.odr_hz = std::atoi(odr.c_str());
		if (!ag.empty())
			cfg.sensors.imu.accel_range_g = std::atoi(ag.c_str());
		if (!gd.empty())
			cfg.sensors.imu.gyro_range_dps = std::atoi(gd.c_str());
		break;
	}
	return cfg;
}

} // namespace bb::ingest
