// SPDX-License-Identifier: MIT
// LED target: modulation schedule measured back from the simulated lines.
#include <bb/gpio_sim.h>
#include <bb/led_target.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr uint64_t kMs = BB_NS_PER_MS;
constexpr uint64_t kT0 = 777 * BB_NS_PER_S + 123456; // an epoch that is not a round number

enum { kBlueLine = 4, kRedLine = 6, kGreenLine = 1 };

struct Rig {
	bb_gpio_chip *chip = nullptr;
	bb_led_target *target = nullptr;
	explicit Rig(int green = kGreenLine)
	{
		bb_gpio_sim_config cfg = { nullptr, nullptr, 8, 0, 0, 0 };
		EXPECT_EQ(bb_gpio_sim_open(&chip, &cfg), 0);
		const int lines[BB_LED_COLOURS] = { kBlueLine, kRedLine, green };
		EXPECT_EQ(bb_led_target_open(&target, chip, lines, nullptr), 0);
	}
	~Rig()
	{
		bb_led_target_close(target);
		bb_gpio_chip_close(chip);
	}
	std::vector<bb_gpio_sim_sample> history(int line) const
	{
		const bb_gpio_sim_sample *h;
		int n = bb_gpio_sim_history(chip, line, &h);
		return std::vector<bb_gpio_sim_sample>(h, h + (n > 0 ? n : 0));
	}
	void run(uint64_t from, uint64_t until, uint64_t max_late_ns = 0)
	{
		std::mt19937_64 rng(3);
		std::uniform_int_distribution<uint64_t> late(0, max_late_ns);
		uint64_t t = from, next;
		while (t < until) {
			ASSERT_EQ(bb_led_target_step(target, t, &next), 0);
			ASSERT_GT(next, t);
			if (next == BB_GPIO_NEVER)
				break;
			t = next + late(rng);
		}
	}
};

struct Measured {
	double freq_hz, duty;
	size_t rises;
};

// From rising edge to rising edge: the camera-side estimate.
Measured measure(const std::vector<bb_gpio_sim_sample> &h)
{
	std::vector<uint64_t> rise, fall;
	for (const auto &s : h)
		(s.value ? rise : fall).push_back(s.t_mono_ns);
	Measured m{ 0, 0, rise.size() };
	if (rise.size() < 2)
		return m;
	m.freq_hz = (rise.size() - 1) * 1e9 / (double)(rise.back() - rise.front());
	double on = 0;
	size_t periods = 0;
	for (size_t i = 0; i + 1 < rise.size(); i++) {
		for (uint64_t f : fall)
			if (f > rise[i] && f < rise[i + 1]) {
				on += (double)(f - rise[i]) / (double)(rise[i + 1] - rise[i]);
				periods++;
				break;
			}
	}
	m.duty = periods ? on / periods : 0;
	return m;
}

bb_led_modulation square(double hz, double duty)
{
	bb_led_modulation m{};
	m.mode = BB_LED_SQUARE;
	m.freq_hz = hz;
	m.duty = duty;
	return m;
}

} // namespace

TEST(LedTarget, SquareWavesMeasuredFromHistory)
{
	// GIVEN blue 2 Hz 50 %, red 3 Hz 25 %, green 5 Hz 10 %, one epoch
	Rig rig;
	const bb_led_modulation blue = square(2, 0.5), red = square(3, 0.25), green = square(5, 0.1);
	ASSERT_EQ(bb_led_target_set(rig.target, BB_LED_BLUE, &blue, kT0), 0);
	ASSERT_EQ(bb_led_target_set(rig.target, BB_LED_RED, &red, kT0), 0);
	ASSERT_EQ(bb_led_target_set(rig.target, BB_LED_GREEN, &green, kT0), 0);
	// WHEN stepped for (just under) 10 s at the times asked for
	rig.run(kT0, kT0 + 9990 * kMs);
	// THEN frequency and duty measured from each line's history are the ones set
	struct {
		int line;
		double hz, duty;
	} want[] = { { kBlueLine, 2, 0.5 }, { kRedLine, 3, 0.25 }, { kGreenLine, 5, 0.1 } };
	for (auto w : want) {
		Measured m = measure(rig.history(w.line));
		EXPECT_NEAR(m.freq_hz, w.hz, 1e-6 * w.hz) << w.line;
		EXPECT_NEAR(m.duty, w.duty, 1e-6) << w.line;
		EXPECT_EQ(m.rises, (size_t)std::lround(10 * w.hz)) << w.line;
		// AND phase 0 is the epoch: the first rise is at kT0
		EXPECT_EQ(rig.history(w.line).front().t_mono_ns, kT0) << w.line;
	}
}

