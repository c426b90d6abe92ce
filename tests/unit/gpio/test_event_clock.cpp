// SPDX-License-Identifier: MIT
// Which clock v1 uAPI line events are on, and the conversion to MONOTONIC.
#include <bb/gpio.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>

TEST(GpioEventClock, KernelVersion)
{
	EXPECT_EQ(bb_gpio_v1_event_clock("5.7.0"), BB_GPIO_CLOCK_MONOTONIC);
	EXPECT_EQ(bb_gpio_v1_event_clock("6.1.0-rpi7-rpi-v8"), BB_GPIO_CLOCK_MONOTONIC);
	EXPECT_EQ(bb_gpio_v1_event_clock("10.0"), BB_GPIO_CLOCK_MONOTONIC);
	EXPECT_EQ(bb_gpio_v1_event_clock("5.6.19"), BB_GPIO_CLOCK_REALTIME);
	EXPECT_EQ(bb_gpio_v1_event_clock("4.19.0-23-arm64"), BB_GPIO_CLOCK_REALTIME);
	EXPECT_EQ(bb_gpio_v1_event_clock("junk"), -EINVAL);
	EXPECT_EQ(bb_gpio_v1_event_clock(nullptr), -EINVAL);
}

TEST(GpioEventClock, CheckPicksTheClockTheEventIsRecentOn)
{
	const uint64_t mono = 3600 * BB_NS_PER_S;                    // up an hour
	const int64_t real = 1700000000LL * BB_NS_PER_S;             // 2023
	const auto hintM = BB_GPIO_CLOCK_MONOTONIC, hintR = BB_GPIO_CLOCK_REALTIME;
	// 2 ms old on the monotonic clock
	EXPECT_EQ(bb_gpio_event_clock_check(mono - 2 * BB_NS_PER_MS, mono, real, hintR), BB_GPIO_CLOCK_MONOTONIC);
	// 2 ms old on the realtime clock, though the kernel version said monotonic
	EXPECT_EQ(bb_gpio_event_clock_check((uint64_t)real - 2 * BB_NS_PER_MS, mono, real, hintM),
		  BB_GPIO_CLOCK_REALTIME);
	// a realtime clock still near 1970 (no RTC, no fix yet): ambiguous, keep the hint
	EXPECT_EQ(bb_gpio_event_clock_check(mono - 1000, mono, (int64_t)mono + 5 * BB_NS_PER_S, hintM), hintM);
	EXPECT_EQ(bb_gpio_event_clock_check(mono - 1000, mono, (int64_t)mono + 5 * BB_NS_PER_S, hintR), hintR);
	// on neither (garbage): keep the hint
	EXPECT_EQ(bb_gpio_event_clock_check(42, mono, real, hintM), hintM);
}

TEST(GpioEventClock, RealtimeToMonotonicKeepsTheAge)
{
	const uint64_t mono = 3600 * BB_NS_PER_S;
	const int64_t real = 1700000000LL * BB_NS_PER_S;
	EXPECT_EQ(bb_gpio_realtime_to_mono_ns(real - 1234567, mono, real), mono - 1234567);
	EXPECT_EQ(bb_gpio_realtime_to_mono_ns(real + 10, mono, real), mono + 10);
	// older than boot: clamps to 0 rather than wrapping
	EXPECT_EQ(bb_gpio_realtime_to_mono_ns(real - (int64_t)mono - 1, mono, real), 0u);
}
