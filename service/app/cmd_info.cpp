// SPDX-License-Identifier: MIT
// bridgebox info FILE.mcap: what a recording holds, read sequentially so that
// a truncated file (power loss) is described up to its last complete message.
#include "cli.h"

#include <bb/err.h>
#include <bb/log/recording_scan.h>

#include <cstdio>
#include <sys/stat.h>

namespace bb::app {

namespace {

void printMetadataLine(const std::string &name, const std::map<std::string, std::string> &kv)
{
	std::printf("  %s:", name.c_str());
	for (const auto &[k, v] : kv) {
		// Long values (a whole config file) are summarised, not dumped.
		if (v.size() > 60 || v.find('\n') != std::string::npos)
			std::printf(" %s=<%zu bytes>", k.c_str(), v.size());
		else
			std::printf(" %s=%s", k.c_str(), v.c_str());
	}
	std::printf("\n");
}

} // namespace

int cmdInfo(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox info FILE.mcap\n\n"
		"List a recording's channels (topic, encoding, metadata), the number of\n"
		"messages and bytes on each, its time span and its metadata records.\n"
		"A file cut off mid-write is read up to its last complete message and\n"
		"reported as truncated; damage (CRC errors, corrupt records) is passed\n"
		"over and listed. Exit status: 0 clean, 1 damaged, 2 nothing readable.\n";
	if (wantsHelp(argc, argv) || argc != 2)
		return usage(kUsage, wantsHelp(argc, argv));
	const std::string path = argv[1];
	mcap::Reader reader;
	int ret = mcap::openRecording(reader, path, "info");
	if (ret < 0)
		return kExitBadInput;
	mcap::RecordingScan scan;
	ret = mcap::scanRecording(reader, &scan);

	struct stat st {};
	stat(path.c_str(), &st);
	std::printf("file: %s (%lld bytes)\n", path.c_str(), (long long)st.st_size);
	std::printf("profile: %s\n", reader.profile().c_str());
	std::printf("state: %s\n", mcap::recordingState(reader));
	std::printf("messages: %llu\n", (unsigned long long)scan.messages);
	std::printf("duration_s: %s\n",
		    mcap::formatSeconds(scan.last_log_time_ns - scan.first_log_time_ns).c_str());
	std::printf("channels:\n");
	for (const auto &[id, ch] : reader.channels()) {
		const mcap::ChannelTally t = scan.per_channel.count(id) ? scan.per_channel[id] : mcap::ChannelTally{};
		std::printf("  [%u] %s (%s): %llu messages, %llu bytes", id, ch.topic.c_str(),
			    ch.message_encoding.c_str(), (unsigned long long)t.messages,
			    (unsigned long long)t.bytes);
		if (t.messages)
			std::printf(", %s..%s s",
				    mcap::formatSeconds(t.first_log_time_ns - scan.first_log_time_ns).c_str(),
				    mcap::formatSeconds(t.last_log_time_ns - scan.first_log_time_ns).c_str());
		if (t.out_of_order)
			std::printf(", %llu out of order", (unsigned long long)t.out_of_order);
		std::printf("\n");
		for (const auto &[k, v] : ch.metadata)
			std::printf("      %s=%s\n", k.c_str(), v.c_str());
	}
	std::printf("metadata:\n");
	for (const auto &[name, kv] : reader.metadata())
		printMetadataLine(name, kv);
	mcap::printDamage(stdout, reader);
	if (ret < 0)
		std::fprintf(stderr, "bridgebox info: %s: read error: %s\n", path.c_str(), bb_strerror(ret));
	return mcap::recordingExitCode(reader, scan.messages, ret);
}

} // namespace bb::app