TEST(LedTarget, LateCallerKeepsFrequencyAndDuty)
{
	// GIVEN a caller that wakes up to 5 ms late
	Rig rig;
	bb_led_modulation m = square(2, 0.3);
	bb_led_target_set(rig.target, BB_LED_BLUE, &m, kT0);
	rig.run(kT0, kT0 + 30 * BB_NS_PER_S, 5 * kMs);
	// THEN the schedule is kept in the long run (no drift from lateness)
	Measured got = measure(rig.history(kBlueLine));
	EXPECT_NEAR(got.freq_hz, 2.0, 2.0 * 6e-3 / 30);
	EXPECT_NEAR(got.duty, 0.3, 0.02);
}

TEST(LedTarget, OnOffCodeSchedule)
{
	// GIVEN green sends 0b10110000 (MSB first), 100 ms per bit, repeating
	Rig rig;
	bb_led_modulation m{};
	m.mode = BB_LED_CODE;
	m.code = 0xB0;
	m.code_bits = 8;
	m.bit_ns = 100 * kMs;
	ASSERT_EQ(bb_led_target_set(rig.target, BB_LED_GREEN, &m, kT0), 0);
	rig.run(kT0, kT0 + 1600 * kMs);
	// THEN the line shows on 0-100, off 100-200, on 200-400, off 400-800 ms, twice
	std::vector<std::pair<uint64_t, int>> want = {
		{ 0, 1 }, { 100, 0 }, { 200, 1 }, { 400, 0 }, { 800, 1 }, { 900, 0 }, { 1000, 1 }, { 1200, 0 },
	};
	auto h = rig.history(kGreenLine);
	ASSERT_EQ(h.size(), want.size());
	for (size_t i = 0; i < h.size(); i++) {
		EXPECT_EQ(h[i].t_mono_ns, kT0 + want[i].first * kMs) << i;
		EXPECT_EQ(h[i].value, want[i].second) << i;
	}
	// AND blue and red, left OFF, were written off once and never again
	EXPECT_EQ(rig.history(kBlueLine).size(), 1u);
	EXPECT_EQ(rig.history(kBlueLine)[0].value, 0);
}

TEST(LedTarget, NotFittedChannelIsSkipped)
{
	// GIVEN green not fitted (-1)
	Rig rig(-1);
	EXPECT_EQ(bb_led_target_fitted(rig.target, BB_LED_GREEN), 0);
	EXPECT_EQ(bb_led_target_fitted(rig.target, BB_LED_BLUE), 1);
	bb_led_modulation fast = square(10, 0.5), on{};
	on.mode = BB_LED_ON;
	// THEN setting it is accepted, and only the fitted lines are driven
	EXPECT_EQ(bb_led_target_set(rig.target, BB_LED_GREEN, &fast, kT0), 0);
	EXPECT_EQ(bb_led_target_set(rig.target, BB_LED_RED, &on, kT0), 0);
	uint64_t next;
	ASSERT_EQ(bb_led_target_step(rig.target, kT0, &next), 0);
	EXPECT_EQ(next, BB_GPIO_NEVER); // red steady, blue off, green skipped
	EXPECT_EQ(rig.history(kRedLine).size(), 1u);
	EXPECT_EQ(bb_gpio_sim_value(rig.chip, kRedLine), 1);
	EXPECT_EQ(bb_gpio_sim_requested(rig.chip, kGreenLine), 0);
	// AND a target with nothing fitted needs no chip
	bb_led_target *none = nullptr;
	const int lines[BB_LED_COLOURS] = { -1, -1, -1 };
	ASSERT_EQ(bb_led_target_open(&none, nullptr, lines, nullptr), 0);
	EXPECT_EQ(bb_led_target_step(none, 0, &next), 0);
	EXPECT_EQ(next, BB_GPIO_NEVER);
	bb_led_target_close(none);
}

