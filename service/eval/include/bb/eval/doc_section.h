// SPDX-License-Identifier: MIT
// The tables the evaluation commands write into the docs (`envelope
// --update`, `vision-eval ... --update`): a generated section between two
// marker comments in a markdown file, the rest of the file left as it is.
#pragma once

#include <string>

namespace bb::eval {

// The whole text of the file at @path; false when it cannot be read.
bool readDocument(const std::string &path, std::string *text);

// Replaces what stands between the marker line @begin (with its newline)
// and @end in *doc by @table. False, *doc unchanged, when the markers are
// not both there in that order.
bool replaceMarkedSection(std::string *doc, const std::string &begin, const std::string &end,
			  const std::string &table);

// Writes @text to @path through path.tmp and a rename (a reader never sees
// half a file); false when either fails.
bool writeDocumentAtomically(const std::string &path, const std::string &text);

} // namespace bb::eval
