// SPDX-License-Identifier: MIT
// bridgebox replay FILE.mcap: feeds a recording's raw channels through the
// same parsing code as live data, as fast as possible or at recorded speed.
// The summary on stdout depends only on the recording (a golden for tests);
// wall-clock figures go to stderr.
#include "cli.h"
#include "recording_scan.h"
#include "channel_decoder.h"
#include "fusion_report.h"
#include "fusion_replay.h"
#include "replay_out.h"

#include <bb/err.h>
#include <bb/log/channels.h>
#include <bb/time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <getopt.h>
#include <iostream>
#include <map>
#include <memory>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox replay [--speed max|recorded] [--rate FACTOR] [--report DIR]\n"
	"                        [--out DIR [--still-every S] [--palette day|dusk|night]] FILE.mcap\n\n"
	"Run a recording's raw sensor data through the drivers' parsing code and\n"
	"print what was read, per channel.\n\n"
	"  --speed max       as fast as possible (default)\n"
	"  --speed recorded  at the pace the data was recorded\n"
	"  --rate FACTOR     recorded pace times FACTOR (implies --speed recorded)\n"
	"  --report DIR      also run the fusion filter; for a simulated voyage write its\n"
	"                    errors against the ground truth to DIR (plots, summary.json/.md)\n"
	"  --settle S        leave the first S seconds out of the 'settled' figures (60)\n"
	"  --out DIR         run the whole pipeline (fusion, targets, overlay, render) and write\n"
	"                    what the monitor would have shown: DIR/overlay.mp4, stills, summary.txt\n"
	"  --still-every S   a PNG still every S seconds of the voyage (30)\n"
	"  --palette P       day, dusk or night instead of the recording's\n";

// Sleep until the recording's log time `t_ns` is due on the wall clock.
void pace(uint64_t t_ns, uint64_t t0_log_ns, uint64_t t0_wall_ns, double rate)
{
	const uint64_t due = t0_wall_ns + (uint64_t)((double)(t_ns - t0_log_ns) / rate);
	struct timespec ts;
	ts.tv_sec = (time_t)(due / BB_NS_PER_S);
	ts.tv_nsec = (long)(due % BB_NS_PER_S);
	while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
	}
}

} // namespace

