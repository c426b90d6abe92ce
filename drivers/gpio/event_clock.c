// SPDX-License-Identifier: MIT
/*
 * event_clock.c - which clock a kernel line event is stamped on, and the
 * conversion to CLOCK_MONOTONIC.
 *
 * The v1 GPIO uAPI (what libgpiod 1.6 uses) stamped events with
 * CLOCK_REALTIME until Linux 5.7 and with CLOCK_MONOTONIC since (kernel
 * commit 26d060e47e25, merged for 5.7). libgpiod 1.6
 * passes the stamp through without saying which, so the backend guesses
 * from the kernel release and every batch is checked against both clocks:
 * an event lies in the recent past of its own clock.
 */
#include <bb/gpio.h>
#include <bb/time.h>

#include <errno.h>
#include <stdio.h>

/* How old an event may plausibly be when it is read. */
#define RECENT_NS (60 * BB_NS_PER_S)
/* Clock readings are taken after the read; allow for the bracket. */
#define FUTURE_SLACK_NS (10 * BB_NS_PER_MS)

int bb_gpio_v1_event_clock(const char *kernel_release)
{
	int major, minor;

	if (!kernel_release || sscanf(kernel_release, "%d.%d", &major, &minor) != 2)
		return -EINVAL;
	if (major > 5 || (major == 5 && minor >= 7))
		return BB_GPIO_CLOCK_MONOTONIC;
	return BB_GPIO_CLOCK_REALTIME;
}

static int recent(int64_t t_ns, int64_t now_ns)
{
	return t_ns <= now_ns + FUTURE_SLACK_NS && t_ns >= now_ns - RECENT_NS;
}

enum bb_gpio_event_clock bb_gpio_event_clock_check(uint64_t t_ns, uint64_t mono_now_ns, int64_t real_now_ns,
						   enum bb_gpio_event_clock hint)
{
	int mono = recent((int64_t)t_ns, (int64_t)mono_now_ns);
	int real = recent((int64_t)t_ns, real_now_ns);

	if (mono && !real)
		return BB_GPIO_CLOCK_MONOTONIC;
	if (real && !mono)
		return BB_GPIO_CLOCK_REALTIME;
	return hint;
}

uint64_t bb_gpio_realtime_to_mono_ns(int64_t t_real_ns, uint64_t mono_now_ns, int64_t real_now_ns)
{
	/*
	 * The age of the event is the same on both clocks unless the realtime
	 * clock was stepped between the event and now; a step shows up as an
	 * error of its size, which is why pre-5.7 kernels are only a fallback.
	 */
	int64_t age_ns = real_now_ns - t_real_ns;

	if (age_ns > (int64_t)mono_now_ns)
		return 0;
	return mono_now_ns - (uint64_t)age_ns;
}
