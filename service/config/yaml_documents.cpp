// SPDX-License-Identifier: MIT
#include "yaml_documents.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace bb::cfg {

namespace {

// Records where a document starts and ignores its content.
class StartMark final : public YAML::EventHandler {
public:
	YAML::Mark start = YAML::Mark::null_mark();

	void OnDocumentStart(const YAML::Mark &m) override { start = m; }
	void OnDocumentEnd() override {}
	void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
	void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
	void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t, const std::string &) override {}
	void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
	void OnSequenceEnd() override {}
	void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
	void OnMapEnd() override {}
};

} // namespace

DocumentScan scanDocuments(const std::string &text)
{
	std::istringstream in(text);
	YAML::Parser parser(in);
	DocumentScan scan;
	int previous_pos = -1;
	for (;;) {
		StartMark doc;
		if (!parser.HandleNextDocument(doc))
			break;
		if (doc.start.pos == previous_pos) {
			scan.stuck = true;
			scan.stuck_at = doc.start;
			break;
		}
		previous_pos = doc.start.pos;
		if (++scan.count == 2) {
			scan.second = doc.start;
			break;
		}
	}
	return scan;
}

std::vector<ControlByte> findControlBytes(const std::string &text, std::size_t max, std::size_t *total)
{
	std::vector<ControlByte> found;
	std::size_t n = 0;
	YAML::Mark m; // 0:0
	for (const char ch : text) {
		const unsigned char c = static_cast<unsigned char>(ch);
		if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
			if (found.size() < max)
				found.push_back(ControlByte{m, c});
			++n;
		}
		// yaml-cpp's Stream starts a line at LF only (a lone CR is a column).
		++m.pos;
		if (c == '\n') {
			++m.line;
			m.column = 0;
		} else {
			++m.column;
		}
	}
	*total = n;
	return found;
}

const char *controlName(unsigned char byte)
{
	static const char *const kC0[32] = {"NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL",
					    "BS",  "HT",  "LF",  "VT",  "FF",  "CR",  "SO",  "SI",
					    "DLE", "DC1", "DC2", "DC3", "DC4", "NAK", "SYN", "ETB",
					    "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
	if (byte < 0x20)
		return kC0[byte];
	return byte == 0x7f ? "DEL" : "?";
}

} // namespace bb::cfg
