// SPDX-License-Identifier: MIT
// Damaged and hostile files: flipped bytes, garbage, absurd lengths. The
// reader must count the damage, keep going where it can, and never crash or
// allocate what a length field claims.
#include "mcap_test_util.h"

#include <cerrno>
#include <chrono>
#include <fcntl.h>

namespace bb::mcap::test {
namespace {

std::vector<Message> writeSimple(const std::string &path, Compression c, std::vector<ChunkInfo> *chunks,
				 size_t count = 400)
{
	WriterOptions o;
	o.compression = c;
	o.chunk_size_bytes = 2000;
	Writer w;
	EXPECT_EQ(w.open(path, o), 0);
	EXPECT_EQ(w.addChannel("/a", "raw", 0, {{"k", "v"}}), 1);
	std::vector<Message> written;
	for (uint32_t i = 0; i < count; ++i) {
		Message m{1, i, 100 + i, 200 + i, payload(i, 20 + i % 50, i % 2 == 0)};
		EXPECT_EQ(w.write(1, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size()), 0);
		written.push_back(std::move(m));
	}
	EXPECT_EQ(w.close(), 0);
	if (chunks)
		*chunks = w.chunks();
	return written;
}

void put(std::string &b, uint64_t v, int n)
{
	for (int i = 0; i < n; ++i)
		b.push_back(static_cast<char>(v >> (8 * i)));
}

// Minimal hand-built files: magic, Header, then whatever the test appends.
struct Builder {
	std::string b{reinterpret_cast<const char *>(kMagic), sizeof kMagic};
	Builder() { record(Opcode::Header, std::string("\x03\0\0\0abc\0\0\0\0", 11)); } // "abc", ""
	void le(uint64_t v, int n) { put(b, v, n); }
	void record(Opcode op, const std::string &content)
	{
		le(static_cast<uint8_t>(op), 1);
		le(content.size(), 8);
		b += content;
	}
	void message(uint16_t channel, const std::string &data)
	{
		std::string m;
		put(m, channel, 2);
		m.append(20, '\0'); // sequence, log and publish time
		m += data;
		record(Opcode::Message, m);
	}
};

class Corruption : public ::testing::TestWithParam<Compression>
{
};

TEST_P(Corruption, FlippedByteInAChunkSkipsOnlyThatChunk)
{
	// GIVEN a complete file with one byte flipped in the middle of chunk 3
	const std::string path = tempPath(std::string("flip_") + name(GetParam()));
	std::vector<ChunkInfo> chunks;
	const std::vector<Message> written = writeSimple(path, GetParam(), &chunks);
	ASSERT_GT(chunks.size(), 6u);
	std::string f = readFile(path);
	const ChunkInfo &bad = chunks[3];
	f[bad.offset + bad.length - bad.compressed_size / 2] ^= 0x5a;
	writeFile(path, f, f.size());

	// WHEN it is read
	Reader reader;
	std::vector<Message> got;
	ASSERT_EQ(readAll(reader, path, &got), 0);

	// THEN every message but those of chunk 3 comes back, in order
	size_t first_bad = 0;
	for (size_t k = 0; k < 3; ++k)
		first_bad += chunks[k].message_count;
	std::vector<Message> expected(written.begin(), written.begin() + first_bad);
	expected.insert(expected.end(), written.begin() + first_bad + bad.message_count, written.end());
	ASSERT_EQ(got.size(), expected.size());
	for (size_t i = 0; i < got.size(); ++i)
		EXPECT_TRUE(sameMessage(got[i], expected[i])) << i;

	// AND the damage is counted: one bad chunk, the data-section CRC
	const ReaderStats &st = reader.stats();
	EXPECT_EQ(st.chunk_crc_errors + st.chunk_decode_errors, 1u);
	if (GetParam() == Compression::None) {
		EXPECT_EQ(st.chunk_crc_errors, 1u);
	}
	EXPECT_EQ(st.data_crc_errors, 1u);
	EXPECT_EQ(st.chunks, chunks.size() - 1);
	EXPECT_EQ(st.undecodable_bytes, bad.length);
	EXPECT_FALSE(reader.truncated()); // the footer is intact
	::unlink(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, Corruption,
			 ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
			 [](const auto &info) { return std::string(name(info.param)); });

TEST(Corruption, FlippedByteInTheSummaryIsIgnoredWithItsCrc)
{
	const std::string path = tempPath("flip_summary");
	const std::vector<Message> written = writeSimple(path, Compression::Zstd, nullptr);
	std::string f = readFile(path);
	f[f.size() - 60] ^= 0x01; // inside the summary offsets
	writeFile(path, f, f.size());
	Reader reader;
	ASSERT_EQ(reader.open(path), 0);
	EXPECT_EQ(reader.stats().summary_crc_errors, 1u);
	EXPECT_FALSE(reader.hasSummary()); // summary not trusted...
	EXPECT_EQ(reader.expectedMessages(), -1);
	// ...but open() hops over the data section for the definitions
	EXPECT_EQ(reader.channels().size(), 1u);
	ASSERT_FALSE(reader.damage().empty());
	EXPECT_NE(reader.damage().back().reason.find("summary CRC"), std::string::npos);
	std::vector<Message> got;
	ASSERT_EQ(readAll(reader, path, &got), 0);
	EXPECT_EQ(got.size(), written.size()); // ...and the data section has it all
	EXPECT_EQ(reader.channels().size(), 1u);
	EXPECT_EQ(reader.stats().data_crc_errors, 0u);
	EXPECT_TRUE(reader.damaged());
	::unlink(path.c_str());
}

TEST(Corruption, NotMcapIsRejected)
{
	const std::string path = tempPath("garbage");
	Reader reader;
	EXPECT_EQ(reader.open("/nonexistent/x.mcap"), -ENOENT);

	writeFile(path, "hello, world\n", 13);
	EXPECT_EQ(reader.open(path), -EBADMSG);
	Message m;
	EXPECT_EQ(reader.next(&m), -EINVAL); // not open

	// Right magic, but the first record is not a Header.
	Builder b;
	b.b[sizeof kMagic] = static_cast<char>(Opcode::Message);
	writeFile(path, b.b, b.b.size());
	EXPECT_EQ(reader.open(path), -EBADMSG);

	Rng rng{7};
	std::string noise(65536, '\0');
	for (char &ch : noise)
		ch = static_cast<char>(rng.next());
	writeFile(path, noise, noise.size());
	EXPECT_EQ(reader.open(path), -EBADMSG);
	::unlink(path.c_str());
}

TEST(Corruption, GarbageAfterTheMagicStopsCleanly)
{
	// GIVEN many files of magic + Header + random bytes, and many valid files
	// with random bytes overwritten
	const std::string path = tempPath("fuzz");
	const std::string valid_path = tempPath("fuzz_valid");
	std::vector<ChunkInfo> chunks;
	const size_t total = writeSimple(valid_path, Compression::None, &chunks, 100).size();
	const std::string valid = readFile(valid_path);
	Rng rng{99};
	for (int iter = 0; iter < 400; ++iter) {
		std::string f;
		if (iter % 2 == 0) {
			f = Builder().b;
			const size_t n = rng.next() % 4096;
			for (size_t k = 0; k < n; ++k)
				f.push_back(static_cast<char>(rng.next() % (iter % 4 == 0 ? 16 : 256)));
		} else {
			f = valid;
			for (int k = 0; k < 1 + iter % 8; ++k)
				f[sizeof kMagic + rng.next() % (f.size() - sizeof kMagic)] = static_cast<char>(rng.next());
		}
		writeFile(path, f, f.size());
		// WHEN read to the end
		Reader reader;
		std::vector<Message> got;
		int open_rc = 0;
		const int rc = readAll(reader, path, &got, &open_rc);
		// THEN it ends with 0 or -EBADMSG, after at most every message once
		EXPECT_TRUE(open_rc == 0 || open_rc == -EBADMSG) << iter;
		EXPECT_TRUE(rc == 0 || rc == -EBADMSG) << iter;
		EXPECT_LE(got.size(), iter % 2 ? total : f.size() / 31);
	}
	::unlink(path.c_str());
	::unlink(valid_path.c_str());
}

TEST(Corruption, HugeDeclaredLengthsAreNotAllocated)
{
	const std::string path = tempPath("huge");
	Reader reader;
	Message m;
	const auto t0 = std::chrono::steady_clock::now();

	// A record claiming 2^62 bytes at the end of the file: a cut record.
	{
		Builder b;
		b.message(1, "ok");
		b.le(static_cast<uint8_t>(Opcode::Message), 1);
		b.le(1ull << 62, 8);
		b.b += "tail";
		writeFile(path, b.b, b.b.size());
		ASSERT_EQ(reader.open(path), 0);
		EXPECT_EQ(reader.profile(), "abc");
		EXPECT_EQ(reader.next(&m), 1);
		EXPECT_EQ(m.data, std::vector<uint8_t>({'o', 'k'}));
		EXPECT_EQ(reader.next(&m), 0);
		EXPECT_TRUE(reader.truncated());
		EXPECT_EQ(reader.stats().undecodable_bytes, 13u);
	}
	// A complete chunk declaring 1 TiB uncompressed, and one whose
	// compression string is 4 GiB long: both skipped as undecodable.
	{
		Builder b;
		for (uint64_t usize : {1ull << 40, 10ull}) {
			std::string c;
			put(c, 0, 8);     // message_start_time
			put(c, 0, 8);     // message_end_time
			put(c, usize, 8); // uncompressed_size
			put(c, 0, 4);     // uncompressed_crc
			put(c, usize == 10 ? 0xffffffffull : 0, 4); // compression string length
			put(c, 10, 8);    // records length
			c += std::string(10, 'x');
			b.record(Opcode::Chunk, c);
		}
		// A schema whose name length overruns the record: ignored.
		b.record(Opcode::Schema, std::string("\x01\x00\xff\xff\xff\x7f", 6));
		b.message(1, "after");
		writeFile(path, b.b, b.b.size());
		ASSERT_EQ(reader.open(path), 0);
		EXPECT_EQ(reader.next(&m), 1);
		EXPECT_EQ(m.data.size(), 5u);
		EXPECT_EQ(reader.next(&m), 0);
		EXPECT_EQ(reader.stats().chunk_decode_errors, 2u);
		EXPECT_TRUE(reader.schemas().empty());
	}
	// A record that claims 300 MiB and the (sparse) file really is that long:
	// over kMaxRecordBytes, so never read; the reader resynchronises on the
	// chunk 1 MiB further on, and the zeros after it are a garbage tail.
	{
		const std::string src = tempPath("huge_chunk");
		Writer w;
		WriterOptions o;
		o.compression = Compression::None;
		ASSERT_EQ(w.open(src, o), 0);
		ASSERT_EQ(w.addChannel("/a", "raw", 0, {}), 1);
		ASSERT_EQ(w.write(1, 5, 6, "chunked", 7), 0);
		ASSERT_EQ(w.close(), 0);
		const ChunkInfo ci = w.chunks().at(0);
		const std::string chunk = readFile(src).substr(ci.offset, ci.length + ci.message_index_length);
		::unlink(src.c_str());

		Builder b;
		b.message(1, "first");
		const size_t bad = b.b.size();
		b.le(static_cast<uint8_t>(Opcode::Message), 1);
		b.le(300ull << 20, 8);
		b.b.resize(bad + (1 << 20), '\0');
		b.b += chunk;
		writeFile(path, b.b, b.b.size());
		ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(bad + (301ull << 20))), 0);
		ASSERT_EQ(reader.open(path), 0);
		ASSERT_EQ(reader.next(&m), 1);
		EXPECT_EQ(m.data.size(), 5u);
		ASSERT_EQ(reader.next(&m), 1);
		EXPECT_EQ(std::string(m.data.begin(), m.data.end()), "chunked");
		EXPECT_EQ(reader.next(&m), 0);
		EXPECT_EQ(reader.next(&m), 0);
		EXPECT_EQ(reader.stats().resyncs, 1u);
		EXPECT_EQ(reader.stats().bytes_skipped, 1u << 20);
		EXPECT_TRUE(reader.truncated());
		ASSERT_EQ(reader.damage().size(), 2u);
		EXPECT_EQ(reader.damage()[0].offset, bad);
		EXPECT_EQ(reader.damage()[0].bytes, 1u << 20);
		EXPECT_EQ(reader.damage()[1].offset, bad + (1 << 20) + chunk.size());
	}
	// The same for the Header itself: not an MCAP file we can read.
	{
		Builder b;
		b.b.resize(sizeof kMagic + 1);
		b.le(300ull << 20, 8);
		writeFile(path, b.b, b.b.size());
		ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(b.b.size() + (300ull << 20))), 0);
		EXPECT_EQ(reader.open(path), -EBADMSG);
	}
	EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
	::unlink(path.c_str());
}

