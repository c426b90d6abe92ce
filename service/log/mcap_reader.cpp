// SPDX-License-Identifier: MIT
#include <bb/log/mcap_reader.h>

#include "byte_io.h"
#include "codec.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bb::mcap {

using namespace detail;

namespace {

constexpr uint8_t op(Opcode o)
{
	return static_cast<uint8_t>(o);
}

constexpr uint64_t kNone = UINT64_MAX; // no place to resume: the rest is a cut or garbage
constexpr size_t kPre = kRecordPrefixBytes;
// Chunk content before the records, with an empty compression string.
constexpr size_t kChunkFixedBytes = 8 + 8 + 8 + 4 + 4 + 8;
// A resync candidate other than a chunk is read whole to check it; one
// larger than this is not worth it (the next chunk will do).
constexpr uint64_t kMaxCheckedRecord = 1 << 20;
constexpr size_t kScanBlock = 1 << 20;

uint32_t crc(uint32_t c, const uint8_t *p, size_t n)
{
	return static_cast<uint32_t>(crc32_z(c, p, n));
}

// Opcodes the spec defines for records after the Header.
bool defined(uint8_t o)
{
	return o >= op(Opcode::Footer) && o <= op(Opcode::DataEnd);
}

const char *opName(uint8_t o)
{
	static const char *const names[] = {"", "Header", "Footer", "Schema", "Channel", "Message",
					    "Chunk", "MessageIndex", "ChunkIndex", "Attachment", "AttachmentIndex",
					    "Statistics", "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd"};
	return o >= 1 && o <= op(Opcode::DataEnd) ? names[o] : "undefined";
}

std::string hex2(uint8_t o)
{
	char b[8];
	std::snprintf(b, sizeof b, "0x%02x", o);
	return b;
}

void skip(ByteReader &b, uint64_t k)
{
	if (b.need(k))
		b.pos += static_cast<size_t>(k);
}

void skipStr(ByteReader &b)
{
	const uint32_t n = b.u32();
	skip(b, n);
}

// A Map: u32 byte length, then entries that fill it exactly (string pairs,
// or entries of a fixed size).
void skipMap(ByteReader &b, size_t fixed_entry = 0)
{
	const uint32_t len = b.u32();
	if (!b.need(len))
		return;
	if (fixed_entry) {
		b.ok = len % fixed_entry == 0;
	} else {
		ByteReader m(b.p + b.pos, len);
		while (m.ok && m.left() > 0) {
			skipStr(m);
			skipStr(m);
		}
		b.ok = m.ok;
	}
	b.pos += len;
}

// The fields of a Chunk record's content before its records.
struct ChunkHeader {
	uint64_t start_ns = 0, end_ns = 0, usize = 0;
	uint32_t crc = 0;
	std::string compression;
	uint64_t rlen = 0;
	size_t records_at = 0; // offset of the records in the content
};

bool parseChunkHeader(const uint8_t *p, size_t n, ChunkHeader *h)
{
	ByteReader b(p, n);
	h->start_ns = b.u64();
	h->end_ns = b.u64();
	h->usize = b.u64();
	h->crc = b.u32();
	h->compression = b.str(); // checks the length against n before copying
	h->rlen = b.u64();
	h->records_at = b.pos;
	return b.ok;
}

// The header's records_length agrees with the record length: two
// independent length fields, so a corrupt one shows.
bool framed(const ChunkHeader &h, uint64_t len)
{
	return h.rlen <= len && h.records_at + h.rlen == len;
}

bool decodable(const ChunkHeader &h)
{
	const std::string &c = h.compression;
	return h.usize <= kMaxRecordBytes && ((c.empty() && h.usize == h.rlen) || c == "zstd" || c == "lz4");
}

enum Shape { kBad, kExtended, kExact };

// Whether a record's content parses as its opcode says, so that every
// length inside agrees with the record length: how a corrupt length shows
// on records that carry no CRC. kExtended: it parses with bytes left over,
// which the spec allows (fields added within major version 0), but which is
// also what a corrupt, larger length looks like.
Shape shape(uint8_t o, const uint8_t *p, size_t n)
{
	ByteReader b(p, n);
	switch (static_cast<Opcode>(o)) {
	case Opcode::Header:
		skipStr(b);
		skipStr(b);
		break;
	case Opcode::Footer:
		return n < 20 ? kBad : n == 20 ? kExact : kExtended;
	case Opcode::Schema:
		b.u16();
		skipStr(b);
		skipStr(b);
		skipStr(b); // data: u32 length-prefixed bytes
		break;
	case Opcode::Channel:
		b.u16();
		b.u16();
		skipStr(b);
		skipStr(b);
		skipMap(b);
		break;
	case Opcode::Message:
		return n >= kMessageHeaderBytes ? kExact : kBad;
	case Opcode::Chunk: {
		ChunkHeader h;
		if (!parseChunkHeader(p, n, &h) || h.rlen > n - h.records_at)
			return kBad;
		return framed(h, n) ? kExact : kExtended;
	}
	case Opcode::MessageIndex: {
		b.u16();
		const uint32_t k = b.u32();
		if (!b.ok || k % 16 != 0 || k > b.left())
			return kBad;
		return k == b.left() ? kExact : kExtended;
	}
	case Opcode::ChunkIndex:
		skip(b, 32); // start and end time, chunk offset and length
		skipMap(b, 10);
		b.u64();
		skipStr(b);
		skip(b, 16);
		break;
	case Opcode::Attachment: {
		skip(b, 16);
		skipStr(b);
		skipStr(b);
		const uint64_t k = b.u64();
		skip(b, k);
		b.u32();
		break;
	}
	case Opcode::AttachmentIndex:
		skip(b, 40);
		skipStr(b);
		skipStr(b);
		break;
	case Opcode::Statistics:
		skip(b, 8 + 2 + 4 + 4 + 4 + 4 + 8 + 8);
		skipMap(b, 10);
		break;
	case Opcode::Metadata:
		skipStr(b);
		skipMap(b);
		break;
	case Opcode::MetadataIndex:
		skip(b, 16);
		skipStr(b);
		break;
	case Opcode::SummaryOffset:
		skip(b, 17);
		break;
	case Opcode::DataEnd:
		skip(b, 4);
		break;
	default:
		return kBad;
	}
	if (!b.ok)
		return kBad;
	return b.left() == 0 ? kExact : kExtended;
}

bool parseSchema(const uint8_t *p, size_t n, Schema *s)
{
	ByteReader b(p, n);
	s->id = b.u16();
	s->name = b.str();
	s->encoding = b.str();
	s->data = b.str();
	return b.ok && s->id != 0; // id 0 is invalid and ignored (spec)
}

bool parseChannel(const uint8_t *p, size_t n, Channel *c)
{
	ByteReader b(p, n);
	c->id = b.u16();
	c->schema_id = b.u16();
	c->topic = b.str();
	c->message_encoding = b.str();
	c->metadata = b.map();
	return b.ok;
}

bool parseMessage(const uint8_t *p, size_t n, Message *m)
{
	ByteReader b(p, n);
	m->channel_id = b.u16();
	m->sequence = b.u32();
	m->log_time_ns = b.u64();
	m->publish_time_ns = b.u64();
	if (!b.ok)
		return false;
	m->data.assign(p + b.pos, p + n);
	return true;
}

} // namespace

