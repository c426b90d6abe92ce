// SPDX-License-Identifier: MIT
// `replay --out DIR`: the recording through the whole pipeline, as the
// monitor would have shown it: DIR/overlay.mp4, stills (DIR/still-*.png),
// DIR/summary.txt.
#pragma once

#include <bb/log/mcap_reader.h>

#include <ostream>
#include <string>

namespace bb::app {

struct ReplayOutOptions {
	std::string dir;
	double still_every_s = 30; // a still every this many seconds of the voyage
	int palette = -1;          // -1: the recording's configuration
	double fps = 0;            // video frame rate; 0: the camera's
};

// Returns 0, or -errno (no configuration, no EGL, cannot write DIR); `log`
// says why. The summary on stdout is deterministic for a recording.
int replayToOutput(mcap::Reader &reader, const std::string &path, const ReplayOutOptions &o, std::ostream &log);

} // namespace bb::app
