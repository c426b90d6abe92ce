// SPDX-License-Identifier: MIT
#include <bb/pipeline/replay.h>

namespace bb::pipeline {

int replayRecording(mcap::Reader &reader, Pipeline &p, ingest::RecordingRouter &router,
		    const ReplayHooks &hooks)
{
	mcap::Message m;
	ingest::RawInput in;
	int r;
	while ((r = reader.next(&m)) > 0) {
		if (hooks.before)
			hooks.before(m);
		// Truth and other tools' channels are not inputs of the box.
		const bool routed = router.route(m, reader.channels(), &in);
		const int ret = routed ? p.input(in) : 0;
		if (ret < 0)
			return ret;
		if (hooks.after)
			hooks.after(m, routed ? &in : nullptr);
	}
	return r;
}

} // namespace bb::pipeline
