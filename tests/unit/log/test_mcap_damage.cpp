// SPDX-License-Identifier: MIT
// The damage contract (docs/RECORDING.md, "Damage") on a recording-shaped
// file: four channels, two dozen chunks, metadata at the start, after the
// definitions and mid-file. Cuts, one flipped byte in every record type,
// corrupt chunk lengths with and without the summary, a corrupt footer, a
// zeroed hole and inserted garbage. The expectations come from the writer's
// own bookkeeping (Writer::chunks()) and a walk of the file's records, not
// from the reader.
#include "mcap_test_util.h"

#include <cerrno>
#include <fcntl.h>
#include <map>
#include <memory>
#include <set>

namespace bb::mcap::test {
namespace {

constexpr uint64_t kT0 = 5000000000ull;

struct Rec {
	uint64_t offset;
	uint8_t op;
	uint64_t len; // content length
};

uint64_t le(const std::string &f, uint64_t at, int n)
{
	uint64_t v = 0;
	for (int i = 0; i < n; ++i)
		v |= uint64_t(uint8_t(f[at + i])) << (8 * i);
	return v;
}

// The top-level records of an intact file, in file order, through the Footer.
std::vector<Rec> walk(const std::string &f)
{
	std::vector<Rec> v;
	for (uint64_t at = sizeof kMagic; at + kRecordPrefixBytes <= f.size();) {
		const Rec r{at, uint8_t(f[at]), le(f, at + 1, 8)};
		v.push_back(r);
		at += kRecordPrefixBytes + r.len;
		if (r.op == uint8_t(Opcode::Footer))
			break;
	}
	return v;
}

struct Fixture {
	std::string bytes;
	std::vector<Message> written;
	std::vector<ChunkInfo> chunks;
	std::vector<size_t> first_message; // index in written of each chunk's first message
	std::vector<std::string> metadata_names;
	std::vector<uint64_t> metadata_end; // end offset of each Metadata record
	std::vector<Rec> recs;
	uint64_t data_end = 0; // offset of DataEnd
};

// 2400 messages over 2.4 s on four channels, chunks closed every 100 ms, so
// about 24 chunks; sizes from serial reads to camera frames; half the
// payloads noise (incompressible), half patterns.
Fixture makeFixture(Compression c)
{
	Fixture f;
	const std::string path = tempPath(std::string("damage_src_") + name(c));
	WriterOptions o;
	o.compression = c;
	o.chunk_size_bytes = 256 * 1024;
	o.chunk_duration_ns = 100000000;
	Writer w;
	EXPECT_EQ(w.open(path, o), 0);
	EXPECT_EQ(w.addMetadata("bb.session", {{"bridgebox_version", "test"}, {"clock_mono_ns", "5000000000"}}), 0);
	EXPECT_EQ(w.addSchema("bb.sim.TruthShip", "bb.packed-c", "struct TruthShip { double lat, lon; };"), 1);
	EXPECT_EQ(w.addSchema("bb.Status", "jsonschema", R"({"type":"object"})"), 2);
	EXPECT_EQ(w.addChannel("/serial/gnss", "bb.serial-bytes", 0, {{"device", "/dev/ttyS0"}, {"baud_bd", "9600"}}), 1);
	EXPECT_EQ(w.addChannel("/imu/main/fifo", "bb.icm42688-fifo", 0, {{"odr_hz", "200"}}), 2);
	EXPECT_EQ(w.addChannel("/truth/ship", "bb.packed", 1, {}), 3);
	EXPECT_EQ(w.addChannel("/camera/main/frames", "bb.camera-frame", 0, {{"width", "640"}}), 4);
	std::string yaml;
	for (int i = 0; i < 60; ++i)
		yaml += "key_" + std::to_string(i) + ": value " + std::to_string(i * 7) + "\n";
	EXPECT_EQ(w.addMetadata("bb.config", {{"path", "box.yaml"}, {"yaml", yaml}}), 0);
	f.metadata_names = {"bb.session", "bb.config", "bb.note", "bb.marker"};
	Rng rng{2024};
	std::vector<uint32_t> seq(4, 0);
	for (uint32_t i = 0; i < 2400; ++i) {
		if (i == 1200) {
			EXPECT_EQ(w.addMetadata("bb.note", {{"text", "halfway"}}), 0);
		}
		if (i == 1900) {
			EXPECT_EQ(w.addMetadata("bb.marker", {}), 0);
		}
		Message m;
		m.channel_id = uint16_t(1 + rng.next() % 4);
		m.sequence = seq[m.channel_id - 1]++;
		m.log_time_ns = kT0 + i * 1000000ull;
		m.publish_time_ns = m.log_time_ns + 250000;
		const size_t len = m.channel_id == 1 ? 8 + rng.next() % 113
				   : m.channel_id == 2 ? 16 * (1 + rng.next() % 8)
				   : m.channel_id == 3 ? 200
						       : 600 + rng.next() % 900;
		m.data = payload(i, len, (i / 40) % 2 == 0);
		EXPECT_EQ(w.write(m.channel_id, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size()), 0);
		f.written.push_back(std::move(m));
	}
	EXPECT_EQ(w.close(), 0);
	f.chunks = w.chunks();
	size_t k = 0;
	for (const ChunkInfo &ci : f.chunks) {
		f.first_message.push_back(k);
		k += ci.message_count;
	}
	f.bytes = readFile(path);
	::unlink(path.c_str());
	f.recs = walk(f.bytes);
	for (const Rec &r : f.recs) {
		if (r.op == uint8_t(Opcode::Metadata))
			f.metadata_end.push_back(r.offset + kRecordPrefixBytes + r.len);
		if (r.op == uint8_t(Opcode::DataEnd))
			f.data_end = r.offset;
	}
	return f;
}

const Fixture &fixture(Compression c)
{
	static std::map<Compression, std::unique_ptr<Fixture>> cache;
	auto &p = cache[c];
	if (!p)
		p = std::make_unique<Fixture>(makeFixture(c));
	return *p;
}

struct Outcome {
	int open_rc = 0, rc = 0;
	std::vector<Message> got;
	std::vector<std::string> metadata_at_open;
	size_t channels_at_open = 0;
	std::vector<Damage> damage;
	ReaderStats st;
	bool damaged = false, truncated = false, summary = false;
	int64_t expected = -1;
};

Outcome readBack(const std::string &path)
{
	Outcome r;
	Reader reader;
	r.open_rc = reader.open(path);
	if (r.open_rc < 0)
		return r;
	for (const auto &[n, kv] : reader.metadata())
		r.metadata_at_open.push_back(n);
	r.channels_at_open = reader.channels().size();
	r.summary = reader.hasSummary();
	r.expected = reader.expectedMessages();
	Message m;
	while ((r.rc = reader.next(&m)) == 1)
		r.got.push_back(m);
	r.damage = reader.damage();
	r.st = reader.stats();
	r.damaged = reader.damaged();
	r.truncated = reader.truncated();
	return r;
}

// Overwrites bytes in place: cheaper than writing the file again.
void patch(const std::string &path, uint64_t at, const std::string &bytes)
{
	const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
	ASSERT_GE(fd, 0);
	ASSERT_EQ(::pwrite(fd, bytes.data(), bytes.size(), off_t(at)), ssize_t(bytes.size()));
	::close(fd);
}

std::string u64le(uint64_t v)
{
	std::string s;
	for (int i = 0; i < 8; ++i)
		s.push_back(char(v >> (8 * i)));
	return s;
}

bool same(const std::vector<Message> &a, const std::vector<Message> &b)
{
	if (a.size() != b.size())
		return false;
	for (size_t i = 0; i < a.size(); ++i)
		if (!sameMessage(a[i], b[i]))
			return false;
	return true;
}

std::vector<Message> without(const Fixture &f, const std::vector<size_t> &lost_chunks)
{
	std::vector<bool> lost(f.written.size(), false);
	for (size_t c : lost_chunks)
		for (size_t i = 0; i < f.chunks[c].message_count; ++i)
			lost[f.first_message[c] + i] = true;
	std::vector<Message> v;
	for (size_t i = 0; i < f.written.size(); ++i)
		if (!lost[i])
			v.push_back(f.written[i]);
	return v;
}

// The damage entry that reports chunk c (it starts at or before the chunk
// and covers its first byte), or nullptr.
const Damage *reportOf(const Outcome &r, const ChunkInfo &c)
{
	for (const Damage &d : r.damage)
		if (d.offset <= c.offset && c.offset < d.offset + std::max<uint64_t>(d.bytes, 1))
			return &d;
	return nullptr;
}

int chunkAt(const Fixture &f, uint64_t off)
{
	for (size_t i = 0; i < f.chunks.size(); ++i)
		if (off >= f.chunks[i].offset && off < f.chunks[i].offset + f.chunks[i].length)
			return int(i);
	return -1;
}

class Damaged : public ::testing::TestWithParam<Compression>
{
};

TEST_P(Damaged, FixtureIsRealistic)
{
	const Fixture &f = fixture(GetParam());
	EXPECT_GE(f.chunks.size(), 20u);
	EXPECT_EQ(f.metadata_end.size(), 4u);
	Outcome r = readBack(tempPath("unused_nonexistent"));
	EXPECT_EQ(r.open_rc, -ENOENT);
	// AND the intact file reads clean: nothing to report
	const std::string path = tempPath(std::string("clean_") + name(GetParam()));
	writeFile(path, f.bytes, f.bytes.size());
	r = readBack(path);
	ASSERT_EQ(r.open_rc, 0);
	EXPECT_EQ(r.rc, 0);
	EXPECT_TRUE(same(r.got, f.written));
	EXPECT_FALSE(r.damaged);
	EXPECT_TRUE(r.damage.empty());
	EXPECT_TRUE(r.summary);
	EXPECT_EQ(r.expected, int64_t(f.written.size()));
	EXPECT_EQ(r.metadata_at_open, f.metadata_names);
	EXPECT_EQ(r.channels_at_open, 4u);
	::unlink(path.c_str());
}

TEST_P(Damaged, CutAtTwentyPointsReadsThePrefixAndAllMetadataBeforeIt)
{
	const Fixture &f = fixture(GetParam());
	const std::string path = tempPath(std::string("cut20_") + name(GetParam()));
	for (int k = 1; k <= 20; ++k) {
		// GIVEN the file cut at k/21 of its length (plus an odd offset,
		// so that cuts fall inside records)
		const size_t cut = f.bytes.size() * k / 21 + 7 * k;
		SCOPED_TRACE("cut at " + std::to_string(cut));
		writeFile(path, f.bytes, cut);
		// WHEN it is opened and read
		const Outcome r = readBack(path);
		ASSERT_EQ(r.open_rc, 0);
		ASSERT_EQ(r.rc, 0);
		// THEN metadata() lists, right after open(), every metadata
		// record that lies before the cut
		std::vector<std::string> before;
		for (size_t i = 0; i < f.metadata_end.size(); ++i)
			if (f.metadata_end[i] <= cut)
				before.push_back(f.metadata_names[i]);
		EXPECT_EQ(r.metadata_at_open, before);
		EXPECT_EQ(r.channels_at_open, 4u);
		// AND the messages are exactly a prefix: every complete chunk's,
		// and at most those of the chunk the cut is in
		size_t complete = 0, upto = 0;
		for (const ChunkInfo &c : f.chunks) {
			if (c.offset + c.length <= cut)
				complete += c.message_count;
			if (c.offset < cut)
				upto += c.message_count;
		}
		ASSERT_GE(r.got.size(), complete);
		ASSERT_LE(r.got.size(), upto);
		EXPECT_TRUE(same(r.got, std::vector<Message>(f.written.begin(), f.written.begin() + r.got.size())));
		// AND it is reported as damaged (cut), with no CRC or decode error
		EXPECT_TRUE(r.damaged);
		EXPECT_TRUE(r.truncated);
		ASSERT_FALSE(r.damage.empty());
		EXPECT_EQ(r.damage.back().offset + r.damage.back().bytes, cut);
		EXPECT_EQ(r.st.crc_errors + r.st.chunk_decode_errors, 0u);
		EXPECT_FALSE(r.summary);
	}
	::unlink(path.c_str());
}

// One byte at `offset` flipped with each of `xors`, labelled for failures.
struct Spot {
	uint64_t offset;
	std::string what;
	std::vector<uint8_t> xors;
};

std::vector<Spot> spots(const Fixture &f)
{
	std::vector<Spot> v;
	const std::vector<uint8_t> opx = {0x01, 0x02, 0x03, 0xa5}; // e.g. Chunk -> MessageIndex, ... -> Message
	const std::vector<uint8_t> x = {0x01, 0xa5};
	auto record = [&](const Rec &r, const std::string &what) {
		v.push_back({r.offset, what + " opcode", opx});
		v.push_back({r.offset + 1, what + " length low byte", x});
		v.push_back({r.offset + 4, what + " length byte 3", {0x01}});
		v.push_back({r.offset + 8, what + " length top byte", {0x80}});
		if (r.len == 0)
			return;
		v.push_back({r.offset + kRecordPrefixBytes, what + " first content byte", x});
		v.push_back({r.offset + kRecordPrefixBytes + r.len / 2, what + " middle content byte", x});
		v.push_back({r.offset + kRecordPrefixBytes + r.len - 1, what + " last content byte", x});
	};
	std::map<uint8_t, int> seen;
	std::set<uint8_t> summary_defs;
	std::vector<const Rec *> chunks;
	bool summary = false;
	for (const Rec &r : f.recs) {
		summary = summary || r.op == uint8_t(Opcode::DataEnd);
		const int n = seen[r.op]++;
		if (r.op == uint8_t(Opcode::Chunk))
			chunks.push_back(&r);
		const std::string name = std::string(summary && r.op != uint8_t(Opcode::DataEnd) ? "summary " : "") +
					 std::to_string(r.op) + "#" + std::to_string(n);
		// The first record of each type, the second Metadata (after the
		// definitions), the mid-file one, and a MessageIndex mid-file.
		if (n == 0 || (r.op == uint8_t(Opcode::Metadata) && n <= 2) ||
		    (r.op == uint8_t(Opcode::MessageIndex) && n == 40))
			record(r, name);
		// Summary records repeat the definitions: their first copy too.
		if (summary && (r.op == uint8_t(Opcode::Schema) || r.op == uint8_t(Opcode::Channel)) &&
		    summary_defs.insert(r.op).second)
			record(r, name);
	}
	// Chunk header fields, first, middle and last chunk.
	for (const Rec *c : {chunks.front(), chunks[chunks.size() / 2], chunks.back()}) {
		const uint64_t b = c->offset + kRecordPrefixBytes;
		const uint64_t clen = le(f.bytes, b + 28, 4);
		const std::string w = "chunk@" + std::to_string(c->offset) + " ";
		record(*c, w);
		v.push_back({b + 0, w + "message_start_time", x});
		v.push_back({b + 8, w + "message_end_time", x});
		v.push_back({b + 16, w + "uncompressed_size", x});
		v.push_back({b + 24, w + "uncompressed_crc", x});
		v.push_back({b + 28, w + "compression length", x});
		if (clen)
			v.push_back({b + 32, w + "compression string", x});
		v.push_back({b + 32 + clen, w + "records_length low byte", x});
		v.push_back({b + 32 + clen + 3, w + "records_length byte 3", {0x01}});
		v.push_back({b + 32 + clen + 8 + 1, w + "records byte 1", x});
	}
	// Fields of one message record inside a chunk: uncompressed chunks
	// hold them as they are (found by the payload's unique tag).
	{
		const Message &m = f.written[f.written.size() / 2];
		const size_t at = f.bytes.find(std::string(m.data.begin(), m.data.end()));
		if (at != std::string::npos) {
			const uint64_t rec = at - kMessageHeaderBytes - kRecordPrefixBytes;
			v.push_back({rec, "message opcode", x});
			v.push_back({rec + 1, "message length", x});
			v.push_back({rec + 9, "message channel", x});
			v.push_back({rec + 11, "message sequence", x});
			v.push_back({rec + 15, "message log_time", x});
			v.push_back({at + 3, "message payload", x});
		}
	}
	v.push_back({0, "leading magic byte 0", x});
	v.push_back({4, "leading magic byte 4", x});
	const uint64_t footer = f.bytes.size() - kFooterRecordBytes - sizeof kMagic;
	v.push_back({footer + 9, "Footer summary_start", x});
	v.push_back({footer + 17, "Footer summary_offset_start", x});
	v.push_back({footer + 25, "Footer summary_crc", x});
	v.push_back({f.bytes.size() - 8, "trailing magic byte 0", x});
	v.push_back({f.bytes.size() - 1, "trailing magic byte 7", x});
	return v;
}

TEST_P(Damaged, OneFlippedByteInAnyRecordLosesAtMostItsChunk)
{
	const Fixture &f = fixture(GetParam());
	const std::string path = tempPath(std::string("flip1_") + name(GetParam()));
	writeFile(path, f.bytes, f.bytes.size());
	std::map<std::string, int> seen_types;
	size_t lost_chunks = 0, checked = 0;
	for (const Spot &s : spots(f)) {
		for (uint8_t x : s.xors) {
			SCOPED_TRACE(s.what + " at " + std::to_string(s.offset) + " ^ " + std::to_string(x));
			// GIVEN the intact file with one byte flipped
			const std::string orig = f.bytes.substr(s.offset, 1);
			patch(path, s.offset, std::string(1, char(uint8_t(orig[0]) ^ x)));
			// WHEN it is read
			const Outcome r = readBack(path);
			patch(path, s.offset, orig);
			checked++;
			// THEN it opens and reads to a clean end
			ASSERT_EQ(r.open_rc, 0);
			ASSERT_EQ(r.rc, 0);
			// AND returns every message, or every message but those
			// of the chunk the byte is in
			const int c = chunkAt(f, s.offset);
			const bool all = same(r.got, f.written);
			const bool but_chunk = c >= 0 && same(r.got, without(f, {size_t(c)}));
			ASSERT_TRUE(all || but_chunk) << r.got.size() << " of " << f.written.size();
			// AND the flip is detected: in a complete file every byte
			// is covered by a check (chunk CRC, data-section CRC,
			// summary CRC, the footer's and the magic's own checks)
			EXPECT_TRUE(r.damaged);
			EXPECT_FALSE(r.damage.empty());
			for (const Damage &d : r.damage)
				EXPECT_FALSE(describeDamage(d).empty());
			// AND a lost chunk is reported with its count and times
			EXPECT_EQ(r.got.size() + r.st.messages_lost, f.written.size());
			if (!all) {
				lost_chunks++;
				const ChunkInfo &ci = f.chunks[size_t(c)];
				const Damage *d = reportOf(r, ci);
				ASSERT_NE(d, nullptr);
				EXPECT_EQ(d->messages_lost, int64_t(ci.message_count));
				EXPECT_EQ(d->t_start_ns, ci.message_start_time_ns);
				EXPECT_EQ(d->t_end_ns, ci.message_end_time_ns);
				EXPECT_GE(d->bytes, ci.length);
			}
		}
	}
	EXPECT_GT(checked, 200u);
	EXPECT_GT(lost_chunks, 10u); // the sweep did damage chunks beyond repair
	::unlink(path.c_str());
}

// Note on flips no check can see: in a file cut before DataEnd there is no
// data-section CRC, so a flipped byte inside a string of a Schema, Channel
// or Metadata record, in a chunk header's time fields or in a MessageIndex
// entry reads back as a valid (wrong) value; only the cut is reported. The
// sweep above runs on complete files, where DataEnd's CRC covers those.

enum class LengthDamage { Larger, Smaller, Huge };

struct LengthCase {
	Compression c;
	LengthDamage how;
	bool summary; // false: the file is cut at DataEnd, so no summary
};

class ChunkLength : public ::testing::TestWithParam<LengthCase>
{
protected:
	// Damages the record length of the middle chunk (and, with both, its
	// records_length too, so that no repair is possible) and reads it.
	Outcome run(bool both, size_t *victim)
	{
		const LengthCase p = GetParam();
		const Fixture &f = fixture(p.c);
		*victim = f.chunks.size() / 2;
		const ChunkInfo &ci = f.chunks[*victim];
		std::string b = f.bytes;
		const uint64_t len = ci.length - kRecordPrefixBytes;
		const uint64_t bad = p.how == LengthDamage::Larger ? len + 1000
				     : p.how == LengthDamage::Smaller ? len - 100
								       : len | (1ull << 50);
		b.replace(ci.offset + 1, 8, u64le(bad));
		if (both) {
			const uint64_t rl_at = ci.offset + kRecordPrefixBytes + 32 + le(b, ci.offset + 37, 4);
			b[rl_at] = char(uint8_t(b[rl_at]) ^ 0x40);
		}
		const std::string path = tempPath(std::string("len_") + name(p.c));
		writeFile(path, b, p.summary ? b.size() : f.data_end);
		Outcome r = readBack(path);
		::unlink(path.c_str());
		return r;
	}
};

TEST_P(ChunkLength, ACorruptRecordLengthIsRepairedFromTheHeader)
{
	const LengthCase p = GetParam();
	const Fixture &f = fixture(p.c);
	size_t victim = 0;
	const Outcome r = run(false, &victim);
	const ChunkInfo &ci = f.chunks[victim];
	ASSERT_EQ(r.open_rc, 0);
	ASSERT_EQ(r.rc, 0);
	// THEN nothing is lost: the chunk's records_length says its length
	EXPECT_TRUE(same(r.got, f.written));
	EXPECT_EQ(r.summary, p.summary);
	EXPECT_EQ(r.metadata_at_open, f.metadata_names);
	// AND the repair is reported
	EXPECT_TRUE(r.damaged);
	const Damage *d = reportOf(r, ci);
	ASSERT_NE(d, nullptr);
	EXPECT_EQ(d->offset, ci.offset);
	EXPECT_EQ(d->messages_lost, 0);
	EXPECT_NE(d->reason.find("length"), std::string::npos) << d->reason;
	EXPECT_EQ(d->t_start_ns, ci.message_start_time_ns);
	EXPECT_EQ(d->t_end_ns, ci.message_end_time_ns);
	EXPECT_EQ(r.truncated, !p.summary);
}

TEST_P(ChunkLength, BothLengthsCorruptLosesOnlyThatChunkAndSaysWhat)
{
	const LengthCase p = GetParam();
	const Fixture &f = fixture(p.c);
	size_t victim = 0;
	const Outcome r = run(true, &victim);
	const ChunkInfo &ci = f.chunks[victim];
	ASSERT_EQ(r.open_rc, 0);
	ASSERT_EQ(r.rc, 0);
	// THEN every message after the damaged chunk is recovered
	ASSERT_TRUE(same(r.got, without(f, {victim}))) << r.got.size() << " of " << f.written.size();
	EXPECT_EQ(r.metadata_at_open, f.metadata_names);
	EXPECT_EQ(r.channels_at_open, 4u);
	// AND the loss is reported: where, how many messages, which log times
	EXPECT_TRUE(r.damaged);
	const Damage *d = reportOf(r, ci);
	ASSERT_NE(d, nullptr);
	EXPECT_EQ(d->offset, ci.offset);
	EXPECT_GE(d->bytes, ci.length);
	EXPECT_EQ(d->messages_lost, int64_t(ci.message_count)) << describeDamage(*d);
	EXPECT_EQ(d->t_start_ns, ci.message_start_time_ns);
	EXPECT_EQ(d->t_end_ns, ci.message_end_time_ns);
	EXPECT_EQ(r.st.messages_lost, ci.message_count);
	EXPECT_EQ(r.st.chunk_crc_errors + r.st.chunk_decode_errors, 1u);
	// AND "N of M" is possible when the summary is there
	EXPECT_EQ(r.expected, p.summary ? int64_t(f.written.size()) : -1);
	EXPECT_EQ(r.truncated, !p.summary);
}

std::vector<LengthCase> lengthCases()
{
	std::vector<LengthCase> v;
	for (Compression c : {Compression::None, Compression::Zstd, Compression::Lz4})
		for (LengthDamage h : {LengthDamage::Larger, LengthDamage::Smaller, LengthDamage::Huge})
			for (bool s : {true, false})
				v.push_back({c, h, s});
	return v;
}

INSTANTIATE_TEST_SUITE_P(Cases, ChunkLength, ::testing::ValuesIn(lengthCases()), [](const auto &info) {
	const LengthCase &p = info.param;
	return std::string(name(p.c)) +
	       (p.how == LengthDamage::Larger ? "Larger" : p.how == LengthDamage::Smaller ? "Smaller" : "Huge") +
	       (p.summary ? "WithSummary" : "NoSummary");
});

TEST_P(Damaged, CorruptFooterReadsEverythingWithoutTheSummary)
{
	const Fixture &f = fixture(GetParam());
	const uint64_t footer = f.bytes.size() - kFooterRecordBytes - sizeof kMagic;
	const std::string path = tempPath(std::string("footer_") + name(GetParam()));
	// The opcode, summary_start, the CRC, and the whole record overwritten.
	const std::vector<std::pair<uint64_t, std::string>> damage = {
		{footer, "\x42"},
		{footer + 12, "\x7f"},
		{footer + 26, "\x01"},
		{footer, std::string(kFooterRecordBytes, '\x5a')},
	};
	for (const auto &[at, bytes] : damage) {
		SCOPED_TRACE("footer damaged at " + std::to_string(at - footer));
		std::string b = f.bytes;
		b.replace(at, bytes.size(), bytes);
		writeFile(path, b, b.size());
		const Outcome r = readBack(path);
		ASSERT_EQ(r.open_rc, 0);
		ASSERT_EQ(r.rc, 0);
		// THEN every message is read, the summary is not used...
		EXPECT_TRUE(same(r.got, f.written));
		EXPECT_FALSE(r.summary);
		EXPECT_EQ(r.expected, -1);
		// ...but metadata and channels are known from the data section
		EXPECT_EQ(r.metadata_at_open, f.metadata_names);
		EXPECT_EQ(r.channels_at_open, 4u);
		// AND it is reported, past the data section
		EXPECT_TRUE(r.damaged);
		ASSERT_FALSE(r.damage.empty());
		EXPECT_GE(r.damage.front().offset, f.data_end);
		EXPECT_EQ(r.st.messages_lost, 0u);
		EXPECT_EQ(r.st.data_crc_errors, 0u);
	}
	::unlink(path.c_str());
}

TEST_P(Damaged, ZeroedHoleLosesOnlyTheChunksItHits)
{
	// GIVEN 6000 bytes zeroed mid-file (a lost write), with the summary and
	// with the file cut at DataEnd
	const Fixture &f = fixture(GetParam());
	const ChunkInfo &ci = f.chunks[f.chunks.size() / 3];
	const uint64_t hole = ci.offset + ci.length / 2, hole_len = 6000;
	std::vector<size_t> hit;
	for (size_t i = 0; i < f.chunks.size(); ++i)
		if (f.chunks[i].offset < hole + hole_len && hole < f.chunks[i].offset + f.chunks[i].length)
			hit.push_back(i);
	std::string b = f.bytes;
	b.replace(hole, hole_len, std::string(hole_len, '\0'));
	const std::string path = tempPath(std::string("hole_") + name(GetParam()));
	for (bool summary : {true, false}) {
		SCOPED_TRACE(summary ? "with summary" : "cut at DataEnd");
		writeFile(path, b, summary ? b.size() : f.data_end);
		const Outcome r = readBack(path);
		ASSERT_EQ(r.open_rc, 0);
		ASSERT_EQ(r.rc, 0);
		// THEN all other chunks' messages are read
		EXPECT_TRUE(same(r.got, without(f, hit))) << r.got.size();
		EXPECT_TRUE(r.damaged);
		EXPECT_EQ(r.metadata_at_open, f.metadata_names);
		// AND with the summary the loss is counted exactly
		if (summary) {
			EXPECT_EQ(r.got.size() + r.st.messages_lost, f.written.size());
		}
		const Damage *d = reportOf(r, ci);
		ASSERT_NE(d, nullptr);
		EXPECT_EQ(d->t_start_ns, ci.message_start_time_ns);
	}
	::unlink(path.c_str());
}

TEST_P(Damaged, InsertedGarbageIsSkippedByResync)
{
	// GIVEN 777 random bytes inserted between two chunks: every offset
	// after it moves, so the summary no longer matches (its CRC range is
	// off) and the framing is lost at the insertion
	const Fixture &f = fixture(GetParam());
	const ChunkInfo &ci = f.chunks[5];
	const uint64_t at = ci.offset + ci.length + ci.message_index_length;
	Rng rng{77};
	std::string garbage(777, '\0');
	for (char &ch : garbage)
		ch = char(rng.next());
	std::string b = f.bytes;
	b.insert(at, garbage);
	const std::string path = tempPath(std::string("insert_") + name(GetParam()));
	writeFile(path, b, b.size());
	const Outcome r = readBack(path);
	ASSERT_EQ(r.open_rc, 0);
	ASSERT_EQ(r.rc, 0);
	// THEN every message is read, and the gap is reported as one resync
	EXPECT_TRUE(same(r.got, f.written));
	EXPECT_EQ(r.metadata_at_open, f.metadata_names);
	EXPECT_TRUE(r.damaged);
	EXPECT_EQ(r.st.resyncs, 1u);
	EXPECT_EQ(r.st.bytes_skipped, garbage.size());
	const Damage *d = nullptr;
	for (const Damage &e : r.damage)
		if (e.offset == at)
			d = &e;
	ASSERT_NE(d, nullptr);
	EXPECT_EQ(d->bytes, garbage.size());
	::unlink(path.c_str());
}

TEST_P(Damaged, DamagedHeaderIsPassedOver)
{
	const Fixture &f = fixture(GetParam());
	const std::string path = tempPath(std::string("header_") + name(GetParam()));
	// The Header's opcode, and its first string's length.
	for (uint64_t at : {uint64_t(8), uint64_t(8 + 9 + 2)}) {
		std::string b = f.bytes;
		b[at] = char(uint8_t(b[at]) ^ 0x33);
		writeFile(path, b, b.size());
		const Outcome r = readBack(path);
		ASSERT_EQ(r.open_rc, 0) << at;
		EXPECT_TRUE(same(r.got, f.written)) << at;
		EXPECT_TRUE(r.damaged);
		ASSERT_FALSE(r.damage.empty());
		EXPECT_EQ(r.damage.front().offset, 8u);
		EXPECT_EQ(r.damage.front().messages_lost, 0) << describeDamage(r.damage.front());
	}
	::unlink(path.c_str());
}

TEST_P(Damaged, RandomDamageNeverInventsMessages)
{
	// GIVEN the file with random damage: bytes flipped, runs zeroed,
	// garbage inserted, bytes deleted, the tail cut, in random mixes
	const Fixture &f = fixture(GetParam());
	const std::string path = tempPath(std::string("random_") + name(GetParam()));
	Rng rng{uint64_t(GetParam()) * 1000 + 1};
	size_t damaged = 0;
	for (int iter = 0; iter < 150; ++iter) {
		SCOPED_TRACE("iteration " + std::to_string(iter));
		std::string b = f.bytes;
		const int n = 1 + int(rng.next() % 4);
		for (int k = 0; k < n; ++k) {
			const size_t at = sizeof kMagic + rng.next() % (b.size() - sizeof kMagic);
			const size_t len = 1 + rng.next() % 3000;
			switch (rng.next() % 5) {
			case 0:
				b[at] = char(uint8_t(b[at]) ^ uint8_t(1 + rng.next() % 255));
				break;
			case 1:
				b.replace(at, std::min(len, b.size() - at), std::min(len, b.size() - at), '\0');
				break;
			case 2: {
				std::string g(len, '\0');
				for (char &ch : g)
					ch = char(rng.next());
				b.insert(at, g);
				break;
			}
			case 3:
				b.erase(at, std::min(len, b.size() - at - 1));
				break;
			default:
				b.resize(std::max(at, b.size() / 2));
				break;
			}
		}
		writeFile(path, b, b.size());
		// WHEN it is read
		const Outcome r = readBack(path);
		// THEN it opens (the magic is intact) and reads to a clean end
		ASSERT_EQ(r.open_rc, 0);
		ASSERT_EQ(r.rc, 0);
		// AND every message returned was written, once, in write order;
		// except at the end, from the front of a chunk cut by the end of
		// the file: it has no CRC, so damage inside it cannot be seen
		const Damage *cut = !r.damage.empty() &&
					    r.damage.back().reason.find("cut inside a chunk") != std::string::npos
				    ? &r.damage.back()
				    : nullptr;
		size_t j = 0, i = 0;
		for (; i < r.got.size(); ++i) {
			while (j < f.written.size() && !sameMessage(r.got[i], f.written[j]))
				j++;
			if (j == f.written.size())
				break;
			j++;
		}
		for (; cut && i < r.got.size(); ++i)
			ASSERT_TRUE(r.got[i].log_time_ns >= cut->t_start_ns && r.got[i].log_time_ns <= cut->t_end_ns);
		ASSERT_EQ(i, r.got.size()) << "a message that was never written, at " << i;
		// AND the damage is seen
		EXPECT_TRUE(r.damaged);
		damaged += r.got.size() < f.written.size();
	}
	EXPECT_GT(damaged, 100u);
	::unlink(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, Damaged,
			 ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
			 [](const auto &info) { return std::string(name(info.param)); });

TEST(Damaged, DescribeDamageSaysWhatWasLost)
{
	Damage d{1234, 5678, "chunk CRC mismatch", 5000000000ull, 5099000000ull, 97};
	EXPECT_EQ(describeDamage(d),
		  "offset 1234, 5678 bytes: chunk CRC mismatch; 97 messages lost (log time 5.000000000 to 5.099000000 s)");
	d = Damage{42, 0, "file ends without a footer", 0, 0, -1};
	EXPECT_EQ(describeDamage(d), "offset 42: file ends without a footer; messages lost: unknown");
}

} // namespace
} // namespace bb::mcap::test
