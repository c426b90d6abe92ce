// SPDX-License-Identifier: MIT
#include "bb/render/font.h"

namespace bb::render {

uint32_t decodeUtf8(const std::string &s, size_t *i)
{
	constexpr uint32_t kReplacement = 0xfffd;
	const auto byte = [&](size_t k) { return static_cast<uint8_t>(s[k]); };
	const uint8_t b0 = byte(*i);
	int n = 0;
	uint32_t cp = 0, min = 0;
	if (b0 < 0x80) {
		(*i)++;
		return b0;
	} else if ((b0 & 0xe0) == 0xc0) {
		n = 1, cp = b0 & 0x1f, min = 0x80;
	} else if ((b0 & 0xf0) == 0xe0) {
		n = 2, cp = b0 & 0x0f, min = 0x800;
	} else if ((b0 & 0xf8) == 0xf0) {
		n = 3, cp = b0 & 0x07, min = 0x10000;
	} else {
		(*i)++;
		return kReplacement;
	}
	if (*i + n >= s.size()) { // truncated at the end
		(*i)++;
		return kReplacement;
	}
	for (int k = 1; k <= n; k++) {
		const uint8_t b = byte(*i + k);
		if ((b & 0xc0) != 0x80) {
			(*i)++;
			return kReplacement;
		}
		cp = (cp << 6) | (b & 0x3f);
	}
	// Overlong forms and surrogates are rejected: they are how malformed
	// input smuggles characters past a check.
	if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) {
		(*i)++;
		return kReplacement;
	}
	*i += size_t(n) + 1;
	return cp;
}

} // namespace bb::render
