// SPDX-License-Identifier: MIT
// V4L2 buffer timestamps -> CLOCK_MONOTONIC exposure times (docs/CAMERA.md,
// "Timestamps"). Pure: the clocks are read by the caller.
#include <bb/v4l2_capture.h>

#include <linux/videodev2.h>

/* A timestamp more than this older than the dequeue is not believed. */
#define MAX_AGE_NS 1000000000ull

static uint64_t absdiff(uint64_t a, uint64_t b)
{
	return a > b ? a - b : b - a;
}

void bb_v4l2_buffer_time(uint32_t buf_flags, uint64_t ts_ns, const struct bb_v4l2_clock_sample *now,
			uint64_t frame_ns, uint64_t exposure_ns, struct bb_v4l2_frame_time *out)
{
	const int mono = (buf_flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
	uint64_t t = ts_ns;
	uint16_t flags = 0;

	if (!mono && t) {
		/*
		 * UNKNOWN: drivers older than 3.10 stamped gettimeofday(); some
		 * newer ones stamp monotonic without saying so. COPY is meant for
		 * mem-to-mem devices. Take the clock the value is nearest to.
		 */
		if (absdiff(t, now->real_ns) < absdiff(t, now->mono_ns))
			t = t - now->real_ns + now->mono_ns; /* wraps correctly in uint64 */
		flags |= BB_SAMPLE_TIME_EST;
	}
	/*
	 * No usable stamp: the dequeue time is the best we have. A monotonic
	 * stamp may be old legitimately (the buffer waited for the caller); a
	 * guessed clock that old is more likely a wrong guess.
	 */
	if (!t || t > now->mono_ns || (!mono && now->mono_ns - t > MAX_AGE_NS)) {
		t = now->mono_ns;
		flags |= BB_SAMPLE_TIME_EST;
	}

	/*
	 * SOE: the driver stamped the start of exposure. EOF (the default, and
	 * what UVC does): it stamped the end of the frame's transfer. The last
	 * row was exposed from (EOF - exposure) and the sensor took about one
	 * frame time to read the rows out, so the first row started at
	 * EOF - frame time - exposure. With the frame time unknown only the
	 * exposure is taken off.
	 */
	if ((buf_flags & V4L2_BUF_FLAG_TSTAMP_SRC_MASK) != V4L2_BUF_FLAG_TSTAMP_SRC_SOE) {
		const uint64_t back = frame_ns + exposure_ns;

		t = t > back ? t - back : 0;
	}
	out->t_exposure_start_ns = t;
	out->t_meas_ns = t + exposure_ns / 2;
	out->flags = flags;
}