TEST(Corruption, ZeroFilledTailAfterPowerLoss)
{
	// GIVEN a flushed-then-cut file whose tail the filesystem left as zeros
	const std::string path = tempPath("zeros");
	Writer w;
	ASSERT_EQ(w.open(path, WriterOptions()), 0);
	ASSERT_EQ(w.addChannel("/a", "raw", 0, {}), 1);
	for (uint32_t i = 0; i < 50; ++i)
		ASSERT_EQ(w.write(1, i, i, "abc", 3), 0);
	ASSERT_EQ(w.flush(), 0);
	std::string f = readFile(path);
	f.append(4096, '\0');
	const std::string copy = tempPath("zeros_copy");
	writeFile(copy, f, f.size());
	ASSERT_EQ(w.close(), 0);
	// THEN every flushed message is read and the zeros are reported
	Reader reader;
	std::vector<Message> got;
	ASSERT_EQ(readAll(reader, copy, &got), 0);
	EXPECT_EQ(got.size(), 50u);
	EXPECT_TRUE(reader.truncated());
	EXPECT_EQ(reader.stats().undecodable_bytes, 4096u);
	// AND a file cut inside the magic is an empty, truncated recording
	writeFile(copy, f, 5);
	ASSERT_EQ(readAll(reader, copy, &got), 0);
	EXPECT_TRUE(got.empty());
	EXPECT_TRUE(reader.truncated());
	::unlink(path.c_str());
	::unlink(copy.c_str());
}

} // namespace
} // namespace bb::mcap::test