std::string describeDamage(const Damage &d)
{
	std::string s = "offset " + std::to_string(d.offset);
	if (d.bytes)
		s += ", " + std::to_string(d.bytes) + " bytes";
	s += ": " + d.reason;
	if (d.messages_lost > 0)
		s += "; " + std::to_string(d.messages_lost) + " messages lost";
	else if (d.messages_lost == 0)
		s += "; no messages lost";
	else
		s += "; messages lost: unknown";
	if (d.t_start_ns || d.t_end_ns) {
		char b[96];
		std::snprintf(b, sizeof b, " (log time %llu.%09llu to %llu.%09llu s)",
			      (unsigned long long)(d.t_start_ns / 1000000000), (unsigned long long)(d.t_start_ns % 1000000000),
			      (unsigned long long)(d.t_end_ns / 1000000000), (unsigned long long)(d.t_end_ns % 1000000000));
		s += b;
	}
	return s;
}

Reader::Reader() = default;

Reader::~Reader()
{
	close();
}

void Reader::close()
{
	if (fd_ >= 0)
		::close(fd_);
	fd_ = -1;
	err_ = 0;
	size_ = pos_ = rec_pos_ = 0;
	crc_ = 0;
	crc_pos_ = 0;
	data_end_ = done_ = truncated_ = chunk_cut_ = has_chunks_ = false;
	rec_.clear();
	chunk_.clear();
	chunk_pos_ = 0;
	chunk_at_ = 0;
	profile_.clear();
	library_.clear();
	channels_.clear();
	schemas_.clear();
	metadata_.clear();
	stats_ = ReaderStats();
	damage_.clear();
	pending_ = -1;
	pending_times_ = false;
	summary_ok_ = false;
	summary_start_ = 0;
	expected_messages_ = -1;
	index_.clear();
	starts_.clear();
	scanned_.clear();
}

bool Reader::damaged() const
{
	return !damage_.empty() || truncated_ || stats_.crc_errors || stats_.chunk_decode_errors || stats_.resyncs ||
	       stats_.bytes_skipped;
}

// A read error is sticky: next() returns it.
int Reader::readAt(uint64_t offset, size_t n, void *dst)
{
	auto *b = static_cast<uint8_t *>(dst);
	for (size_t done = 0; done < n;) {
		const ssize_t r = ::pread(fd_, b + done, n - done, static_cast<off_t>(offset + done));
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0) {
			const int e = r < 0 ? -errno : -EIO; // EIO: the file shrank under us
			if (err_ == 0)
				err_ = e;
			return e;
		}
		done += static_cast<size_t>(r);
	}
	return 0;
}

int Reader::open(const std::string &path)
{
	close();
	fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
	if (fd_ < 0) {
		const int ret = -errno;
		close();
		return ret;
	}
	struct stat st;
	if (::fstat(fd_, &st) < 0) {
		const int ret = -errno;
		close();
		return ret;
	}
	size_ = static_cast<uint64_t>(st.st_size);
	int ret = openHeader();
	if (ret == 0 && !done_) {
		loadSummary();
		if (!summary_ok_)
			hopScan();
	}
	if (ret == 0)
		ret = err_;
	if (ret < 0) {
		close();
		return ret;
	}
	return 0;
}

// Checks the magic and reads the Header; pos_ is then the first record after
// it. Returns 0 (done_ for a file cut inside them), -EBADMSG, or -errno.
int Reader::openHeader()
{
	uint8_t head[sizeof kMagic + kPre];
	const size_t k = static_cast<size_t>(std::min<uint64_t>(size_, sizeof head));
	int ret = readAt(0, k, head);
	if (ret < 0)
		return ret;
	const size_t m = std::min(k, sizeof kMagic);
	int wrong = 0;
	for (size_t i = 0; i < m; ++i)
		wrong += head[i] != kMagic[i];
	crc_ = crc(0, head, m);
	pos_ = crc_pos_ = m;
	if (k < sizeof head) {
		// A cut file may hold only part of the magic and of the Header
		// prefix; that still is our file.
		if (wrong || (k > sizeof kMagic && head[sizeof kMagic] != op(Opcode::Header)))
			return -EBADMSG;
		return endOfFile(m, true, "file cut inside the magic or the Header");
	}
	const uint8_t o = head[sizeof kMagic];
	const uint64_t len = getLe(head + sizeof kMagic + 1, 8);
	const uint64_t left = size_ - sizeof head;
	if (o == op(Opcode::Header) && len <= left && len <= kMaxRecordBytes) {
		rec_.resize(static_cast<size_t>(len));
		if ((ret = readAt(sizeof head, rec_.size(), rec_.data())) < 0)
			return ret;
		const Shape sh = shape(o, rec_.data(), rec_.size());
		if (sh == kExact || (sh == kExtended && checksOutAt(sizeof head + len))) {
			ByteReader b(rec_.data(), rec_.size());
			profile_ = b.str();
			library_ = b.str();
			// One damaged byte of the magic in front of a good Header
			// is damage; more is not an MCAP file.
			if (wrong > 1)
				return -EBADMSG;
			crc_ = crc(crc_, head + sizeof kMagic, kPre);
			crc_ = crc(crc_, rec_.data(), rec_.size());
			pos_ = crc_pos_ = sizeof head + len;
			if (wrong)
				addDamage({0, 0, "leading magic damaged", 0, 0, 0}, false);
			return 0;
		}
	}
	if (wrong)
		return -EBADMSG;
	// The magic is right but no good Header follows: a damaged Header when a
	// valid record follows, a cut one when nothing does, else not ours.
	const uint64_t resume = scanFrom(sizeof kMagic + 1);
	if (err_)
		return err_;
	if (resume == kNone) {
		if (o == op(Opcode::Header) && len > left)
			return endOfFile(sizeof kMagic, true, "file cut inside the Header");
		return -EBADMSG;
	}
	Damage d;
	d.reason = "Header record damaged";
	skipDamaged(sizeof kMagic, resume, o, d);
	return 0;
}

// Keeps the first definition of an id: the summary's (CRC-checked) comes
// first when there is one, a damaged copy in the data section must not
// replace it.
void Reader::addSchema(const uint8_t *p, size_t n)
{
	Schema s;
	if (parseSchema(p, n, &s))
		schemas_.emplace(s.id, std::move(s));
}

