// SPDX-License-Identifier: MIT
// Status LED: the pure pattern function, and the line history produced by
// the stepper on the simulated chip, against hand-written expected edges.
#include <bb/gpio_sim.h>
#include <bb/status_led.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr uint64_t kMs = BB_NS_PER_MS;
constexpr uint64_t kT0 = 5000 * BB_NS_PER_S; // arbitrary monotonic start

using Edges = std::vector<std::pair<uint64_t, int>>; // (t from start, value)

// The expected changes over [0, end), written out from the documented table.
Edges expected(bb_status_pattern p, uint64_t end)
{
	Edges e;
	auto periodic = [&](uint64_t period, std::vector<std::pair<uint64_t, int>> one) {
		for (uint64_t base = 0; base < end; base += period)
			for (auto [t, v] : one)
				if (base + t < end)
					e.push_back({ base + t, v });
	};
	switch (p) {
	case BB_STATUS_OFF:
		e.push_back({ 0, 0 });
		break;
	case BB_STATUS_BOOTING:
		periodic(250 * kMs, { { 0, 1 }, { 125 * kMs, 0 } });
		break;
	case BB_STATUS_HEALTHY:
		periodic(2000 * kMs, { { 0, 1 }, { 1900 * kMs, 0 } });
		break;
	case BB_STATUS_DEGRADED:
		periodic(1000 * kMs, { { 0, 1 }, { 500 * kMs, 0 } });
		break;
	case BB_STATUS_FAULT:
		periodic(1000 * kMs, { { 0, 1 }, { 100 * kMs, 0 }, { 200 * kMs, 1 }, { 300 * kMs, 0 } });
		break;
	}
	return e;
}

struct Rig {
	bb_gpio_chip *chip = nullptr;
	bb_status_led *led = nullptr;
	Rig()
	{
		bb_gpio_sim_config cfg = { nullptr, nullptr, 4, 0, 0, 0 };
		EXPECT_EQ(bb_gpio_sim_open(&chip, &cfg), 0);
		EXPECT_EQ(bb_status_led_open(&led, chip, 2, nullptr), 0);
	}
	~Rig()
	{
		bb_status_led_close(led);
		bb_gpio_chip_close(chip);
	}
	Edges history(uint64_t origin) const
	{
		const bb_gpio_sim_sample *h;
		int n = bb_gpio_sim_history(chip, 2, &h);
		Edges e;
		for (int i = 0; i < n; i++)
			e.push_back({ h[i].t_mono_ns - origin, h[i].value });
		return e;
	}
	// Step exactly when the stepper asks, until end.
	void runUntil(uint64_t end)
	{
		uint64_t t = kT0, next = 0;
		while (t < end) {
			ASSERT_EQ(bb_status_led_step(led, t, &next), 0);
			ASSERT_GT(next, t);
			t = next;
		}
	}
};

// Frequency and duty of a history, from its rising edges.
void measure(const Edges &e, uint64_t end, double *freq_hz, double *duty)
{
	std::vector<uint64_t> rises;
	uint64_t on = 0;
	for (size_t i = 0; i < e.size(); i++) {
		if (e[i].second)
			rises.push_back(e[i].first);
		uint64_t until = i + 1 < e.size() ? e[i + 1].first : end;
		if (e[i].second)
			on += until - e[i].first;
	}
	*freq_hz = rises.size() > 1 ? (rises.size() - 1) * 1e9 / (rises.back() - rises.front()) : 0;
	*duty = (double)on / (double)(end - e.front().first);
}

} // namespace

TEST(StatusLed, PureFunctionSamples)
{
	EXPECT_EQ(bb_status_led_value(BB_STATUS_OFF, 0), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_OFF, 123456789), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_BOOTING, 0), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_BOOTING, 124 * kMs), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_BOOTING, 125 * kMs), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_BOOTING, 250 * kMs), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_HEALTHY, 1899 * kMs), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_HEALTHY, 1950 * kMs), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_DEGRADED, 1499 * kMs), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_DEGRADED, 1500 * kMs), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_FAULT, 3150 * kMs), 0);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_FAULT, 3250 * kMs), 1);
	EXPECT_EQ(bb_status_led_value(BB_STATUS_FAULT, 3500 * kMs), 0);
	EXPECT_EQ(bb_status_led_value((bb_status_pattern)9, 0), -EINVAL);
	EXPECT_EQ(bb_status_led_next_change_ns(BB_STATUS_OFF, 5), BB_GPIO_NEVER);
	EXPECT_EQ(bb_status_led_next_change_ns(BB_STATUS_FAULT, 350 * kMs), 1000 * kMs);
	EXPECT_EQ(bb_status_led_next_change_ns(BB_STATUS_FAULT, 1000 * kMs), 1100 * kMs);
	EXPECT_STREQ(bb_status_pattern_name(BB_STATUS_DEGRADED), "degraded");
}

class StatusLedPattern : public ::testing::TestWithParam<bb_status_pattern> {};

TEST_P(StatusLedPattern, HistoryMatchesTableOverSixSeconds)
{
	// GIVEN the pattern set at kT0 WHEN stepped at the times the stepper asks for
	Rig rig;
	const uint64_t span = 6000 * kMs;
	ASSERT_EQ(bb_status_led_set_pattern(rig.led, GetParam(), kT0), 0);
	rig.runUntil(kT0 + span);
	// THEN the line history is exactly the table's edges
	EXPECT_EQ(rig.history(kT0), expected(GetParam(), span));
}

