// SPDX-License-Identifier: MIT
// mcap_read_dump IN.mcap: reads a file with bb::mcap::Reader and prints a
// text dump that tests/python/check_mcap.py compares line by line:
//   profile P
//   message CHANNEL SEQUENCE LOG_NS PUBLISH_NS LENGTH HEX     (file order)
//   schema ID NAME ENCODING HEX                                (by id)
//   channel ID SCHEMA_ID TOPIC ENCODING [KEY=VALUE ...]        (by id, keys sorted)
//   metadata NAME [KEY=VALUE ...]                              (file order)
//   damage DESCRIPTION                                         (file order; damaged files only)
//   end messages=N truncated=0|1 crc_errors=N decode_errors=N undecodable=N
// Exit status: 0, or 1 when open() or next() failed.
#include <bb/err.h>
#include <bb/log/mcap_reader.h>

#include <cstdio>
#include <string>

using namespace bb::mcap;

namespace {

std::string hex(const void *p, size_t n)
{
	static const char digits[] = "0123456789abcdef";
	std::string s;
	for (size_t i = 0; i < n; ++i) {
		const unsigned b = static_cast<const unsigned char *>(p)[i];
		s += digits[b >> 4];
		s += digits[b & 15];
	}
	return s.empty() ? "-" : s;
}

std::string pairs(const KeyValues &kv)
{
	std::string s;
	for (const auto &[k, v] : kv)
		s += " " + k + "=" + v;
	return s;
}

} // namespace

int main(int argc, char **argv)
{
	if (argc != 2) {
		std::fprintf(stderr, "usage: mcap_read_dump IN.mcap\n");
		return 2;
	}
	Reader r;
	int ret = r.open(argv[1]);
	if (ret < 0) {
		std::fprintf(stderr, "mcap_read_dump: %s: %s\n", argv[1], bb_strerror(ret));
		return 1;
	}
	std::printf("profile %s\n", r.profile().c_str());
	Message m;
	while ((ret = r.next(&m)) == 1)
		std::printf("message %u %u %llu %llu %zu %s\n", m.channel_id, m.sequence,
			    (unsigned long long)m.log_time_ns, (unsigned long long)m.publish_time_ns, m.data.size(),
			    hex(m.data.data(), m.data.size()).c_str());
	for (const auto &[id, s] : r.schemas())
		std::printf("schema %u %s %s %s\n", id, s.name.c_str(), s.encoding.c_str(),
			    hex(s.data.data(), s.data.size()).c_str());
	for (const auto &[id, c] : r.channels())
		std::printf("channel %u %u %s %s%s\n", id, c.schema_id, c.topic.c_str(), c.message_encoding.c_str(),
			    pairs(c.metadata).c_str());
	for (const auto &[name, kv] : r.metadata())
		std::printf("metadata %s%s\n", name.c_str(), pairs(kv).c_str());
	for (const Damage &d : r.damage())
		std::printf("damage %s\n", describeDamage(d).c_str());
	const ReaderStats &st = r.stats();
	std::printf("end messages=%llu truncated=%d crc_errors=%llu decode_errors=%llu undecodable=%llu\n",
		    (unsigned long long)st.messages, r.truncated() ? 1 : 0, (unsigned long long)st.crc_errors,
		    (unsigned long long)st.chunk_decode_errors, (unsigned long long)st.undecodable_bytes);
	if (ret < 0) {
		std::fprintf(stderr, "mcap_read_dump: %s: %s\n", argv[1], bb_strerror(ret));
		return 1;
	}
	return 0;
}
