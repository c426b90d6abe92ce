// SPDX-License-Identifier: MIT
// Sequential MCAP reader that survives power loss and damage (docs/RECORDING.md,
// "Damage").
//
// It reads records from the start of the file and never depends on the
// summary or the footer: a file cut anywhere yields every complete message
// before the cut, including the complete records at the front of a cut chunk
// (uncompressed, zstd and lz4 chunks; a compressed chunk yields what its
// decoder can produce from the bytes present). Chunk CRCs and the data-section
// CRC are checked; a corrupt chunk is skipped and reported, not fatal. When the
// framing is lost (a corrupt length, an undefined opcode, a record whose
// content disagrees with its length) the reader resynchronises: through the
// summary's chunk index when the summary is valid, else by scanning forward for
// the next record that checks out (a chunk that decodes to its CRC, above all).
// Every length read from the file is checked against the bytes left and
// kMaxRecordBytes before anything is allocated.
#pragma once

#include <bb/log/mcap_format.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bb::mcap {

namespace detail {
class Decompressor;
}

// Counters; problems in the file are reported here and in Reader::damage(),
// not as errors.
struct ReaderStats {
	uint64_t messages = 0;            // returned by next()
	uint64_t chunks = 0;              // complete chunks decoded and checked
	uint64_t partial_chunks = 0;      // cut chunks records were recovered from
	uint64_t chunk_crc_errors = 0;    // chunks skipped: uncompressed_crc mismatch
	uint64_t chunk_decode_errors = 0; // chunks skipped: bad header, unknown compression,
	                                  // decompression failed, or bad records inside
	uint64_t data_crc_errors = 0;     // DataEnd.data_section_crc mismatch
	uint64_t summary_crc_errors = 0;  // Footer.summary_crc mismatch (summary then ignored)
	uint64_t crc_errors = 0;          // all CRC mismatches: the three above together
	uint64_t undecodable_bytes = 0;   // bytes of skipped chunks, of resync gaps, of a cut or garbage tail
	uint64_t bytes_skipped = 0;       // bytes passed over to find the framing again (resync gaps)
	uint64_t resyncs = 0;             // framing lost, and found again further on
	uint64_t messages_lost = 0;       // sum of the known Damage::messages_lost
};

// One damaged stretch of the file (or one failed check), in file order.
struct Damage {
	uint64_t offset = 0;        // file offset where it starts
	uint64_t bytes = 0;         // bytes not decoded from there; 0 when nothing was lost
	                            // (a repaired length, a CRC mismatch outside the chunks)
	std::string reason;         // what was wrong, for people
	uint64_t t_start_ns = 0;    // log-time range of what was lost (from the chunk
	uint64_t t_end_ns = 0;      // header or the chunk index); 0, 0: unknown
	int64_t messages_lost = -1; // -1: unknown
};

// One line for people: where, how many bytes, why, and what was lost.
std::string describeDamage(const Damage &d);

// Not thread-safe. The file is read with pread(); its size is taken at
// open(), so a file still being written reads as if cut there.
class Reader
{
public:
	Reader();
	~Reader();
	Reader(const Reader &) = delete;
	Reader &operator=(const Reader &) = delete;

	// Opens path, checks the magic and the Header, and loads the summary if
	// the file ends with a valid footer (its CRC checked). Without a valid
	// summary it hops over the top-level records (prefixes only, no
	// decompression) so that metadata(), schemas() and channels() are complete
	// right after open() for everything written outside chunks. A file that is
	// only a prefix of the magic or of the Header (a cut) opens, reads as empty
	// and reports truncated(). A damaged Header (or one damaged magic byte) is
	// reported and passed over if a valid record follows. Returns 0, -EBADMSG
	// (not MCAP: wrong magic, or no Header and nothing readable after the
	// magic), or the -errno of open/fstat/pread.
	int open(const std::string &path);
	void close();

	// Reads the next message in file order (the order they were written).
	// Returns 1 with *out filled, 0 at the end (the footer, or a cut or
	// garbage tail: see truncated()), -EINVAL (not open), or a pread -errno
	// (sticky). Damage is passed over and reported in damage(), never an error.
	int next(Message *out);

	const std::string &profile() const { return profile_; }
	const std::string &library() const { return library_; }
	// Grow as records are read; after open() they already hold what the
	// summary lists, if the file has one.
	const std::map<uint16_t, Channel> &channels() const { return channels_; }
	const std::map<uint16_t, Schema> &schemas() const { return schemas_; }
	// Metadata records (name, key/values) in file order.
	std::vector<std::pair<std::string, KeyValues>> metadata() const;
	// True once the reader hit the end of the file without a valid footer and
	// trailing magic (the file was cut, or ends in garbage).
	bool truncated() const { return truncated_; }
	const ReaderStats &stats() const { return stats_; }
	// Damage found so far, in file order; complete once next() returned 0.
	// Damage to the footer or the summary is known right after open().
	const std::vector<Damage> &damage() const { return damage_; }
	// True on any CRC error, skipped bytes, resync or truncation: what a
	// command bases "the file is damaged" (exit status 1) on.
	bool damaged() const;
	// The file ends with a valid footer and summary (CRC checked).
	bool hasSummary() const { return summary_ok_; }
	// Statistics.message_count of a valid summary, -1 without one: with
	// stats().messages a caller can say "N of M messages".
	int64_t expectedMessages() const { return expected_messages_; }

private:
	// A chunk the summary's ChunkIndex lists.
	struct IndexedChunk {
		uint64_t offset, length, start_ns, end_ns;
		uint64_t index_offset, index_length; // its MessageIndex records
	};
	enum class Len { Trusted, Suspect, Garbage };

