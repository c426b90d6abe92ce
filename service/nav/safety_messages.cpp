// SPDX-License-Identifier: MIT
// SafetyMessageList: the AIS safety texts in force (docs/AIS.md, "Safety
// related text").
#include <bb/nav/safety_messages.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace bb::nav {

std::string sanitizeAisText(const std::string &text, size_t max_chars)
{
	std::string s;
	s.reserve(std::min(text.size(), max_chars + 3));
	for (unsigned char c : text) {
		const char x = c >= 0x20 && c <= 0x7e ? (char)c : '?';
		if (x == ' ' && (s.empty() || s.back() == ' '))
			continue; // leading spaces and runs of them
		s += x;
	}
	// 6-bit ASCII pads with '@'; a sender may pad with spaces too.
	while (!s.empty() && (s.back() == '@' || s.back() == ' '))
		s.pop_back();
	if (s.size() > max_chars) {
		s.resize(max_chars >= 3 ? max_chars - 3 : 0);
		while (!s.empty() && s.back() == ' ')
			s.pop_back();
		s += "...";
	}
	return s;
}

int SafetyMessageList::init(const SafetyListParams &p)
{
	list_.clear();
	counters_ = {};
	if (!std::isfinite(p.expiry_s) || p.expiry_s <= 0 || p.max_messages == 0 || p.max_text_chars < 4) {
		p_ = {};
		return -EINVAL;
	}
	p_ = p;
	return 0;
}

int SafetyMessageList::add(uint32_t mmsi, uint8_t msg_type, uint32_t dest_mmsi, uint32_t own_mmsi,
			   const std::string &text, uint64_t t_ns)
{
	counters_.received++;
	std::string clean = sanitizeAisText(text, p_.max_text_chars);
	bool printable = false;
	for (char c : clean)
		printable |= c != '?' && c != ' ';
	if (mmsi == 0 || (msg_type != 12 && msg_type != 14) || !printable) {
		counters_.rejected++;
		return -EINVAL;
	}
	const bool addressed = msg_type == 12;
	for (auto it = list_.begin(); it != list_.end(); ++it) {
		if (it->mmsi != mmsi || it->text != clean || it->addressed != addressed)
			continue;
		// A repeat (a station sends a warning again and again, a type 12
		// is retransmitted): one line, heard again now.
		SafetyMessage m = std::move(*it);
		list_.erase(it);
		if (t_ns > m.last_ns)
			m.last_ns = t_ns;
		m.repeats++;
		m.dest_mmsi = addressed ? dest_mmsi : 0;
		m.to_own = addressed && own_mmsi != 0 && dest_mmsi == own_mmsi;
		list_.insert(list_.begin(), std::move(m));
		counters_.refreshed++;
		return 1;
	}
	if (list_.size() >= p_.max_messages) {
		list_.pop_back();
		counters_.displaced++;
	}
	SafetyMessage m;
	m.mmsi = mmsi;
	m.addressed = addressed;
	m.dest_mmsi = addressed ? dest_mmsi : 0;
	m.to_own = addressed && own_mmsi != 0 && dest_mmsi == own_mmsi;
	m.text = std::move(clean);
	m.first_ns = m.last_ns = t_ns;
	list_.insert(list_.begin(), std::move(m));
	return 0;
}

int SafetyMessageList::expire(uint64_t t_ns)
{
	const uint64_t keep_ns = (uint64_t)std::llround(p_.expiry_s * 1e9);
	int n = 0;
	for (auto it = list_.begin(); it != list_.end();) {
		if (t_ns > it->last_ns && t_ns - it->last_ns > keep_ns) {
			it = list_.erase(it);
			n++;
		} else {
			++it;
		}
	}
	counters_.expired += (uint64_t)n;
	return n;
}

} // namespace bb::nav