TEST(LedTarget, EpochInTheFutureHoldsOff)
{
	Rig rig;
	bb_led_modulation m = square(1, 0.5);
	bb_led_target_set(rig.target, BB_LED_BLUE, &m, kT0 + BB_NS_PER_S);
	uint64_t next;
	ASSERT_EQ(bb_led_target_step(rig.target, kT0, &next), 0);
	EXPECT_EQ(next, kT0 + BB_NS_PER_S);
	EXPECT_EQ(bb_gpio_sim_value(rig.chip, kBlueLine), 0);
	ASSERT_EQ(bb_led_target_step(rig.target, next, &next), 0);
	EXPECT_EQ(bb_gpio_sim_value(rig.chip, kBlueLine), 1);
	EXPECT_EQ(next, kT0 + 1500 * kMs);
}

TEST(LedTarget, ModulationChecks)
{
	bb_led_modulation m = square(0, 0.5);
	EXPECT_EQ(bb_led_modulation_check(&m), -ERANGE);
	m = square(2000, 0.5);
	EXPECT_EQ(bb_led_modulation_check(&m), -ERANGE);
	m = square(2, 1.0);
	EXPECT_EQ(bb_led_modulation_check(&m), -ERANGE);
	m = square(2, 0.0);
	EXPECT_EQ(bb_led_modulation_check(&m), -ERANGE);
	m = square(NAN, 0.5);
	EXPECT_EQ(bb_led_modulation_check(&m), -ERANGE);
	m = square(3, 0.5);
	EXPECT_EQ(bb_led_modulation_check(&m), 0);
	uint64_t period, on;
	bb_led_square_ns(&m, &period, &on);
	EXPECT_EQ(period, 333333333u);
	EXPECT_EQ(on, 166666667u);
	bb_led_modulation c{};
	c.mode = BB_LED_CODE;
	c.code_bits = 0;
	c.bit_ns = 100 * kMs;
	EXPECT_EQ(bb_led_modulation_check(&c), -EINVAL);
	c.code_bits = 33;
	EXPECT_EQ(bb_led_modulation_check(&c), -EINVAL);
	c.code_bits = 4;
	c.bit_ns = 1000;
	EXPECT_EQ(bb_led_modulation_check(&c), -ERANGE);
	c.bit_ns = 50 * kMs;
	c.code = 0xF; // all ones: steady on
	EXPECT_EQ(bb_led_modulation_value(&c, 123 * kMs), 1);
	EXPECT_EQ(bb_led_modulation_next_change_ns(&c, 0), BB_GPIO_NEVER);
	bb_led_modulation bad{};
	bad.mode = (bb_led_mode)9;
	EXPECT_EQ(bb_led_modulation_check(&bad), -EINVAL);
	EXPECT_EQ(bb_led_modulation_value(&bad, 0), -EINVAL);
	Rig rig;
	EXPECT_EQ(bb_led_target_set(rig.target, BB_LED_BLUE, &bad, 0), -EINVAL);
	EXPECT_EQ(bb_led_target_set(rig.target, (bb_led_colour)3, &m, 0), -EINVAL);
}