	int readAt(uint64_t offset, size_t n, void *dst);
	int step(Message *out);
	int handleRecord(uint8_t opcode, Message *out);
	int nextInChunk(Message *out);
	const char *loadChunk(uint64_t at, size_t n, bool cut, bool *crc_bad);
	bool decodeChunkAt(uint64_t at, uint64_t len, std::vector<uint8_t> *out);
	uint64_t repairChunk(uint64_t at, uint64_t len, bool retry_declared, std::vector<uint8_t> *out);
	void recoverChunk(uint64_t at, uint64_t len, const char *why, bool crc_bad, bool opcode_bad);
	bool acceptExtended(uint8_t opcode, const uint8_t *p, size_t n);
	void lostFraming(uint64_t at, uint8_t opcode, uint64_t len, Len trust, const std::string &why);
	void skipDamaged(uint64_t at, uint64_t resume, uint8_t opcode, Damage d);
	uint64_t resumeAfter(uint64_t at, uint64_t len, Len trust);
	uint64_t scanFrom(uint64_t from);
	bool targetAt(uint64_t x, uint8_t opcode, uint64_t len, const uint8_t *mem, size_t mem_n);
	bool targetAtOffset(uint64_t x);
	bool checksOutAt(uint64_t x);
	bool plausibleAt(uint64_t x);
	bool listedStart(uint64_t x);
	bool singleRecord(uint64_t at, uint64_t resume, uint8_t opcode);
	void lostFromIndex(uint64_t from, uint64_t to, Damage *d);
	int64_t indexedMessages(const IndexedChunk &c);
	void addDamage(Damage d, bool wait_for_index);
	void countIndex(const uint8_t *p, size_t n);
	int openHeader();
	void loadSummary();
	void hopScan();
	void addSchema(const uint8_t *p, size_t n);
	void addChannel(const uint8_t *p, size_t n);
	void parseMetadata(uint64_t offset, const uint8_t *p, size_t n);
	int endOfFile(uint64_t at, bool cut, const std::string &why);

	int fd_ = -1;
	int err_ = 0;
	uint64_t size_ = 0;     // file size at open()
	uint64_t pos_ = 0;      // offset of the next record
	uint64_t rec_pos_ = 0;  // offset of the record in rec_
	uint32_t crc_ = 0;      // CRC32 of the bytes read, up to DataEnd
	uint64_t crc_pos_ = 0;  // crc_ covers [0, crc_pos_); a skip breaks the chain
	bool data_end_ = false; // DataEnd seen: stop the CRC
	bool done_ = false;
	bool truncated_ = false;
	bool has_chunks_ = false; // the file holds chunks: a top-level Message is damage
	std::vector<uint8_t> rec_;     // content of the current record
	std::vector<uint8_t> chunk_;   // decompressed records of the current chunk
	std::vector<uint8_t> scratch_; // records of chunks checked as resync targets
	std::vector<uint8_t> scan_;    // block buffer of the resync scan
	std::vector<uint8_t> probe_;   // content of records checked off the main path
	size_t chunk_pos_ = 0;
	uint64_t chunk_at_ = 0; // file offset of the chunk in chunk_
	uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0; // its header's time range
	bool chunk_cut_ = false;
	std::string profile_, library_;
	std::map<uint16_t, Channel> channels_;
	std::map<uint16_t, Schema> schemas_;
	std::map<uint64_t, std::pair<std::string, KeyValues>> metadata_; // by file offset
	ReaderStats stats_;
	std::vector<Damage> damage_;
	// Damage whose lost messages are counted from the MessageIndex records
	// that follow it (no summary): index into damage_, or -1.
	long pending_ = -1;
	bool pending_times_ = false; // ... and its log-time range from their entries
	// Summary, when valid.
	bool summary_ok_ = false;
	uint64_t summary_start_ = 0;
	int64_t expected_messages_ = -1;
	std::vector<IndexedChunk> index_;                   // by offset
	std::vector<std::pair<uint64_t, uint8_t>> starts_; // record starts it lists, by offset
	// Resync scans done: from -> first target found (UINT64_MAX: none), so
	// that open()'s hop-scan and next() never scan the same bytes twice.
	std::map<uint64_t, uint64_t> scanned_;
	std::unique_ptr<detail::Decompressor> codec_; // kept across open()s
};

} // namespace bb::mcap
