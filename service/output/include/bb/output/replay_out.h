// SPDX-License-Identifier: MIT
// `replay --out DIR`: what the monitor would have shown, as files:
// DIR/overlay.mp4, stills (DIR/overlay-*.png), DIR/summary.txt. The replay
// itself is cmd_replay's one loop; this is the renderer and the summary.
#pragma once

#include <bb/output/video_still_sink.h>
#include <bb/pipeline/pipeline.h>

#include <memory>
#include <ostream>
#include <string>

namespace bb::output {

struct ReplayOutOptions {
	std::string dir;
	double still_every_s = 30; // a still every this many seconds of the voyage
	int palette = -1;          // -1: the recording's configuration
	double fps = 0;            // video frame rate; 0: the camera's
};

// The GLES renderer at the installation's image size, and DIR created.
// Returns 0 or -errno with `log` saying why (no EGL, cannot create DIR).
int prepareReplayOut(const Config &cfg, const ReplayOutOptions &o, std::unique_ptr<pipeline::FrameRenderer> *renderer,
		     std::ostream &log);

struct ReplayTiming {
	double frame_ms_sum = 0, frame_ms_max = 0, e2e_ms_sum = 0, e2e_ms_max = 0, wall_s = 0;
	uint64_t frames = 0;
};

// DIR/summary.txt. Returns 0 or -EIO.
int writeReplayOutSummary(const std::string &path, const ReplayOutOptions &o, const Config &cfg,
			  const pipeline::Pipeline &p, const VideoStillSink &out, const ReplayTiming &t);

} // namespace bb::output
