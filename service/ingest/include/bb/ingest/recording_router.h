// SPDX-License-Identifier: MIT
// A recording's channels -> the box's raw inputs. Channels are resolved by
// their message encoding and their metadata (`input`: the configured port's
// name), never by parsing topic names, against the configuration the
// recording was made with. One router serves `replay` (summary, --report,
// --out) and the tests.
#pragma once

#include <bb/config/config_types.h>
#include <bb/ingest/raw_input.h>
#include <bb/log/mcap_format.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bb::ingest {

// Channel encodings of the clock records `run` writes (docs/RECORDING.md).
constexpr const char *kTickEncoding = "bb.clock-tick";
constexpr const char *kBlankFrameEncoding = "bb.blank-frame";
// The channel metadata key naming the configured input a channel carries.
constexpr const char *kInputMetadataKey = "input";

class RecordingRouter
{
public:
	explicit RecordingRouter(const Config &cfg) : cfg_(cfg) {}

	// The raw input message m is, or false (truth, unknown or unroutable
	// channels: see unrouted()). channels: the reader's, as read so far
	// (a channel record always precedes its messages).
	bool route(const mcap::Message &m, const std::map<uint16_t, mcap::Channel> &channels, RawInput *out);

	// The input a channel's messages were routed to (kind and port), once
	// one of its messages was seen.
	bool routeOf(uint16_t channel_id, RawInput *proto) const;

	struct Unrouted {
		std::string topic, why;
		uint64_t messages = 0;
	};
	// Sensor channels that could not be routed, by channel id.
	const std::map<uint16_t, Unrouted> &unrouted() const { return unrouted_; }

private:
	struct Route {
		bool ok = false;
		RawInput proto;
	};
	Route resolve(const mcap::Channel &ch);

	Config cfg_;
	std::map<uint16_t, Route> routes_;
	std::map<uint16_t, Unrouted> unrouted_;
	bool have_imu_ = false, have_camera_ = false;
};

// The configuration a recording was made with (its bb.config metadata).
// Returns 0, -ENOENT (no bb.config record) or -EINVAL (it does not load;
// *why says the first error).
int recordedConfig(const std::vector<std::pair<std::string, mcap::KeyValues>> &metadata, Config *cfg,
		   std::string *why);
// For a recording without bb.config (made by another tool): the default
// configuration with a port for each serial/UDP channel its metadata names
// (baud_bd and latency_ms from the channel metadata where present).
Config configFromChannels(const std::map<uint16_t, mcap::Channel> &channels);

} // namespace bb::ingest