void Reader::addChannel(const uint8_t *p, size_t n)
{
	Channel c;
	if (parseChannel(p, n, &c))
		channels_.emplace(c.id, std::move(c));
}

void Reader::parseMetadata(uint64_t offset, const uint8_t *p, size_t n)
{
	ByteReader b(p, n);
	std::string name = b.str();
	KeyValues kv = b.map();
	if (b.ok)
		metadata_[offset] = {std::move(name), std::move(kv)};
}

std::vector<std::pair<std::string, KeyValues>> Reader::metadata() const
{
	std::vector<std::pair<std::string, KeyValues>> v;
	for (const auto &[offset, m] : metadata_)
		v.push_back(m);
	return v;
}

int Reader::next(Message *out)
{
	if (fd_ < 0)
		return -EINVAL;
	while (err_ == 0) {
		if (chunk_pos_ < chunk_.size()) {
			if (nextInChunk(out))
				return 1;
			continue;
		}
		if (done_)
			return 0;
		const int r = step(out);
		if (r < 0 && err_ == 0)
			err_ = r;
		else if (r > 0)
			return 1;
	}
	return err_;
}

// Reads and handles the record at pos_. Returns 1 with *out filled, 0 to go
// on (pos_ has moved on, past damage too), or a pread -errno.
int Reader::step(Message *out)
{
	const uint64_t at = pos_;
	if (size_ - at < kPre)
		return endOfFile(at, true,
				 at == size_ ? "file ends without a footer" : "file cut inside a record prefix");
	uint8_t pre[kPre];
	int ret = readAt(at, sizeof pre, pre);
	if (ret < 0)
		return ret;
	const uint8_t o = pre[0];
	const uint64_t len = getLe(pre + 1, 8);
	const uint64_t left = size_ - at - kPre;
	// Opcode 0 is reserved: what a power cut leaves when the file size was
	// extended but the data blocks never reached the disk (zeros).
	if (o == 0) {
		lostFraming(at, o, len, Len::Garbage, "zero bytes where a record should start");
		return 0;
	}
	if (len > left || len > kMaxRecordBytes) {
		const char *why = len > left ? "runs past the end of the file" : "is longer than kMaxRecordBytes";
		if (o == op(Opcode::Chunk))
			recoverChunk(at, len, (std::string("chunk ") + why).c_str(), false, false);
		else
			lostFraming(at, o, len, defined(o) ? Len::Suspect : Len::Garbage,
				    std::string(defined(o) ? opName(o) : "record") + " record " + why);
		return 0;
	}
	rec_.resize(static_cast<size_t>(len));
	if ((ret = readAt(at + kPre, rec_.size(), rec_.data())) < 0)
		return ret;
	rec_pos_ = at;
	pos_ = at + kPre + len;
	if (!data_end_ && o != op(Opcode::DataEnd)) {
		if (crc_pos_ == at) {
			crc_ = crc(crc_, pre, sizeof pre);
			crc_ = crc(crc_, rec_.data(), rec_.size());
			crc_pos_ = pos_;
		} else {
			crc_pos_ = kNone; // bytes were skipped: DataEnd's CRC cannot be checked
		}
	}
	return handleRecord(o, out);
}

// A record that parses with bytes left over is a newer writer's extension
// if a record that checks out follows it, else a corrupt, larger length.
// (A defined opcode byte alone would pass one time in 18.)
bool Reader::acceptExtended(uint8_t o, const uint8_t *p, size_t n)
{
	const Shape s = shape(o, p, n);
	return s == kExact || (s == kExtended && checksOutAt(pos_));
}

bool Reader::checksOutAt(uint64_t x)
{
	return listedStart(x) || targetAtOffset(x);
}

int Reader::handleRecord(uint8_t opcode, Message *out)
{
	const uint8_t *p = rec_.data();
	const size_t n = rec_.size();
	const uint64_t at = rec_pos_;
	if (opcode != op(Opcode::MessageIndex))
		pending_ = -1;
	switch (static_cast<Opcode>(opcode)) {
	case Opcode::Schema:
		if (!acceptExtended(opcode, p, n))
			break;
		addSchema(p, n);
		return 0;
	case Opcode::Channel:
		if (!acceptExtended(opcode, p, n))
			break;
		addChannel(p, n);
		return 0;
	case Opcode::Message: {
		// A chunk whose opcode byte turned into 0x05 would read as one
		// absurd message; its header gives it away.
		ChunkHeader h;
		if (n >= kChunkFixedBytes && parseChunkHeader(p, n, &h) && framed(h, n) && decodable(h)) {
			recoverChunk(at, n, "Chunk record with a damaged opcode", false, true);
			return 0;
		}
		// Our files have no messages outside chunks: in a chunked file,
		// one whose content is a well-formed record of another kind is
		// that record with a damaged opcode, not a message.
		if (has_chunks_ && n >= kMessageHeaderBytes) {
			for (Opcode t : {Opcode::MessageIndex, Opcode::Metadata, Opcode::Schema, Opcode::Channel})
				if (shape(op(t), p, n) == kExact) {
					lostFraming(at, opcode, n, Len::Trusted,
						    std::string(opName(op(t))) + " record with a damaged opcode");
					return 0;
				}
		}
		if (!parseMessage(p, n, out))
			break;
		stats_.messages++;
		return 1;
	}
	case Opcode::Chunk: {
		has_chunks_ = true;
		bool crc_bad = false;
		if (const char *why = loadChunk(at, n, false, &crc_bad)) {
			recoverChunk(at, n, why, crc_bad, false);
			return 0;
		}
		ChunkHeader h;
		parseChunkHeader(p, n, &h);
		if (!framed(h, n) && !checksOutAt(pos_)) {
			// It decoded from its records_length, but nothing follows
			// the declared end: the record length is what is corrupt.
			pos_ = at + kPre + h.records_at + h.rlen;
			addDamage({at, 0, "chunk record length damaged; chunk decoded from its header", h.start_ns,
				   h.end_ns, 0},
				  false);
		}
		stats_.chunks++;
		return 0;
	}
	case Opcode::MessageIndex:
		if (!acceptExtended(opcode, p, n))
			break;
		if (pending_ >= 0)
			countIndex(p, n);
		return 0;
	case Opcode::Metadata:
		if (!acceptExtended(opcode, p, n))
			break;
		parseMetadata(at, p, n);
		return 0;
	case Opcode::DataEnd:
		if (!acceptExtended(opcode, p, n))
			break;
		// Its CRC covers every byte before it, the leading magic
		// included; after a skip it cannot be checked (and the damage
		// is reported already).
		if (crc_pos_ == at && getLe(p, 4) != 0 && getLe(p, 4) != crc_) {
			stats_.data_crc_errors++;
			stats_.crc_errors++;
			const bool reported = !damage_.empty() && damage_.front().offset < at;
			if (!reported)
				addDamage({at, 0,
					   "data-section CRC mismatch: a byte no other check covers changed (a chunk "
					   "header's times, an index, a definition, metadata or the Header)",
					   0, 0, 0},
					  false);
		}
		data_end_ = true;
		return 0;
	case Opcode::Footer: {
		if (n != 20)
			break;
		uint8_t magic[sizeof kMagic];
		const bool ok = size_ - pos_ >= sizeof magic && readAt(pos_, sizeof magic, magic) == 0 &&
				std::memcmp(magic, kMagic, sizeof magic) == 0;
		if (ok)
			return endOfFile(pos_ + sizeof magic, false, "");
		return endOfFile(pos_, true, "trailing magic damaged or missing");
	}
	case Opcode::Attachment:
	case Opcode::AttachmentIndex:
	case Opcode::ChunkIndex:
	case Opcode::Statistics:
	case Opcode::MetadataIndex:
	case Opcode::SummaryOffset:
		if (!acceptExtended(opcode, p, n))
			break;
		return 0; // not needed to replay
	default: // the Header again, or an opcode the spec does not define
		lostFraming(at, opcode, n, opcode == op(Opcode::Header) ? Len::Suspect : Len::Garbage,
			    "record with " + std::string(opcode == op(Opcode::Header) ? "a second Header opcode"
										   : "undefined opcode " + hex2(opcode)));
		return 0;
	}
	lostFraming(at, opcode, n, Len::Suspect, std::string(opName(opcode)) + " record malformed");
	return 0;
}

