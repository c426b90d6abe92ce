// SPDX-License-Identifier: MIT
// The timestamper on its own (pure): jitter bound, 16-bit wrap, the
// simulator's recording shape, and replay == live on the driver.
#include "imu_harness.h"

#include <bb/icm42688.h>
#include <bb/imu_timestamper.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

// A chip sampling at odr_hz on a clock ppm fast, its counter starting at
// chip_offset_us; bursts hold every sample taken before the FIFO latch.
struct Chip {
	double odr_hz = 200, ppm = 100;
	double chip_offset_us = 4321.0;
	uint64_t t0_ns = 5000000000ull;
	uint64_t k = 0; // next sample

	uint64_t sampleTime(uint64_t i) const
	{
		return t0_ns + (uint64_t)std::llround((double)i * 1e9 / (odr_hz * (1 + ppm * 1e-6)));
	}
	uint16_t tick(uint64_t t_ns) const
	{
		const double us = chip_offset_us + (double)t_ns / 1000.0 * (1 + ppm * 1e-6);
		return (uint16_t)((uint64_t)std::llround(us) & 0xffff);
	}
	// Bytes of the samples taken up to latch_ns; their true times appended.
	std::vector<uint8_t> burst(uint64_t latch_ns, std::vector<uint64_t> *truth, size_t drop = 0)
	{
		std::vector<uint8_t> b;
		while (sampleTime(k) <= latch_ns) {
			const uint64_t t = sampleTime(k++);
			if (drop) {
				drop--;
				continue;
			}
			bb_icm42688_packet p{};
			p.accel[2] = -8192;
			p.timestamp_us = tick(t);
			b.resize(b.size() + 16);
			bb_icm42688_encode_packet(&p, b.data() + b.size() - 16);
			truth->push_back(t);
		}
		return b;
	}
};

struct Errors {
	double max_abs_us = 0, max_spacing_us = 0;
	size_t n = 0;
};

bb_imu_timestamper makeTs(int odr_hz)
{
	bb_imu_timestamper ts;
	bb_imu_config cfg{};
	cfg.odr_hz = odr_hz;
	cfg.accel_range_g = 4;
	cfg.gyro_range_dps = 500;
	EXPECT_EQ(bb_imu_timestamper_init(&ts, &bb_imu_chip_icm42688, &cfg, 0, 0), 0);
	return ts;
}

// Run reads every read_ns (plus a uniform scheduling delay up to sched_ns,
// plus recorded-time noise of +-noise_ns) for dur_s; errors after skip_s.
Errors run(Chip chip, uint64_t read_ns, uint64_t sched_ns, int64_t noise_ns, double dur_s, double skip_s)
{
	bb_imu_timestamper ts = makeTs((int)chip.odr_hz);
	std::mt19937_64 rng(42);
	std::uniform_int_distribution<uint64_t> sched(0, sched_ns);
	std::uniform_int_distribution<int64_t> noise(-noise_ns, noise_ns);
	const double period_ns = 1e9 / (chip.odr_hz * (1 + chip.ppm * 1e-6));
	Errors e;
	uint64_t prev_t = 0, prev_true = 0;
	for (uint64_t r = 1; r * read_ns < dur_s * 1e9; r++) {
		const uint64_t latch = chip.t0_ns + r * read_ns + sched(rng);
		std::vector<uint64_t> truth;
		std::vector<uint8_t> b = chip.burst(latch, &truth);
		bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
		const int n = bb_imu_timestamper_feed(&ts, b.data(), b.size(), latch + noise(rng), 0, out,
						     BB_IMU_MAX_BURST_SAMPLES);
		EXPECT_EQ(n, (int)truth.size());
		for (int i = 0; i < n; i++) {
			const uint64_t t = out[i].hdr.t_meas_ns;
			if (prev_t) {
				EXPECT_GT(t, prev_t);
			}
			if (truth[i] > chip.t0_ns + skip_s * 1e9 && prev_t) {
				const double sp = ((double)t - (double)prev_t) - ((double)truth[i] - (double)prev_true);
				e.max_spacing_us = std::max(e.max_spacing_us, std::fabs(sp) / 1e3);
				e.max_abs_us = std::max(e.max_abs_us, std::fabs((double)t - (double)truth[i]) / 1e3);
				e.n++;
			}
			prev_t = t;
			prev_true = truth[i];
		}
	}
	(void)period_ns;
	return e;
}

} // namespace

