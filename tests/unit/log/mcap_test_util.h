// SPDX-License-Identifier: MIT
// Helpers shared by the bb_log tests: temporary files, a deterministic
// payload generator and "write these messages / read everything back".
#pragma once

#include <bb/log/mcap.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

namespace bb::mcap::test {

inline std::string tempPath(const std::string &name)
{
	return ::testing::TempDir() + "bb_log_" + std::to_string(::getpid()) + "_" + name + ".mcap";
}

inline std::string readFile(const std::string &path)
{
	std::ifstream f(path, std::ios::binary);
	return std::string(std::istreambuf_iterator<char>(f), {});
}

// A new file each time: rewriting an existing one through O_TRUNC makes
// ext4 (auto_da_alloc) flush it on close, which turns a sweep over thousands
// of cuts from seconds into minutes.
inline void writeFile(const std::string &path, const std::string &bytes, size_t n)
{
	::unlink(path.c_str());
	std::ofstream f(path, std::ios::binary | std::ios::trunc);
	f.write(bytes.data(), static_cast<std::streamsize>(n));
}

// splitmix64: a fixed, portable sequence (std:: distributions are not).
struct Rng {
	uint64_t s;
	uint64_t next()
	{
		uint64_t z = (s += 0x9e3779b97f4a7c15ull);
		z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
		z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
		return z ^ (z >> 31);
	}
};

// A payload that starts with a tag unique to message i ("MSG" + index), so a
// test can find it in an uncompressed file, followed by either noise
// (incompressible) or a pattern (compressible).
inline std::vector<uint8_t> payload(uint32_t i, size_t len, bool noisy)
{
	std::vector<uint8_t> p(len);
	Rng r{i * 7919ull + 1};
	for (size_t k = 0; k < len; ++k)
		p[k] = noisy ? static_cast<uint8_t>(r.next()) : static_cast<uint8_t>((i + k * 13) & 0xff);
	const uint8_t tag[8] = {'M', 'S', 'G', 0, uint8_t(i), uint8_t(i >> 8), uint8_t(i >> 16), uint8_t(i >> 24)};
	for (size_t k = 0; k < len && k < sizeof tag; ++k)
		p[k] = tag[k];
	return p;
}

// Reads every message of path. Returns the last next() result (0 normally).
inline int readAll(Reader &reader, const std::string &path, std::vector<Message> *out, int *open_rc = nullptr)
{
	out->clear();
	const int rc = reader.open(path);
	if (open_rc)
		*open_rc = rc;
	if (rc < 0)
		return rc;
	Message m;
	int r;
	while ((r = reader.next(&m)) == 1)
		out->push_back(m);
	return r;
}

inline bool sameMessage(const Message &a, const Message &b)
{
	return a.channel_id == b.channel_id && a.sequence == b.sequence && a.log_time_ns == b.log_time_ns &&
	       a.publish_time_ns == b.publish_time_ns && a.data == b.data;
}

inline const char *name(Compression c)
{
	return c == Compression::None ? "None" : c == Compression::Zstd ? "Zstd" : "Lz4";
}

} // namespace bb::mcap::test