// Decodes the chunk at `at` whose content (or, when cut, its first n bytes)
// is in rec_. Returns nullptr when it decoded and matched its CRC, else why
// not (*crc_bad: a CRC mismatch). A cut chunk yields whatever complete
// records its front decodes to.
const char *Reader::loadChunk(uint64_t at, size_t n, bool cut, bool *crc_bad)
{
	ChunkHeader h;
	const bool ok = parseChunkHeader(rec_.data(), n, &h);
	chunk_.clear();
	chunk_pos_ = 0;
	chunk_cut_ = cut;
	chunk_at_ = at;
	chunk_start_ns_ = h.start_ns;
	chunk_end_ns_ = h.end_ns;
	if (cut)
		h.rlen = std::min<uint64_t>(h.rlen, n - std::min(n, h.records_at));
	if (!ok || h.rlen > n - h.records_at)
		return "chunk header malformed";
	if (h.usize > kMaxRecordBytes)
		return "chunk declares more than kMaxRecordBytes";
	if (!codec_)
		codec_ = std::make_unique<Decompressor>();
	const int r = codec_->decompress(h.compression, rec_.data() + h.records_at, static_cast<size_t>(h.rlen),
					 static_cast<size_t>(h.usize), &chunk_);
	if (cut) {
		stats_.partial_chunks += chunk_.empty() ? 0 : 1;
		return nullptr;
	}
	const bool bad = r == 0 && h.crc != 0 && crc(0, chunk_.data(), chunk_.size()) != h.crc;
	if (r < 0 || bad) {
		chunk_.clear();
		*crc_bad = bad;
		if (bad)
			return "chunk CRC mismatch";
		return r == -ENOMSG ? "unknown chunk compression" : "chunk does not decompress to its declared size";
	}
	return nullptr;
}

// Decodes the chunk at `at` as if its content length were len (its
// records_length then len minus its header) and checks its CRC; *out holds
// the records on success. For repairs and resync candidates.
bool Reader::decodeChunkAt(uint64_t at, uint64_t len, std::vector<uint8_t> *out)
{
	out->clear();
	if (len > size_ - at - kPre || len > kMaxRecordBytes || len < kChunkFixedBytes)
		return false;
	probe_.resize(static_cast<size_t>(len));
	if (readAt(at + kPre, probe_.size(), probe_.data()) < 0)
		return false;
	ChunkHeader h;
	if (!parseChunkHeader(probe_.data(), probe_.size(), &h))
		return false;
	h.rlen = len - h.records_at;
	if (!decodable(h))
		return false;
	if (!codec_)
		codec_ = std::make_unique<Decompressor>();
	const int r = codec_->decompress(h.compression, probe_.data() + h.records_at, static_cast<size_t>(h.rlen),
					 static_cast<size_t>(h.usize), out);
	// Without a CRC (0: not computed) an exact decode that a record follows
	// is the best evidence there is.
	const bool ok = r == 0 && (h.crc != 0 ? crc(0, out->data(), out->size()) == h.crc : plausibleAt(at + kPre + len));
	if (!ok)
		out->clear();
	return ok;
}

// One of a chunk's two length fields is corrupt when they disagree: try the
// record length implied by records_length, and records_length implied by
// the record length (retry_declared: also when they agree, for a chunk whose
// opcode byte was damaged). Returns the content length that decoded to the
// CRC, or kNone.
uint64_t Reader::repairChunk(uint64_t at, uint64_t len, bool retry_declared, std::vector<uint8_t> *out)
{
	const uint64_t left = size_ - at - kPre;
	uint8_t head[kChunkFixedBytes + 64];
	const size_t k = static_cast<size_t>(std::min<uint64_t>({len, left, sizeof head}));
	ChunkHeader h;
	if (readAt(at + kPre, k, head) < 0 || !parseChunkHeader(head, k, &h))
		return kNone;
	const uint64_t implied = h.records_at + h.rlen;
	if (implied >= h.records_at && implied != len && decodeChunkAt(at, implied, out))
		return implied;
	if ((retry_declared || implied != len) && len >= h.records_at && decodeChunkAt(at, len, out))
		return len;
	return kNone;
}