TEST(ImuTimestamp, JitterBound)
{
	// GIVEN a chip 100 ppm fast at 200 Hz, read every 20 ms plus a
	// scheduling delay spread over two sample periods (reads not
	// phase-locked to the samples), +-20 us noise on the recorded read time
	Chip chip;
	chip.ppm = 100;
	// WHEN two minutes of bursts are timestamped
	Errors e = run(chip, 20000000, 10000000, 20000, 120, 40);
	std::printf("jitter bound, 100 ppm, +-20 us: spacing error max %.2f us, absolute error max %.1f us (%zu samples)\n",
		    e.max_spacing_us, e.max_abs_us, e.n);
	// THEN once the fit has 40 s of history the spacing error stays below
	// 1.5 us (slew 1 us per sample + rate error) and the absolute error
	// below 60 us (measured 55 us; the first 40 s: 91 us, docs/IMU.md)
	EXPECT_GT(e.n, 15000u);
	EXPECT_LT(e.max_spacing_us, 1.5);
	EXPECT_LT(e.max_abs_us, 60.0);
	Errors early = run(chip, 20000000, 10000000, 20000, 40, 5);
	std::printf("jitter bound, 5..40 s: spacing error max %.2f us, absolute error max %.1f us\n",
		    early.max_spacing_us, early.max_abs_us);
	EXPECT_LT(early.max_spacing_us, 1.5);
	EXPECT_LT(early.max_abs_us, 100.0);
}

TEST(ImuTimestamp, FastClockAtThePercentLevel)
{
	// GIVEN an RC oscillator 1.5 % fast at 1 kHz, read every 10 ms +- 2 ms
	Chip chip;
	chip.ppm = 15000;
	chip.odr_hz = 1000;
	Errors e = run(chip, 10000000, 2000000, 20000, 90, 40);
	std::printf("1.5 %%, 1 kHz: spacing error max %.2f us, absolute error max %.1f us\n", e.max_spacing_us,
		    e.max_abs_us);
	EXPECT_LT(e.max_spacing_us, 1.5);
	EXPECT_LT(e.max_abs_us, 25.0); // measured 17.7 us
}

TEST(ImuTimestamp, PhaseLockedReadsBoundedSpacing)
{
	// GIVEN bursts shaped like the simulator's recordings: 200 Hz, chip
	// 40 ppm fast, a read every 20 ms exactly (4 periods: phase-locked),
	// log_time = read time
	Chip chip;
	chip.ppm = 40;
	chip.chip_offset_us = 0; // the simulator's counter is mono_us * (1 + ppm)
	Errors e = run(chip, 20000000, 0, 0, 60, 10);
	std::printf("phase-locked 40 ppm, 60 s: spacing max %.2f us, absolute max %.1f us\n", e.max_spacing_us,
		    e.max_abs_us);
	// THEN the spacing error stays at the slew bound; the absolute error
	// grows with the read phase drift (0.8 us per read), which cannot be
	// told from a slower chip until the phase wraps (P / 0.8 us = 125 s;
	// see docs/IMU.md)
	EXPECT_LT(e.max_spacing_us, 1.5);
	EXPECT_LT(e.max_abs_us, 40e-6 * 60e6 + 10);
}

