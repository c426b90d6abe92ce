// SPDX-License-Identifier: MIT
// A recording into the Pipeline: every message in file order, routed to
// the box's raw inputs by the one RecordingRouter, fed to Pipeline::input()
// exactly as `run`'s input threads feed it. `replay` (summary, --report,
// --out) and the tests all replay through this loop.
#pragma once

#include <bb/ingest/recording_router.h>
#include <bb/log/mcap_reader.h>
#include <bb/pipeline/pipeline.h>

#include <functional>

namespace bb::pipeline {

struct ReplayHooks {
	// Every message before it is fed (tallies, pacing, the truth evaluation).
	std::function<void(const mcap::Message &)> before;
	// Every message after: `in` is the input it was, or nullptr (not an
	// input of the box).
	std::function<void(const mcap::Message &, const ingest::RawInput *in)> after;
};

// Stops at the end of the readable file, or at the first frame the
// pipeline could not draw. Returns 0, the reader's -errno, or the
// pipeline's.
int replayRecording(mcap::Reader &reader, Pipeline &p, ingest::RecordingRouter &router,
		    const ReplayHooks &hooks = {});

} // namespace bb::pipeline