int cmdReplay(int argc, char **argv)
{
	static const option opts[] = {
		{"speed", required_argument, nullptr, 's'},
		{"rate", required_argument, nullptr, 'r'},
		{"report", required_argument, nullptr, 'R'},
		{"settle", required_argument, nullptr, 'S'},
		{"out", required_argument, nullptr, 'O'},
		{"still-every", required_argument, nullptr, 'E'},
		{"palette", required_argument, nullptr, 'P'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	double rate = 0.0; // 0: as fast as possible
	std::string report_dir;
	ReplayOutOptions out_opts;
	double settle_s = 60.0;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "h", opts, nullptr)) != -1) {
		switch (c) {
		case 's':
			if (!std::strcmp(optarg, "max")) {
				rate = 0.0;
			} else if (!std::strcmp(optarg, "recorded")) {
				rate = 1.0;
			} else {
				std::fprintf(stderr, "bridgebox replay: --speed: '%s' is not max or recorded\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'r':
			if (!parseSeconds(optarg, &rate) || rate <= 0.0) {
				std::fprintf(stderr, "bridgebox replay: --rate: '%s' is not a positive number\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'R':
			report_dir = optarg;
			break;
		case 'O':
			out_opts.dir = optarg;
			break;
		case 'E':
			if (!parseSeconds(optarg, &out_opts.still_every_s) || out_opts.still_every_s <= 0) {
				std::fprintf(stderr, "bridgebox replay: --still-every: '%s' is not a time in seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'P':
			out_opts.palette = !std::strcmp(optarg, "day") ? 0 : !std::strcmp(optarg, "dusk") ? 1
					   : !std::strcmp(optarg, "night")                             ? 2
												       : -2;
			if (out_opts.palette == -2) {
				std::fprintf(stderr, "bridgebox replay: --palette: '%s' is not day, dusk or night\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'S':
			if (!parseSeconds(optarg, &settle_s) || settle_s < 0.0) {
				std::fprintf(stderr, "bridgebox replay: --settle: '%s' is not a time in seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (optind + 1 != argc)
		return usage(kUsage, false);
	const std::string path = argv[optind];
	mcap::Reader reader;
	int ret = openRecording(reader, path, "replay");
	if (ret < 0)
		return kExitBadInput;

	if (!out_opts.dir.empty()) {
		// The whole pipeline: a pass of its own over the recording.
		ret = replayToOutput(reader, path, out_opts, std::cerr);
		if (ret < 0)
			return ret == -EINVAL ? kExitBadInput : kExitFailure;
		std::printf("replay: %s -> %s/overlay.mp4, %s/summary.txt\n", path.c_str(), out_opts.dir.c_str(),
			    out_opts.dir.c_str());
		return kExitOk;
	}
	std::unique_ptr<FusionReplay> fusion;
	if (!report_dir.empty()) {
		fusion = std::make_unique<FusionReplay>();
		std::string why;
		if (!fusion->init(reader, &why)) {
			std::fprintf(stderr, "bridgebox replay: %s: cannot run the filter: %s\n", path.c_str(), why.c_str());
			return kExitBadInput;
		}
	}
	std::map<uint16_t, ChannelDecoder> serial;
	uint64_t t0_log = 0, skipped = 0;
	bool first = true;
	const uint64_t t0_wall = bb_time_monotonic_ns();
	RecordingScan scan;
	ret = scanRecording(reader, &scan, [&](const mcap::Message &m) {
		if (first) {
			t0_log = m.log_time_ns;
			first = false;
		}
		if (rate > 0.0 && m.log_time_ns > t0_log)
			pace(m.log_time_ns, t0_log, t0_wall, rate);
		if (fusion)
			fusion->onMessage(m);
		const auto ch = reader.channels().find(m.channel_id);
		if (ch != reader.channels().end() && (ch->second.message_encoding == rec::kSerialEncoding ||
						      ch->second.message_encoding == rec::kUdpEncoding))
			serial[m.channel_id].feed(m.data.data(), m.data.size(), m.log_time_ns);
		else
			skipped++;
	});
	const uint64_t wall_ns = bb_time_monotonic_ns() - t0_wall;

	std::printf("replay: %s (%s)\n", path.c_str(), reader.truncated() ? "TRUNCATED" : "complete");
	std::printf("messages: %llu over %s s of log time\n", (unsigned long long)scan.messages,
		    formatSeconds(scan.last_log_time_ns - scan.first_log_time_ns).c_str());
	for (const auto &[id, d] : serial) {
		const ChannelTally &ct = scan.per_channel[id];
		const bb_nmea_counters &c = d.nmea();
		std::printf("%s: %llu bytes in %llu reads, %llu sentences framed, %llu decoded\n",
			    reader.channels().at(id).topic.c_str(), (unsigned long long)ct.bytes,
			    (unsigned long long)ct.messages, (unsigned long long)c.sentences_ok,
			    (unsigned long long)c.decoded);
		std::printf("  rejected: %llu bad checksum, %llu too long, %llu bad characters, %llu truncated, "
			    "%llu bad tag block; %llu unknown talker, %llu proprietary, %llu unknown sentence, "
			    "%llu malformed, %llu out of range; %llu bytes between sentences\n",
			    (unsigned long long)c.bad_checksum, (unsigned long long)c.too_long,
			    (unsigned long long)c.bad_characters, (unsigned long long)c.truncated,
			    (unsigned long long)c.bad_tag_block, (unsigned long long)c.unknown_talker,
			    (unsigned long long)c.proprietary, (unsigned long long)c.unknown_sentence,
			    (unsigned long long)c.malformed, (unsigned long long)c.out_of_range,
			    (unsigned long long)c.bytes_discarded);
		for (const auto &[type, n] : d.sentences())
			std::printf("  %-8s %llu\n", type.c_str(), (unsigned long long)n);
		for (const auto &[type, n] : d.aisTypes())
			std::printf("  AIS %-4d %llu\n", type, (unsigned long long)n);
		if (d.aisRejected())
			std::printf("  AIS rejected %llu\n", (unsigned long long)d.aisRejected());
	}
	if (skipped)
		std::printf("other channels: %llu messages not replayed yet\n", (unsigned long long)skipped);
	if (fusion) {
		const FusionReplayResult fr = fusion->finish();
		const fusion::FusionStatus &st = fr.status;
		std::printf("fusion: %llu IMU samples, %llu GNSS fixes (%llu fused, %llu rejected), %llu headings "
			    "(%llu fused, %llu rejected); final %s %s\n",
			    (unsigned long long)fr.imu_samples, (unsigned long long)fr.gnss_fixes,
			    (unsigned long long)st.gnss.fused, (unsigned long long)st.gnss.rejected,
			    (unsigned long long)fr.headings, (unsigned long long)st.heading.fused,
			    (unsigned long long)st.heading.rejected, fusion::modeName(st.mode),
			    fusion::reasonsText(st.reasons).c_str());
		if (!fr.has_truth) {
			std::fprintf(stderr, "bridgebox replay: %s has no ground truth: no error report\n", path.c_str());
		} else if ((ret = writeFusionReport(report_dir, fr, settle_s, std::cerr)) < 0) {
			std::fprintf(stderr, "bridgebox replay: %s: %s\n", report_dir.c_str(), bb_strerror(ret));
			return kExitFailure;
		}
	}
	const double wall_s = (double)wall_ns / 1e9;
	const double log_s = (double)(scan.last_log_time_ns - scan.first_log_time_ns) / 1e9;
	std::fprintf(stderr, "replayed %.3f s of log time in %.3f s of wall time (%.0fx)\n", log_s,
		     wall_s, wall_s > 0 ? log_s / wall_s : 0.0);
	if (ret < 0) {
		std::fprintf(stderr, "bridgebox replay: %s: read error: %s\n", path.c_str(), bb_strerror(ret));
		return kExitFailure;
	}
	return kExitOk;
}

} // namespace bb::app