TEST(ImuTimestamp, PhaseLockedReadsOverManyWraps)
{
	// GIVEN the same, for 400 s (the read phase wraps every 125 s)
	Chip chip;
	chip.ppm = 40;
	chip.chip_offset_us = 0;
	Errors e = run(chip, 20000000, 0, 0, 400, 10);
	std::printf("phase-locked 40 ppm, 10..400 s: spacing max %.2f us, absolute max %.1f us\n", e.max_spacing_us,
		    e.max_abs_us);
	// THEN the times never leave the sample they belong to (error < one
	// period) and stay increasing; spacing jumps only where a wrap moved
	// the fit by more than step_ns (counted as steps, see docs/IMU.md)
	EXPECT_LT(e.max_abs_us, 5000.0);
}

TEST(ImuTimestamp, SimulatorWithReadScatter)
{
	// GIVEN the simulator's chip with reads scattered over a period
	Chip chip;
	chip.ppm = 40;
	chip.chip_offset_us = 0;
	Errors e = run(chip, 20000000, 5000000, 0, 90, 40);
	std::printf("40 ppm, reads scattered over a period: spacing max %.2f us, absolute max %.1f us\n",
		    e.max_spacing_us, e.max_abs_us);
	// THEN the sample times are within tens of us of the truth (measured
	// 49 us: the window minima are not at zero delay; docs/IMU.md)
	EXPECT_LT(e.max_abs_us, 60.0);
	EXPECT_LT(e.max_spacing_us, 1.5);
}

TEST(ImuTimestamp, SixteenBitWrap)
{
	// GIVEN 1 kHz samples whose 16-bit us timestamp wraps every 65.536 ms,
	// read at intervals from 10 ms to 120 ms (longer than a wrap)
	Chip chip;
	chip.odr_hz = 1000;
	chip.ppm = -30;
	chip.chip_offset_us = 65000; // wraps 0.5 ms after start
	bb_imu_timestamper ts = makeTs(1000);
	uint64_t t = chip.t0_ns, prev = 0;
	size_t total = 0;
	const uint64_t gaps_ms[] = {10, 50, 65, 66, 70, 120, 20, 100};
	for (int r = 0; r < 200; r++) {
		t += gaps_ms[r % 8] * 1000000ull;
		std::vector<uint64_t> truth;
		std::vector<uint8_t> b = chip.burst(t, &truth);
		bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
		const int n = bb_imu_timestamper_feed(&ts, b.data(), b.size(), t, 0, out, BB_IMU_MAX_BURST_SAMPLES);
		ASSERT_EQ(n, (int)truth.size());
		for (int i = 0; i < n; i++) {
			// THEN times increase by one period, never by a wrap
			if (prev) {
				ASSERT_NEAR((double)(out[i].hdr.t_meas_ns - prev), 1e6, 1e3) << r << " " << i;
			}
			prev = out[i].hdr.t_meas_ns;
		}
		total += n;
	}
	EXPECT_EQ(ts.stats.samples_lost, 0u);
	EXPECT_EQ(ts.seq, total);
}

TEST(ImuTimestamp, GapLongerThanAWrapIsCountedExactly)
{
	// GIVEN a running stream, then 250 samples (250 ms, almost 4 wraps) lost
	Chip chip;
	chip.odr_hz = 1000;
	chip.ppm = 60;
	bb_imu_timestamper ts = makeTs(1000);
	uint64_t t = chip.t0_ns;
	bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
	std::vector<uint64_t> truth;
	for (int r = 0; r < 300; r++) { // 3 s of 10 ms reads: the line is fitted
		t += 10000000ull;
		truth.clear();
		std::vector<uint8_t> b = chip.burst(t, &truth);
		ASSERT_EQ(bb_imu_timestamper_feed(&ts, b.data(), b.size(), t, 0, out, BB_IMU_MAX_BURST_SAMPLES),
			  (int)truth.size());
	}
	const uint32_t seq_before = ts.seq;
	// WHEN 250 samples are dropped (FIFO flushed after an overflow)
	t += 260000000ull;
	truth.clear();
	std::vector<uint8_t> b = chip.burst(t, &truth, 250);
	const int n = bb_imu_timestamper_feed(&ts, b.data(), b.size(), t, 0, out, BB_IMU_MAX_BURST_SAMPLES);
	// THEN the loss is counted exactly, seq jumps by it, times stay right
	ASSERT_EQ(n, (int)truth.size());
	EXPECT_EQ(ts.stats.samples_lost, 250u);
	EXPECT_EQ(out[0].hdr.seq, seq_before + 250);
	for (int i = 0; i < n; i++)
		EXPECT_NEAR((double)out[i].hdr.t_meas_ns, (double)truth[i], 1000000) << i; // phase-locked reads: within a period
}