// The chunk at `at` (declared content length len) is damaged: its length
// runs past the end or kMaxRecordBytes, its header disagrees with it, or it
// does not decode to its CRC (why). A corrupt length field is repaired when
// the chunk then decodes to its CRC; otherwise the chunk is skipped, and
// when it is the cut at the end of the file its front is salvaged.
void Reader::recoverChunk(uint64_t at, uint64_t len, const char *why, bool crc_bad, bool opcode_bad)
{
	const uint64_t left = size_ - at - kPre;
	const uint64_t fixed = repairChunk(at, len, opcode_bad, &chunk_);
	if (err_)
		return;
	uint8_t head[kChunkFixedBytes + 64];
	const size_t k = static_cast<size_t>(std::min<uint64_t>({len, left, sizeof head}));
	ChunkHeader h;
	const bool hdr = readAt(at + kPre, k, head) == 0 && parseChunkHeader(head, k, &h);
	if (fixed != kNone) {
		chunk_pos_ = 0;
		chunk_cut_ = false;
		chunk_at_ = at;
		has_chunks_ = true;
		stats_.chunks++;
		pos_ = at + kPre + fixed;
		addDamage({at, 0,
			   opcode_bad ? "Chunk record with a damaged opcode; chunk decoded"
				      : "chunk length field damaged; chunk decoded from its header",
			   h.start_ns, h.end_ns, 0},
			  false);
		return;
	}
	Damage d;
	d.reason = why;
	if (hdr) {
		d.t_start_ns = h.start_ns;
		d.t_end_ns = h.end_ns;
	}
	const bool fits = len <= left && len <= kMaxRecordBytes;
	const bool trusted = fits && hdr && framed(h, len);
	const uint64_t resume = resumeAfter(at, len, trusted ? Len::Trusted : Len::Suspect);
	if (err_)
		return;
	if (resume == kNone && len > left && !opcode_bad) {
		// Nothing readable follows: this is the cut at the end of the
		// file. Its complete leading records are still good.
		const size_t n = static_cast<size_t>(std::min<uint64_t>(left, kMaxRecordBytes));
		rec_.resize(n);
		bool unused = false;
		if (readAt(at + kPre, n, rec_.data()) == 0)
			loadChunk(at, n, true, &unused);
		d.reason = "file cut inside a chunk; its complete leading records are read";
		d.offset = at;
		d.bytes = size_ - at;
		d.messages_lost = -1;
		if (summary_ok_)
			lostFromIndex(at, size_, &d);
		stats_.undecodable_bytes += size_ - at;
		truncated_ = true;
		done_ = true;
		pos_ = size_;
		addDamage(std::move(d), false);
		return;
	}
	if (crc_bad) {
		stats_.chunk_crc_errors++;
		stats_.crc_errors++;
	} else {
		stats_.chunk_decode_errors++;
	}
	skipDamaged(at, resume, op(Opcode::Chunk), std::move(d));
}

// The framing is lost at `at`: a record (opcode o, declared content length
// len, as trustworthy as `trust` says) that cannot be read as what it says.
// A chunk whose opcode byte is damaged is recognised by its header;
// anything else is skipped to where the framing resumes.
void Reader::lostFraming(uint64_t at, uint8_t o, uint64_t len, Len trust, const std::string &why)
{
	pending_ = -1;
	const uint64_t left = size_ - at - kPre;
	if (o != op(Opcode::Chunk) && len <= left && len <= kMaxRecordBytes && len >= kChunkFixedBytes) {
		uint8_t head[kChunkFixedBytes + 64];
		const size_t k = static_cast<size_t>(std::min<uint64_t>(len, sizeof head));
		ChunkHeader h;
		if (readAt(at + kPre, k, head) == 0 && parseChunkHeader(head, k, &h) && framed(h, len) &&
		    decodable(h)) {
			recoverChunk(at, len, "Chunk record with a damaged opcode", false, true);
			return;
		}
	}
	Damage d;
	d.reason = why;
	const uint64_t resume = resumeAfter(at, len, trust);
	if (err_)
		return;
	skipDamaged(at, resume, o, std::move(d));
}

// Where to read on after the damaged record at `at`: its declared end if
// that checks out (for a trusted length, a record must merely start there),
// else the next record start the summary lists, else the next record a scan
// finds, else, for a length that may be right, its declared end. kNone: no
// readable record follows.
uint64_t Reader::resumeAfter(uint64_t at, uint64_t len, Len trust)
{
	const bool fits = len <= size_ - at - kPre && len <= kMaxRecordBytes;
	const uint64_t end = fits ? at + kPre + len : kNone;
	if (fits && (trust == Len::Trusted ? plausibleAt(end) : checksOutAt(end)))
		return end;
	if (summary_ok_) {
		auto it = std::upper_bound(starts_.begin(), starts_.end(), std::make_pair(at, uint8_t(0xff)));
		for (; it != starts_.end(); ++it) {
			uint8_t o = 0;
			if (readAt(it->first, 1, &o) == 0 && o == it->second)
				return it->first;
		}
	}
	const uint64_t y = scanFrom(at + 1);
	if (y != kNone)
		return y;
	return fits && trust != Len::Garbage ? end : kNone;
}

bool Reader::listedStart(uint64_t x)
{
	auto it = std::lower_bound(starts_.begin(), starts_.end(), std::make_pair(x, uint8_t(0)));
	uint8_t o = 0;
	return it != starts_.end() && it->first == x && readAt(x, 1, &o) == 0 && o == it->second;
}

// A record could start at x: the end of the file, or a defined opcode (its
// length may run past the end: a cut).
bool Reader::plausibleAt(uint64_t x)
{
	if (x >= size_)
		return x == size_;
	uint8_t o = 0;
	return readAt(x, 1, &o) == 0 && defined(o);
}

bool Reader::targetAtOffset(uint64_t x)
{
	if (x == size_)
		return true;
	uint8_t pre[kPre];
	if (x > size_ || size_ - x < kPre || readAt(x, sizeof pre, pre) < 0)
		return false;
	const uint64_t len = getLe(pre + 1, 8);
	if (len > size_ - x - kPre || len > kMaxRecordBytes)
		return false;
	return targetAt(x, pre[0], len, nullptr, 0);
}

// Whether the record at x (opcode o, content length len, which fits) is a
// safe place to read on from after damage: a chunk that decodes to its CRC,
// the Footer at the very end, or a record whose content parses exactly and
// after which a record starts. Never a Message or a Header: the messages
// inside an uncompressed chunk would pass, and reading them would return
// part of a damaged chunk. mem, if not null, holds mem_n bytes from x.
bool Reader::targetAt(uint64_t x, uint8_t o, uint64_t len, const uint8_t *mem, size_t mem_n)
{
	const uint64_t end = x + kPre + len;
	uint8_t head[kChunkFixedBytes + 64];
	const size_t k = static_cast<size_t>(std::min<uint64_t>(len, sizeof head));
	const uint8_t *c = head;
	if (mem && mem_n >= kPre + k)
		c = mem + kPre;
	else if (readAt(x + kPre, k, head) < 0)
		return false;
	switch (static_cast<Opcode>(o)) {
	case Opcode::Footer: {
		uint8_t magic[sizeof kMagic];
		return len == 20 && end + sizeof kMagic == size_ && readAt(end, sizeof magic, magic) == 0 &&
		       std::memcmp(magic, kMagic, sizeof magic) == 0;
	}
	case Opcode::MessageIndex:
		// Its 4-byte array length must equal its 8-byte record length
		// minus 6; the entries themselves need not be read.
		return len >= 6 && getLe(c + 2, 4) == len - 6 && (len - 6) % 16 == 0 && plausibleAt(end);
	case Opcode::Chunk: {
		ChunkHeader h;
		return parseChunkHeader(c, k, &h) && framed(h, len) && decodable(h) && plausibleAt(end) &&
		       decodeChunkAt(x, len, &scratch_);
	}
	case Opcode::DataEnd:
	case Opcode::SummaryOffset:
	case Opcode::Schema:
	case Opcode::Channel:
	case Opcode::Metadata:
	case Opcode::Statistics:
	case Opcode::ChunkIndex:
	case Opcode::MetadataIndex:
		break;
	default:
		return false;
	}
	if (len > kMaxCheckedRecord || !plausibleAt(end))
		return false;
	if (len <= k)
		return shape(o, c, k) == kExact;
	probe_.resize(static_cast<size_t>(len));
	return readAt(x + kPre, probe_.size(), probe_.data()) == 0 && shape(o, probe_.data(), probe_.size()) == kExact;
}