INSTANTIATE_TEST_SUITE_P(All, StatusLedPattern,
			 ::testing::Values(BB_STATUS_OFF, BB_STATUS_BOOTING, BB_STATUS_HEALTHY, BB_STATUS_DEGRADED,
					   BB_STATUS_FAULT),
			 [](const auto &info) { return std::string(bb_status_pattern_name(info.param)); });

TEST(StatusLed, MeasuredBlinkRates)
{
	const uint64_t span = 8000 * kMs;
	struct {
		bb_status_pattern p;
		double hz, duty;
	} want[] = { { BB_STATUS_BOOTING, 4.0, 0.5 }, { BB_STATUS_DEGRADED, 1.0, 0.5 },
		     { BB_STATUS_HEALTHY, 0.5, 0.95 }, { BB_STATUS_FAULT, 2.0 /* two flashes per s */, 0.2 } };
	for (auto w : want) {
		Rig rig;
		bb_status_led_set_pattern(rig.led, w.p, kT0);
		rig.runUntil(kT0 + span);
		double hz, duty;
		measure(rig.history(kT0), span, &hz, &duty);
		if (w.p == BB_STATUS_FAULT)
			hz = (double)(rig.history(kT0).size() / 2) / 8.0; // flashes per second
		EXPECT_NEAR(hz, w.hz, 0.02 * w.hz) << bb_status_pattern_name(w.p);
		EXPECT_NEAR(duty, w.duty, 0.01) << bb_status_pattern_name(w.p);
	}
}

TEST(StatusLed, LateCallerChangesAtItsOwnStepsOnly)
{
	// GIVEN a caller that wakes 0-20 ms late WHEN stepping DEGRADED for 10 s
	Rig rig;
	std::mt19937_64 rng(7);
	std::uniform_int_distribution<uint64_t> late(0, 20 * kMs);
	bb_status_led_set_pattern(rig.led, BB_STATUS_DEGRADED, kT0);
	uint64_t t = kT0, next;
	std::vector<uint64_t> step_times;
	while (t < kT0 + 10 * BB_NS_PER_S) {
		ASSERT_EQ(bb_status_led_step(rig.led, t, &next), 0);
		step_times.push_back(t);
		t = next + late(rng);
	}
	// THEN every change is 0-20 ms after its scheduled time, values alternate,
	// and the line is written once per change (no redundant writes)
	Edges got = rig.history(kT0);
	Edges want = expected(BB_STATUS_DEGRADED, 10 * BB_NS_PER_S);
	ASSERT_EQ(got.size(), want.size());
	for (size_t i = 0; i < got.size(); i++) {
		EXPECT_EQ(got[i].second, want[i].second) << i;
		EXPECT_GE(got[i].first, want[i].first) << i;
		EXPECT_LE(got[i].first, want[i].first + 20 * kMs) << i;
	}
	// AND extra steps between changes write nothing
	size_t before = got.size();
	ASSERT_EQ(bb_status_led_step(rig.led, step_times.back() + 1, &next), 0);
	ASSERT_EQ(bb_status_led_step(rig.led, step_times.back() + 2, &next), 0);
	EXPECT_EQ(rig.history(kT0).size(), before);
}

TEST(StatusLed, PatternChangeRestartsOnlyANewPattern)
{
	Rig rig;
	uint64_t next;
	bb_status_led_set_pattern(rig.led, BB_STATUS_DEGRADED, kT0);
	bb_status_led_step(rig.led, kT0, &next);
	// setting the same pattern 700 ms later does not restart it (LED stays off)
	bb_status_led_set_pattern(rig.led, BB_STATUS_DEGRADED, kT0 + 700 * kMs);
	bb_status_led_step(rig.led, kT0 + 700 * kMs, &next);
	EXPECT_EQ(next, kT0 + 1000 * kMs);
	// a fault at 1.25 s starts with a flash at once
	bb_status_led_step(rig.led, kT0 + 1000 * kMs, &next);
	bb_status_led_set_pattern(rig.led, BB_STATUS_FAULT, kT0 + 1250 * kMs);
	bb_status_led_step(rig.led, kT0 + 1250 * kMs, &next);
	EXPECT_EQ(next, kT0 + 1350 * kMs);
	// the 500 ms change was missed by this sparse caller: it went off at 700 ms
	Edges want = { { 0, 1 }, { 700 * kMs, 0 }, { 1000 * kMs, 1 } };
	Edges got = rig.history(kT0);
	EXPECT_EQ(got, want); // fault's first flash continues the lit LED: no write
	EXPECT_EQ(bb_status_led_set_pattern(rig.led, (bb_status_pattern)77, 0), -EINVAL);
}

TEST(StatusLed, NotFittedLineDoesNothing)
{
	bb_status_led *led = nullptr;
	ASSERT_EQ(bb_status_led_open(&led, nullptr, -1, nullptr), 0);
	uint64_t next = 0;
	EXPECT_EQ(bb_status_led_set_pattern(led, BB_STATUS_FAULT, 0), 0);
	EXPECT_EQ(bb_status_led_step(led, 10, &next), 0);
	EXPECT_EQ(next, BB_GPIO_NEVER);
	bb_status_led_close(led);
	EXPECT_EQ(bb_status_led_open(&led, nullptr, 3, nullptr), -EINVAL); // a line needs a chip
}
