// SPDX-License-Identifier: MIT
// Reads a whole recording once and tallies it per channel: the shared core of
// `bridgebox info` and the summary that `bridgebox replay` prints.
#pragma once

#include <bb/log/mcap_reader.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>

namespace bb::mcap {

struct ChannelTally {
	uint64_t messages = 0;
	uint64_t bytes = 0;
	uint64_t first_log_time_ns = 0;
	uint64_t last_log_time_ns = 0;
	uint64_t out_of_order = 0; // messages whose log_time is before the previous one
};

struct RecordingScan {
	std::map<uint16_t, ChannelTally> per_channel;
	uint64_t messages = 0;
	uint64_t first_log_time_ns = 0;
	uint64_t last_log_time_ns = 0;
};

// Open a recording; on failure print "bridgebox CMD: PATH: reason" to stderr.
int openRecording(Reader &reader, const std::string &path, const char *cmd);

// Read every message of an open reader in file order, tally it and hand it to
// `each` (if set). Returns 0, or the reader's negative errno.
int scanRecording(Reader &reader, RecordingScan *scan,
		  const std::function<void(const Message &)> &each = {});
// Tally one message.
void tallyMessage(RecordingScan *scan, const Message &m);

// What the reader lost, one line each ("damage: ..."), to `out`; nothing
// for a clean file. Every command that reads a recording prints it.
void printDamage(FILE *out, const Reader &reader);
// "complete", "TRUNCATED" or "DAMAGED".
const char *recordingState(const Reader &reader);
// The exit code of a command that read a recording (docs/RECORDING.md):
// 0 clean, 1 it read a damaged (cut, corrupt) file, 2 nothing was readable.
int recordingExitCode(const Reader &reader, uint64_t messages, int read_ret);

// "12.345" seconds with millisecond precision.
std::string formatSeconds(uint64_t ns);

} // namespace bb::mcap