TEST(ImuTimestamp, BackwardsTimestampsAreNotEmitted)
{
	// GIVEN a burst whose third record repeats the second's timestamp
	Chip chip;
	bb_imu_timestamper ts = makeTs(200);
	std::vector<uint64_t> truth;
	std::vector<uint8_t> b = chip.burst(chip.t0_ns + 30000000ull, &truth);
	ASSERT_GE(truth.size(), 4u);
	b[2 * 16 + 14] = b[1 * 16 + 14];
	b[2 * 16 + 15] = b[1 * 16 + 15];
	bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
	const int n = bb_imu_timestamper_feed(&ts, b.data(), b.size(), chip.t0_ns + 30000000ull, 0, out,
					     BB_IMU_MAX_BURST_SAMPLES);
	// THEN only the records before it come out, and the caller is told to flush
	EXPECT_EQ(n, 2);
	EXPECT_TRUE(ts.last_desync);
	EXPECT_EQ(ts.stats.samples_dropped, truth.size() - 2);
}

TEST(ImuTimestamp, TooSmallOutputConsumesNothing)
{
	Chip chip;
	bb_imu_timestamper ts = makeTs(200);
	std::vector<uint64_t> truth;
	std::vector<uint8_t> b = chip.burst(chip.t0_ns + 30000000ull, &truth);
	bb_imu_sample out[2];
	EXPECT_EQ(bb_imu_timestamper_feed(&ts, b.data(), b.size(), chip.t0_ns + 30000000ull, 0, out, 2), -ENOSPC);
	EXPECT_EQ(ts.stats.bursts, 0u);
}

TEST(ImuReplay, BurstsReplayToTheSameSamples)
{
	// GIVEN the live driver on the model, with polling jitter and an overflow
	bb::test::Harness h(25);
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 5000000000ull, 20000000ull, 3000000);
	h.pollAt(h.t_ns + 900000000ull); // overflow, flush
	h.runUntil(h.t_ns + 3000000000ull, 20000000ull, 3000000);
	ASSERT_GT(h.samples.size(), 1000u);
	ASSERT_GE(bb_imu_get_counters(h.imu)->overflows, 1u);
	// WHEN the recorded bursts (bytes, read time) go through a fresh timestamper
	bb_imu_timestamper ts;
	ASSERT_EQ(bb_imu_timestamper_init(&ts, &bb_imu_chip_icm42688, &h.params.cfg, 0, 0), 0);
	std::vector<bb_imu_sample> replay;
	for (const bb_imu_burst &b : h.bursts) {
		bb_imu_sample out[BB_IMU_MAX_BURST_SAMPLES];
		const int n = bb_imu_timestamper_feed(&ts, b.bytes, b.len, b.t_read_ns, 0, out, BB_IMU_MAX_BURST_SAMPLES);
		ASSERT_GE(n, 0);
		replay.insert(replay.end(), out, out + n);
	}
	// THEN the samples are identical, bit for bit
	ASSERT_EQ(replay.size(), h.samples.size());
	EXPECT_EQ(std::memcmp(replay.data(), h.samples.data(), replay.size() * sizeof(bb_imu_sample)), 0);
	EXPECT_EQ(ts.stats.samples_lost, bb_imu_get_counters(h.imu)->samples_lost);
}
