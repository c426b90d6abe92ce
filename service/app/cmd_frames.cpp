// SPDX-License-Identifier: MIT
// bridgebox frames FILE.mcap --out DIR: the camera frames of a recording as
// JPEG files (NNNNNN-<camera>.jpg), to look at what a camera saw.
#include "cli.h"

#include <bb/log/channels.h>
#include <bb/log/recording_scan.h>

#include <cstdio>
#include <getopt.h>
#include <sys/stat.h>

namespace bb::app {

int cmdFrames(int argc, char **argv)
{
	static const char kUsage[] = "usage: bridgebox frames FILE.mcap --out DIR [--every N]\n\n"
				     "Write the recording's camera frames (JPEG) to DIR, every Nth frame.\n"
				     "Exit status: 0 clean, 1 the recording was damaged (what was lost is listed),\n"
				     "2 nothing was readable.\n";
	static const option opts[] = {
		{"out", required_argument, nullptr, 'o'},
		{"every", required_argument, nullptr, 'e'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	std::string out;
	double every = 1;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "o:e:h", opts, nullptr)) != -1) {
		if (c == 'o')
			out = optarg;
		else if (c == 'e' && parseSeconds(optarg, &every) && every >= 1)
			continue;
		else
			return usage(kUsage, c == 'h');
	}
	if (out.empty() || optind + 1 != argc)
		return usage(kUsage, false);
	mcap::Reader reader;
	if (mcap::openRecording(reader, argv[optind], "frames") < 0)
		return kExitBadInput;
	mkdir(out.c_str(), 0755);
	mcap::Message m;
	uint64_t written = 0, bad = 0, messages = 0;
	int r;
	while ((r = reader.next(&m)) > 0) {
		messages++;
		const auto ch = reader.channels().find(m.channel_id);
		if (ch == reader.channels().end() || ch->second.message_encoding != rec::kFrameEncoding)
			continue;
		rec::FrameHeader h;
		if (!rec::parseFrameHeader(m.data.data(), m.data.size(), &h) || h.fourcc != rec::fourcc('M', 'J', 'P', 'G')) {
			bad++;
			continue;
		}
		if (h.sequence % (uint64_t)every)
			continue;
		const auto input = ch->second.metadata.find("input");
		const std::string name = input != ch->second.metadata.end() ? input->second : std::to_string(ch->first);
		char path[512];
		std::snprintf(path, sizeof path, "%s/%06u-%s.jpg", out.c_str(), h.sequence, name.c_str());
		FILE *f = std::fopen(path, "wb");
		if (!f) {
			std::perror(path);
			return kExitFailure;
		}
		std::fwrite(m.data.data() + h.header_bytes, 1, m.data.size() - h.header_bytes, f);
		std::fclose(f);
		written++;
	}
	std::printf("wrote %llu frames to %s", (unsigned long long)written, out.c_str());
	if (bad)
		std::printf(" (%llu frame messages unreadable)", (unsigned long long)bad);
	std::printf("\n");
	mcap::printDamage(stdout, reader);
	return mcap::recordingExitCode(reader, messages, r);
}

} // namespace bb::app
