// SPDX-License-Identifier: MIT
// Text-level edits of a bridgebox.yaml: set a few keys of one block mapping
// (installation: camera:) and keep every other byte, comments included, as
// the installer wrote it. Then the unified diff of old and new to show.
// The caller loads the result with bb_config before writing it: these
// functions know YAML's block layout, not the schema.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace bb::vision {

struct YamlEdit {
	std::string key;               // e.g. "intrinsics_px"
	std::string flow;              // the value on one line: "[1000, 1000, 960, 540]"
	std::vector<std::string> rows; // a matrix's rows ("[0, 0, 1]"), written as a block
				       // sequence where the file has one; empty for a vector
};

/**
 * setBlockKeys() - set @edits in the block mapping at @path of @text.
 * @text:  the YAML document (block style at the levels of @path)
 * @path:  mapping keys from the top level, e.g. {"installation", "camera"}
 * @edits: keys of that mapping and their new values
 * @out:   receives the edited document
 * @error: receives why the edit was not made
 *
 * A key's old value, inline (with its trailing comment kept) or a block
 * sequence below it, is replaced; a matrix stays a block sequence when it was
 * one (indented as it was), else it is written in flow style. A missing key
 * is added after the mapping's last key, a missing mapping after its
 * parent's last key (or at the end of the document), indented as their
 * siblings are (two spaces when they have none).
 *
 * Return: 0, or -EPROTO when a mapping of @path is written in flow style,
 * holds anchors, aliases or tags, or a key appears twice (the edit would
 * be a guess), -EINVAL for an empty @path.
 */
int setBlockKeys(std::string_view text, const std::vector<std::string> &path, const std::vector<YamlEdit> &edits,
		 std::string *out, std::string *error);

/**
 * unifiedDiff() - the changed lines of @a -> @b as a unified diff with
 * @context lines around each hunk, under "--- @a_name" and "+++ @b_name"
 * headers. Empty when the texts are equal. Lines are compared after the
 * common head and tail are cut; a middle part beyond 4000 lines is shown
 * as removed and added as a whole.
 */
std::string unifiedDiff(std::string_view a, std::string_view b, const std::string &a_name, const std::string &b_name,
			int context = 2);

} // namespace bb::vision
