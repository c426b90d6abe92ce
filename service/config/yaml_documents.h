// SPDX-License-Identifier: MIT
// What a YAML stream holds before it is parsed: stray control bytes, how many
// documents (internal to bb_config).
#pragma once

#include <yaml-cpp/mark.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bb::cfg {

struct DocumentScan {
	int count = 0;        // documents seen, counting stops at 2
	YAML::Mark second;    // start of the second document when count == 2
	bool stuck = false;   // the parser stopped consuming input at stuck_at
	YAML::Mark stuck_at;
};

// Walks the stream's documents with yaml-cpp's event parser. This replaces
// YAML::LoadAll(), which loops forever, allocating, on input such as a lone
// "," (yaml-cpp issue #1040; fixed upstream after 0.8, Debian 12 ships 0.7):
// a document that starts where the previous one started means the parser
// made no progress. Throws YAML::ParserException on syntax errors.
DocumentScan scanDocuments(const std::string &text);

struct ControlByte {
	YAML::Mark at; // 0-based line and column, counted as yaml-cpp counts them
	unsigned char byte;
};

// The first @max bytes of @text that are C0 controls other than TAB, LF and
// CR, or DEL; *@total receives how many there are in all. YAML 1.2 allows
// none of them in a stream, but yaml-cpp 0.7 takes them into scalars and
// even reads NUL as the start of an escape ("/tmp/x<NUL>x41" -> "/tmp/xA"),
// so they are refused before parsing. UTF-8 multi-byte sequences never
// contain these bytes.
std::vector<ControlByte> findControlBytes(const std::string &text, std::size_t max, std::size_t *total);

// "NUL", "ESC", "DEL", ...: the ASCII name of a control byte.
const char *controlName(unsigned char byte);

} // namespace bb::cfg
