// SPDX-License-Identifier: MIT
// Loading any versioned YAML document through a binder: the machinery behind
// bridgebox.yaml (config.h) and the simulator's scenario files. yaml-cpp stays
// inside bb_config; callers declare their keys with a bind function.
#pragma once

#include <bb/config/binder.h>
#include <bb/config/config_error.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace bb::cfg {

// Declares the keys of the document's top-level mapping (read mode fills the
// caller's struct, which the caller captured in the closure).
using BindRoot = std::function<void(Binder &)>;

// Rules across keys, run once every key read cleanly; append errors
// positioned with the PositionMap and the file name given.
using CrossCheck = std::function<void(const PositionMap &, const std::string &file,
				      std::vector<ConfigError> &)>;

/**
 * loadDocument() - parse @text as one YAML mapping with `version: @version`
 * and bind it.
 *
 * Checks, all errors collected: no control characters (C0 but tab, CR and
 * LF, and DEL, each at its line:col) and no UTF-16/32 byte order mark, YAML
 * syntax, one document holding a mapping, the version, every key (unknown,
 * duplicate, type, range, set, required), then @cross (may be empty).
 * Errors are in file order.
 *
 * Return: 0, or -EINVAL with @errors not empty. The bound struct is in an
 * unspecified state on error: bind into a temporary and copy on success.
 */
int loadDocument(std::string_view text, const std::string &file, int version, const BindRoot &bind,
		 const CrossCheck &cross, std::vector<ConfigError> &errors);

/**
 * readTextFile() - the whole of a regular file of at most 1 MiB.
 *
 * Never blocks: a FIFO, socket, device or directory is refused without
 * being read (nor opened when stat() already tells).
 *
 * Return: 0, or a negative errno (-ENOENT, -EACCES, -EISDIR, -EBADFD for any
 * other file that is not regular, -EFBIG above 1 MiB, ...) with one
 * ConfigError{path, 0, 0, "", "cannot read: ..."} that names the kind of
 * file, or the size and the limit.
 */
int readTextFile(const std::string &path, std::string *text, std::vector<ConfigError> &errors);

// The markdown key reference of a bind function (one table per mapping).
std::string referenceMarkdown(const BindRoot &bind);

// The document as YAML with every key written out (emit mode).
std::string emitYaml(const BindRoot &bind);

} // namespace bb::cfg
