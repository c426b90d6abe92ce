// SPDX-License-Identifier: MIT
#include <bb/log/recording_scan.h>

#include <bb/err.h>

#include <cerrno>
#include <cstdio>

namespace bb::mcap {

int scanRecording(Reader &reader, RecordingScan *scan,
		  const std::function<void(const Message &)> &each)
{
	Message m;
	int ret;

	while ((ret = reader.next(&m)) > 0) {
		tallyMessage(scan, m);
		if (each)
			each(m);
	}
	return ret;
}

void tallyMessage(RecordingScan *scan, const Message &m)
{
	{
		ChannelTally &t = scan->per_channel[m.channel_id];
		if (t.messages == 0)
			t.first_log_time_ns = m.log_time_ns;
		else if (m.log_time_ns < t.last_log_time_ns)
			t.out_of_order++;
		t.messages++;
		t.bytes += m.data.size();
		if (m.log_time_ns > t.last_log_time_ns || t.messages == 1)
			t.last_log_time_ns = m.log_time_ns;

		if (scan->messages == 0 || m.log_time_ns < scan->first_log_time_ns)
			scan->first_log_time_ns = m.log_time_ns;
		if (m.log_time_ns > scan->last_log_time_ns)
			scan->last_log_time_ns = m.log_time_ns;
		scan->messages++;
	}
}

const char *recordingState(const Reader &reader)
{
	if (!reader.damaged())
		return "complete";
	const ReaderStats &s = reader.stats();
	const bool only_cut = !s.crc_errors && !s.chunk_decode_errors && !s.bytes_skipped && !s.resyncs &&
			      reader.truncated();
	return only_cut ? "TRUNCATED" : "DAMAGED";
}

void printDamage(FILE *out, const Reader &reader)
{
	if (!reader.damaged())
		return;
	const ReaderStats &s = reader.stats();
	bool unknown = false;
	for (const mcap::Damage &d : reader.damage())
		unknown = unknown || (d.bytes > 0 && d.messages_lost < 0);
	std::fprintf(out, "damage: %llu CRC errors, %llu chunks undecodable, %llu resyncs, %llu bytes skipped, "
			  "%llu bytes undecodable; %llu messages lost%s%s\n",
		     (unsigned long long)s.crc_errors, (unsigned long long)s.chunk_decode_errors,
		     (unsigned long long)s.resyncs, (unsigned long long)s.bytes_skipped,
		     (unsigned long long)s.undecodable_bytes, (unsigned long long)s.messages_lost,
		     unknown ? " and an unknown number more" : "", reader.truncated() ? "; the file is cut" : "");
	if (reader.expectedMessages() >= 0)
		std::fprintf(out, "damage: %llu of the %lld messages the summary lists were read\n",
			     (unsigned long long)s.messages, (long long)reader.expectedMessages());
	for (const mcap::Damage &d : reader.damage())
		std::fprintf(out, "damage: %s\n", mcap::describeDamage(d).c_str());
}

int recordingExitCode(const Reader &reader, uint64_t messages, int read_ret)
{
	if (messages == 0 && (reader.damaged() || read_ret < 0))
		return 2;
	return reader.damaged() || read_ret < 0 ? 1 : 0;
}

int openRecording(Reader &reader, const std::string &path, const char *cmd)
{
	const int ret = reader.open(path);
	if (ret < 0)
		std::fprintf(stderr, "bridgebox %s: %s: %s\n", cmd, path.c_str(),
			     ret == -EBADMSG ? "not an MCAP file" : bb_strerror(ret));
	return ret;
}

std::string formatSeconds(uint64_t ns)
{
	char buf[32];
	std::snprintf(buf, sizeof buf, "%llu.%03llu", (unsigned long long)(ns / 1000000000ULL),
		      (unsigned long long)(ns % 1000000000ULL / 1000000ULL));
	return buf;
}

} // namespace bb::mcap