// The first record at or after `from` that targetAt() accepts, or kNone.
// Reads the file in large blocks; almost every byte is rejected by its value
// or by a length that does not fit, so this runs at memory speed.
uint64_t Reader::scanFrom(uint64_t from)
{
	// A scan from s that found y answers every start in [s, y].
	auto it = scanned_.upper_bound(from);
	if (it != scanned_.begin()) {
		--it;
		if (from >= it->first && from <= it->second)
			return it->second;
	}
	static const std::array<bool, 256> candidate = [] {
		std::array<bool, 256> t{};
		for (Opcode o : {Opcode::Footer, Opcode::Schema, Opcode::Channel, Opcode::Chunk, Opcode::MessageIndex,
				 Opcode::ChunkIndex, Opcode::Statistics, Opcode::Metadata, Opcode::MetadataIndex,
				 Opcode::SummaryOffset, Opcode::DataEnd})
			t[op(o)] = true;
		return t;
	}();
	uint64_t found = kNone;
	scan_.resize(kScanBlock + kPre);
	for (uint64_t base = from; found == kNone && base < size_ && size_ - base >= kPre;) {
		const size_t n = static_cast<size_t>(std::min<uint64_t>(scan_.size(), size_ - base));
		if (readAt(base, n, scan_.data()) < 0)
			return kNone;
		const uint8_t *b = scan_.data();
		const size_t last = n - kPre; // the last position with a whole prefix here
		for (size_t i = 0; i <= last; ++i) {
			// Zeros (what a power cut leaves) go eight at a time.
			if (b[i] == 0 && i + 8 <= last) {
				uint64_t w;
				std::memcpy(&w, b + i, sizeof w);
				if (w == 0) {
					i += 7;
					continue;
				}
			}
			if (!candidate[b[i]])
				continue;
			const uint64_t x = base + i;
			const uint64_t len = getLe(b + i + 1, 8);
			if (len > size_ - x - kPre || len > kMaxRecordBytes)
				continue;
			if (targetAt(x, b[i], len, b + i, n - i)) {
				found = x;
				break;
			}
			if (err_)
				return kNone;
		}
		base += last + 1;
	}
	scanned_[from] = found;
	return found;
}

// Whether [at, resume) is exactly one record that holds no messages (a
// definition, metadata or an index, whatever its prefix says): then the
// damage there lost none.
bool Reader::singleRecord(uint64_t at, uint64_t resume, uint8_t o)
{
	if (resume - at < kPre || resume - at - kPre > kMaxCheckedRecord)
		return false;
	const size_t n = static_cast<size_t>(resume - at - kPre);
	if (n < kMessageHeaderBytes)
		return true; // too small to have held a message
	probe_.resize(n);
	if (readAt(at + kPre, n, probe_.data()) < 0)
		return false;
	for (uint8_t t : {o, op(Opcode::Header), op(Opcode::Schema), op(Opcode::Channel), op(Opcode::MessageIndex),
			  op(Opcode::Metadata), op(Opcode::Statistics), op(Opcode::ChunkIndex),
			  op(Opcode::MetadataIndex)})
		if (t != op(Opcode::Chunk) && t != op(Opcode::Message) && t != op(Opcode::Footer) &&
		    shape(t, probe_.data(), n) == kExact)
			return true;
	return false;
}

// Reports [at, resume) as damaged (resume kNone: the rest of the file, a cut
// or a garbage tail) and moves reading on to resume.
void Reader::skipDamaged(uint64_t at, uint64_t resume, uint8_t o, Damage d)
{
	const uint64_t to = resume == kNone ? size_ : resume;
	d.offset = at;
	d.bytes = to - at;
	stats_.undecodable_bytes += d.bytes;
	uint8_t pre[kPre];
	const bool declared_end = resume != kNone && size_ - at >= kPre && readAt(at, kPre, pre) == 0 &&
				  resume - at - kPre == getLe(pre + 1, 8);
	if (resume != kNone && !declared_end) {
		stats_.resyncs++;
		stats_.bytes_skipped += d.bytes;
	}
	// Without a summary: a record whose opcode and length were right, or
	// whose content is a whole record, of a kind that holds no messages.
	const bool no_messages = (declared_end && (defined(o) || o == op(Opcode::Header)) &&
				  o != op(Opcode::Chunk) && o != op(Opcode::Message)) ||
				 (resume != kNone && o != op(Opcode::Chunk) && singleRecord(at, resume, o));
	// The file ends inside a record of a kind that holds no messages (a
	// power cut during the MessageIndex records after a chunk): no record
	// that checks out follows, so nothing readable was lost with it.
	const bool cut_index = resume == kNone && defined(o) && o != op(Opcode::Chunk) &&
			       o != op(Opcode::Message) && size_ - at >= kPre && readAt(at, kPre, pre) == 0 &&
			       getLe(pre + 1, 8) > size_ - at - kPre && getLe(pre + 1, 8) <= kMaxRecordBytes;
	bool wait = false;
	if (summary_ok_) {
		lostFromIndex(at, to, &d);
	} else if (no_messages || cut_index) {
		d.messages_lost = 0;
	} else if (resume != kNone) {
		// Only chunks are followed by MessageIndex records: those that
		// follow the gap say what it lost.
		wait = true;
	}
	if (resume == kNone) {
		truncated_ = true;
		done_ = true;
		pos_ = size_;
	} else {
		pos_ = resume;
	}
	addDamage(std::move(d), wait);
}

int Reader::endOfFile(uint64_t at, bool cut, const std::string &why)
{
	if (cut) {
		Damage d;
		d.reason = why;
		skipDamaged(at, kNone, 0, std::move(d));
	}
	pos_ = size_;
	done_ = true;
	return 0;
}

