// SPDX-License-Identifier: MIT
// The AIS safety related texts in force (types 12 and 14; docs/AIS.md,
// "Safety related text"): what the HUD raises as an alert. A repeat of a
// text from the same station refreshes it; a text expires some time after
// it was last heard; the list is capped, the oldest going first. The text
// is untrusted: it is sanitised to printable ASCII and capped in length
// before it is kept.
//
// Pure: no clock; times are CLOCK_MONOTONIC ns from the samples. Not
// thread-safe: one thread owns a list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bb::nav {

struct SafetyMessage {
	uint32_t mmsi = 0;         // the sender
	bool addressed = false;    // type 12 (to dest_mmsi); else type 14, broadcast
	uint32_t dest_mmsi = 0;    // type 12's addressee; 0 for type 14
	bool to_own = false;       // addressed to own station (its MMSI known from VDO)
	std::string text;          // sanitised: printable ASCII, at most max_text_chars
	uint64_t first_ns = 0;     // first heard
	uint64_t last_ns = 0;      // last heard (the age and the expiry count from here)
	uint32_t repeats = 0;      // times heard again after the first
};

struct SafetyListParams {
	double expiry_s = 600;      // a text not heard again for this long is dropped
	size_t max_messages = 32;   // kept at most; a new one beyond drops the least recently heard
	size_t max_text_chars = 161; // a type 14 of five slots; longer is cut
};

struct SafetyListCounters {
	uint64_t received = 0;   // add() calls
	uint64_t refreshed = 0;  // a repeat of a text held
	uint64_t rejected = 0;   // MMSI 0, or nothing printable in the text
	uint64_t displaced = 0;  // dropped to make room (max_messages)
	uint64_t expired = 0;    // dropped by expire()
};

// TEXT as printable ASCII: bytes outside 0x20..0x7e become '?', runs of
// spaces one space, the 6-bit ASCII padding '@' at the end and spaces at
// either end go, and beyond MAX_CHARS it is cut, ending in "...".
std::string sanitizeAisText(const std::string &text, size_t max_chars);

class SafetyMessageList
{
public:
	// Returns 0, or -EINVAL: expiry_s not finite or <= 0, max_messages 0,
	// max_text_chars < 4 (the list is then left with the defaults).
	int init(const SafetyListParams &p);

	// A received text (MSG_TYPE 12 or 14) at T_NS; OWN_MMSI is own
	// station's, 0 if unknown. Returns 0 a new message, 1 a repeat
	// refreshed (its last_ns, and dest for type 12), or -EINVAL: MMSI 0,
	// MSG_TYPE not 12 or 14, or a text with nothing printable (counted).
	int add(uint32_t mmsi, uint8_t msg_type, uint32_t dest_mmsi, uint32_t own_mmsi, const std::string &text,
		uint64_t t_ns);
	// Drop what was last heard more than expiry_s before T_NS. Returns the
	// number dropped.
	int expire(uint64_t t_ns);

	// In force, the most recently heard first.
	const std::vector<SafetyMessage> &active() const { return list_; }
	const SafetyListCounters &counters() const { return counters_; }
	const SafetyListParams &params() const { return p_; }

private:
	SafetyListParams p_;
	std::vector<SafetyMessage> list_; // most recently heard first
	SafetyListCounters counters_;
};

} // namespace bb::nav
