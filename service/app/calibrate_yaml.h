// SPDX-License-Identifier: MIT
// How `bridgebox calibrate` changes an installation YAML: the text edit of
// installation.camera's keys (bb::vision::setBlockKeys), checked by the
// box's own loader, shown as a diff, written atomically.
#pragma once

#include <bb/config/config_types.h>
#include <bb/vision/yaml_patch.h>

#include <functional>
#include <string>
#include <vector>

namespace bb::app {

// A list of numbers as the YAML gets them ("[1.5, 2, 3]"), each printed
// with @fmt; @rounded receives the numbers as written, for the check.
std::string yamlList(const double *v, size_t n, const char *fmt, std::vector<double> *rounded = nullptr);

/**
 * writeCameraKeys() - set @edits in installation.camera of the YAML @path.
 * @cmd:   "calibrate intrinsics", for the messages
 * @path:  the file; when it does not exist a minimal `version: 1` file
 *         holding installation.camera is written
 * @edits: the keys and values
 * @check: given the edited file as the loader reads it, true when it holds
 *         the values written (it prints what differs)
 *
 * Before anything is written: the old file must load, the edit must be a
 * clean text edit and the result must load and pass @check. The diff (or
 * "unchanged") goes to stdout. The new file replaces the old one by rename
 * of a temporary file in the same folder, with the old file's mode.
 *
 * Return: the exit code: 0 written or unchanged, 1 the edit failed its
 * checks or could not be written, 2 the old file does not load.
 */
int writeCameraKeys(const char *cmd, const std::string &path, const std::vector<vision::YamlEdit> &edits,
		    const std::function<bool(const Config &)> &check);

} // namespace bb::app