void Reader::addDamage(Damage d, bool wait_for_index)
{
	if (d.messages_lost > 0)
		stats_.messages_lost += static_cast<uint64_t>(d.messages_lost);
	// File order: the footer's and summary's damage is found at open().
	auto it = std::upper_bound(damage_.begin(), damage_.end(), d.offset,
				   [](uint64_t off, const Damage &e) { return off < e.offset; });
	const bool unknown_times = d.t_start_ns == 0 && d.t_end_ns == 0;
	it = damage_.insert(it, std::move(d));
	pending_ = wait_for_index ? static_cast<long>(it - damage_.begin()) : -1;
	pending_times_ = wait_for_index && unknown_times;
}

// A MessageIndex record right after a gap belongs to a chunk lost in it.
void Reader::countIndex(const uint8_t *p, size_t n)
{
	Damage &d = damage_[static_cast<size_t>(pending_)];
	const uint64_t k = getLe(p + 2, 4) / 16;
	if (d.messages_lost < 0)
		d.messages_lost = 0;
	d.messages_lost += static_cast<int64_t>(k);
	stats_.messages_lost += k;
	for (uint64_t i = 0; pending_times_ && i < k && 6 + 16 * i + 8 <= n; ++i) {
		const uint64_t t = getLe(p + 6 + 16 * i, 8);
		if (d.t_start_ns == 0 && d.t_end_ns == 0)
			d.t_start_ns = d.t_end_ns = t;
		d.t_start_ns = std::min(d.t_start_ns, t);
		d.t_end_ns = std::max(d.t_end_ns, t);
	}
}

// With a valid summary: the messages and log times of the chunks the index
// lists in [from, to).
void Reader::lostFromIndex(uint64_t from, uint64_t to, Damage *d)
{
	if (index_.empty()) {
		d->messages_lost = expected_messages_ > 0 ? -1 : 0; // -1: a file without chunks
		return;
	}
	int64_t lost = 0;
	bool any = false;
	for (const IndexedChunk &c : index_) {
		if (c.offset >= to)
			break;
		if (c.offset + c.length <= from)
			continue;
		const int64_t k = indexedMessages(c);
		lost = lost < 0 || k < 0 ? -1 : lost + k;
		d->t_start_ns = any ? std::min(d->t_start_ns, c.start_ns) : c.start_ns;
		d->t_end_ns = any ? std::max(d->t_end_ns, c.end_ns) : c.end_ns;
		any = true;
	}
	d->messages_lost = lost;
}

// The number of messages in an indexed chunk, from its MessageIndex records;
// -1 if they cannot be read.
int64_t Reader::indexedMessages(const IndexedChunk &c)
{
	if (c.index_length == 0 || c.index_offset > size_ || c.index_length > size_ - c.index_offset ||
	    c.index_length > kMaxRecordBytes)
		return -1;
	probe_.resize(static_cast<size_t>(c.index_length));
	if (readAt(c.index_offset, probe_.size(), probe_.data()) < 0)
		return -1;
	ByteReader b(probe_.data(), probe_.size());
	int64_t k = 0;
	while (b.ok && b.left() > 0) {
		const uint8_t o = b.u8();
		const uint64_t len = b.u64();
		if (!b.ok || o != op(Opcode::MessageIndex) || len > b.left() ||
		    shape(o, probe_.data() + b.pos, static_cast<size_t>(len)) == kBad)
			return -1;
		k += static_cast<int64_t>(getLe(probe_.data() + b.pos + 2, 4) / 16);
		b.pos += static_cast<size_t>(len);
	}
	return k;
}

// Returns 1 when the next record of the chunk was a message (in *out).
int Reader::nextInChunk(Message *out)
{
	const uint8_t *p = chunk_.data() + chunk_pos_;
	const size_t left = chunk_.size() - chunk_pos_;
	const uint64_t len = left >= kPre ? getLe(p + 1, 8) : 0;
	if (left < kPre || p[0] == 0 || len > left - kPre) {
		// The rest of a cut chunk is expected to end mid-record; in a
		// complete (CRC-checked) chunk it means a broken writer.
		if (!chunk_cut_) {
			stats_.chunk_decode_errors++;
			stats_.undecodable_bytes += left;
			addDamage({chunk_at_, 0, "records inside a CRC-checked chunk malformed (a writer bug)", 0, 0, -1},
				  false);
		}
		chunk_pos_ = chunk_.size();
		return 0;
	}
	chunk_pos_ += kPre + static_cast<size_t>(len);
	const uint8_t *c = p + kPre;
	const size_t n = static_cast<size_t>(len);
	if (chunk_cut_ && (p[0] != op(Opcode::Message) || !parseMessage(c, n, out) || !channels_.count(out->channel_id) ||
			   out->log_time_ns < chunk_start_ns_ || out->log_time_ns > chunk_end_ns_)) {
		// The front of a cut chunk has no CRC to check: stop at the first
		// record that is not a message on a known channel within the
		// chunk's time range (what garbage in a cut tail looks like).
		chunk_pos_ = chunk_.size();
		return 0;
	}
	if (p[0] == op(Opcode::Message) && (chunk_cut_ || parseMessage(c, n, out))) {
		stats_.messages++;
		return 1;
	}
	if (p[0] == op(Opcode::Schema))
		addSchema(c, n);
	else if (p[0] == op(Opcode::Channel))
		addChannel(c, n);
	return 0;
}

// Optional fast path: with a valid footer, the summary already lists the
// schemas, channels and metadata, and its chunk index is what resync uses.
// Damage here is reported and the summary not used.
void Reader::loadSummary()
{
	constexpr size_t kTail = kFooterRecordBytes + sizeof kMagic;
	uint8_t t[kTail];
	if (size_ < pos_ + kTail || readAt(size_ - kTail, kTail, t) < 0)
		return;
	const uint64_t footer = size_ - kTail;
	// A cut file ends anywhere; only the trailing magic says that a footer
	// was written, and so that its damage is damage.
	const bool magic = std::memcmp(t + kFooterRecordBytes, kMagic, sizeof kMagic) == 0;
	if (t[0] != op(Opcode::Footer) || getLe(t + 1, 8) != 20) {
		if (magic)
			addDamage({footer, 0, "Footer record damaged: summary not used", 0, 0, 0}, false);
		return;
	}
	const uint64_t start = getLe(t + 9, 8);
	const uint32_t summary_crc = static_cast<uint32_t>(getLe(t + 25, 4));
	if (start < pos_ || start > footer || footer - start > kMaxRecordBytes) {
		if (magic)
			addDamage({footer, 0, "Footer summary_start out of range: summary not used", 0, 0, 0}, false);
		return;
	}
	if (!magic && summary_crc == 0)
		return; // no magic and no CRC: nothing says this is a footer
	// The CRC runs from the summary start through summary_offset_start.
	std::vector<uint8_t> s(static_cast<size_t>(footer - start) + 25);
	if (readAt(start, s.size(), s.data()) < 0)
		return;
	if (summary_crc != 0 && crc(0, s.data(), s.size()) != summary_crc) {
		if (!magic)
			return;
		stats_.summary_crc_errors++;
		stats_.crc_errors++;
		addDamage({start, 0, "summary CRC mismatch: summary not used", 0, 0, 0}, false);
		return;
	}
	ByteReader b(s.data(), static_cast<size_t>(footer - start));
	while (b.ok && b.left() > 0) {
		const uint8_t opcode = b.u8();
		const uint64_t len = b.u64();
		if (!b.need(len))
			break;
		const uint8_t *p = s.data() + b.pos;
		const size_t n = static_cast<size_t>(len);
		b.pos += n;
		ByteReader r(p, n);
		switch (static_cast<Opcode>(opcode)) {
		case Opcode::Schema:
			addSchema(p, n);
			break;
		case Opcode::Channel:
			addChannel(p, n);
			break;
		case Opcode::Statistics: {
			const uint64_t count = r.u64();
			r.u16();
			r.u32();
			r.u32();
			r.u32();
			const uint32_t chunks = r.u32();
			if (r.ok) {
				expected_messages_ = static_cast<int64_t>(std::min<uint64_t>(count, INT64_MAX));
				has_chunks_ = has_chunks_ || chunks > 0;
			}
			break;
		}
		case Opcode::ChunkIndex: {
			IndexedChunk c;
			c.start_ns = r.u64();
			c.end_ns = r.u64();
			c.offset = r.u64();
			c.length = r.u64();
			const uint32_t k = r.u32();
			c.index_offset = kNone;
			for (uint32_t i = 0; r.ok && i + 10 <= k; i += 10) {
				r.u16();
				c.index_offset = std::min(c.index_offset, r.u64());
			}
			c.index_length = r.u64();
			if (!r.ok || c.offset >= start || c.length > start - c.offset)
				break;
			if (c.index_offset == kNone)
				c.index_length = 0;
			index_.push_back(c);
			starts_.emplace_back(c.offset, op(Opcode::Chunk));
			has_chunks_ = true;
			break;
		}
		case Opcode::MetadataIndex: {
			const uint64_t offset = r.u64();
			const uint64_t length = r.u64();
			std::vector<uint8_t> rec;
			if (!r.ok || length < kPre || length > kMaxRecordBytes || offset > footer ||
			    length > footer - offset)
				break;
			rec.resize(static_cast<size_t>(length));
			if (readAt(offset, rec.size(), rec.data()) == 0 && rec[0] == op(Opcode::Metadata) &&
			    getLe(rec.data() + 1, 8) == length - kPre) {
				parseMetadata(offset, rec.data() + kPre, rec.size() - kPre);
				starts_.emplace_back(offset, op(Opcode::Metadata));
			}
			break;
		}
		default:
			break;
		}
	}
	// Where the data section ends: resync may land on DataEnd, or on the
	// summary itself.
	uint8_t de[kPre];
	if (start >= kPre + 4 && readAt(start - kPre - 4, kPre, de) == 0 && de[0] == op(Opcode::DataEnd) &&
	    getLe(de + 1, 8) == 4)
		starts_.emplace_back(start - kPre - 4, op(Opcode::DataEnd));
	starts_.emplace_back(start, start == footer ? op(Opcode::Footer) : s[0]);
	std::sort(index_.begin(), index_.end(),
		  [](const IndexedChunk &a, const IndexedChunk &c) { return a.offset < c.offset; });
	std::sort(starts_.begin(), starts_.end());
	starts_.erase(std::unique(starts_.begin(), starts_.end()), starts_.end());
	summary_ok_ = true;
	summary_start_ = start;
}

// Without a valid summary, metadata and definitions would only be known once
// next() reaches them. Hop over the top-level records instead: read each
// prefix, skip by length, parse only Metadata, Schema and Channel records.
// Chunks are checked by their header alone (no decompression, so this stays
// cheap on a large file); damage is passed with the same resync as next()
// uses, whose scans it leaves cached for next().
void Reader::hopScan()
{
	uint64_t at = pos_;
	uint8_t head[kPre + kChunkFixedBytes + 64];
	while (err_ == 0 && at < size_ && size_ - at >= kPre) {
		const size_t k = static_cast<size_t>(std::min<uint64_t>(sizeof head, size_ - at));
		if (readAt(at, k, head) < 0)
			return;
		const uint8_t o = head[0];
		const uint64_t len = getLe(head + 1, 8);
		const uint64_t left = size_ - at - kPre;
		const bool fits = len <= left && len <= kMaxRecordBytes;
		const uint8_t *c = head + kPre;
		const size_t cn = static_cast<size_t>(std::min<uint64_t>(k - kPre, len));
		if (o == op(Opcode::DataEnd) || o == op(Opcode::Footer))
			return; // the data section ends here
		bool bad = !fits || !defined(o);
		if (!bad) {
			switch (static_cast<Opcode>(o)) {
			case Opcode::Chunk: {
				// As next() does: records_length may leave bytes over
				// (an extension) only if a record follows.
				ChunkHeader h;
				has_chunks_ = true;
				bad = !parseChunkHeader(c, cn, &h) || h.rlen > len - h.records_at ||
				      (!framed(h, len) && !checksOutAt(at + kPre + len));
				break;
			}
			case Opcode::MessageIndex:
				if (cn < 6) {
					bad = true;
				} else {
					const uint64_t a = getLe(c + 2, 4);
					bad = a % 16 || a > len - 6 || (a != len - 6 && !checksOutAt(at + kPre + len));
				}
				break;
			case Opcode::Message:
				bad = len < kMessageHeaderBytes;
				break;
			case Opcode::Schema:
			case Opcode::Channel:
			case Opcode::Metadata: {
				probe_.resize(static_cast<size_t>(len));
				if (readAt(at + kPre, probe_.size(), probe_.data()) < 0)
					return;
				const Shape s = shape(o, probe_.data(), probe_.size());
				bad = s == kBad || (s == kExtended && !checksOutAt(at + kPre + len));
				if (bad)
					break;
				if (o == op(Opcode::Schema))
					addSchema(probe_.data(), probe_.size());
				else if (o == op(Opcode::Channel))
					addChannel(probe_.data(), probe_.size());
				else
					parseMetadata(at, probe_.data(), probe_.size());
				break;
			}
			default: // index and attachment records: hop by length
				break;
			}
		}
		uint64_t next = at + kPre + len;
		if (bad && o == op(Opcode::Chunk)) {
			const uint64_t fixed = repairChunk(at, len, false, &scratch_);
			next = fixed != kNone ? at + kPre + fixed : resumeAfter(at, len, Len::Suspect);
		} else if (bad) {
			next = resumeAfter(at, len, defined(o) ? Len::Suspect : Len::Garbage);
		}
		if (next == kNone)
			return;
		at = next;
	}
}

} // namespace bb::mcap
