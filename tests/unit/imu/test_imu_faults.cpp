// SPDX-License-Identifier: MIT
// FIFO overflow and desync, bus errors: retry with backoff, reinit, FAILED
// after the timeout and recovery when the bus comes back.
#include "imu_harness.h"

#include <bb/icm42688.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>

using bb::test::Harness;

namespace {

const uint64_t kMs = 1000000ull;

// Every emitted sample is a real chip sample: time and values match one truth record.
void expectNoGarbage(const Harness &h)
{
	const double lsb_a = bb_icm42688_accel_lsb_m_s2(h.params.cfg.accel_range_g);
	size_t j = 0;
	for (const bb_imu_sample &s : h.samples) {
		while (j + 1 < h.model.ntruth && h.model.truth[j + 1].t_ns <= s.hdr.t_meas_ns + 1000000)
			j++;
		// nearest of j and j-1
		size_t best = j;
		if (j > 0 && std::llabs((long long)h.model.truth[j - 1].t_ns - (long long)s.hdr.t_meas_ns) <
				     std::llabs((long long)h.model.truth[j].t_ns - (long long)s.hdr.t_meas_ns))
			best = j - 1;
		const icm_model_truth &tr = h.model.truth[best];
		ASSERT_LT(std::llabs((long long)tr.t_ns - (long long)s.hdr.t_meas_ns), 500000) << s.hdr.seq;
		for (int i = 0; i < 3; i++)
			ASSERT_NEAR(s.accel_m_s2[i], tr.accel_m_s2[i], lsb_a) << s.hdr.seq;
	}
	for (size_t i = 1; i < h.samples.size(); i++)
		ASSERT_GT(h.samples[i].hdr.t_meas_ns, h.samples[i - 1].hdr.t_meas_ns);
}

} // namespace

TEST(ImuOverflow, CountedResynchronisedNoGarbage)
{
	// GIVEN a running driver at 200 Hz
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 3000 * kMs, 20 * kMs);
	const size_t before = h.samples.size();
	// WHEN the service stalls for 1.5 s (300 samples, the FIFO holds 128)
	h.pollAt(h.t_ns + 1500 * kMs);
	h.runUntil(h.t_ns + 3000 * kMs, 20 * kMs);
	const bb_imu_counters *c = bb_imu_get_counters(h.imu);
	// THEN the overflow is seen and counted, the FIFO flushed
	EXPECT_EQ(c->overflows, 1u);
	EXPECT_GE(c->flushes, 2u); // start-up + overflow
	EXPECT_GT(h.model.overflow_drops, 0u);
	// AND the samples lost are counted: seq has a gap of exactly that many
	const uint32_t span = h.samples.back().hdr.seq - h.samples.front().hdr.seq + 1;
	EXPECT_EQ(span, h.samples.size() + c->samples_lost);
	EXPECT_GT(c->samples_lost, 280u);
	EXPECT_GT(h.samples.size(), before + 550);
	// AND nothing emitted is garbage
	expectNoGarbage(h);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
}

TEST(ImuOverflow, CorruptRecordDesyncsAndFlushes)
{
	// GIVEN a running driver
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	// WHEN a record in the FIFO has a broken header (a bit error on the bus)
	icm_model_advance(&h.model, h.t_ns + 15 * kMs);
	ASSERT_GE(h.model.fifo_len, 32u);
	h.model.fifo[(h.model.fifo_head + 16) % sizeof(h.model.fifo)] = 0x00;
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	// THEN the records before it are kept, the rest flushed, counted
	const bb_imu_counters *c = bb_imu_get_counters(h.imu);
	EXPECT_EQ(c->desyncs, 1u);
	EXPECT_GE(c->samples_lost, 1u);
	expectNoGarbage(h);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
}

TEST(ImuBusErrors, NackRetriesWithBackoff)
{
	// GIVEN a running driver
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 500 * kMs, 20 * kMs);
	const uint64_t resets = h.model.resets;
	// WHEN the next two transfers are NACKed
	h.model.nack_next = 2;
	const uint64_t t = h.t_ns + 20 * kMs;
	EXPECT_EQ(h.pollAt(t), -ENXIO);
	// THEN it retries after 1 ms, then 2 ms
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_RETRYING);
	EXPECT_EQ(bb_imu_next_poll_ns(h.imu), t + 1 * kMs);
	EXPECT_EQ(h.pollAt(t + 500000), 0); // too early: no bus access
	EXPECT_EQ(h.model.nack_next, 1);
	EXPECT_EQ(h.pollAt(t + 1 * kMs), -ENXIO);
	EXPECT_EQ(bb_imu_next_poll_ns(h.imu), t + 3 * kMs);
	EXPECT_GT(h.pollAt(t + 3 * kMs), 0);
	// AND it is OK again without a reinit and without losing samples
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	h.runUntil(h.t_ns + 500 * kMs, 20 * kMs);
	const bb_imu_counters *c = bb_imu_get_counters(h.imu);
	EXPECT_EQ(c->nacks, 2u);
	EXPECT_EQ(c->retries, 2u);
	EXPECT_EQ(c->reinits, 0u);
	EXPECT_EQ(c->samples_lost, 0u);
	EXPECT_EQ(h.model.resets, resets);
}

TEST(ImuBusErrors, RemoteIoIsANackToo)
{
	Harness h;
	ASSERT_TRUE(h.start());
	h.model.nack_next = 1;
	h.model.nack_err = -EREMOTEIO;
	EXPECT_EQ(h.pollAt(h.t_ns + 20 * kMs), -EREMOTEIO);
	EXPECT_EQ(bb_imu_get_counters(h.imu)->nacks, 1u);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_RETRYING);
}

TEST(ImuBusErrors, ReinitAfterConsecutiveFailures)
{
	// GIVEN a running driver
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 500 * kMs, 20 * kMs);
	// WHEN three transfers in a row fail
	h.model.nack_next = 3;
	h.runUntil(h.t_ns + 8 * kMs, 1 * kMs);
	// THEN it re-runs start-up (WHO_AM_I, reset, configure) ...
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_REINIT);
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	EXPECT_EQ(h.model.resets, 2u);
	EXPECT_EQ(bb_imu_get_counters(h.imu)->reinits, 1u);
	// ... and streams again
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	const size_t n = h.samples.size();
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	EXPECT_NEAR((double)(h.samples.size() - n), 200, 6);
	expectNoGarbage(h);
}

TEST(ImuBusErrors, FailedAfterTimeoutAndRecovery)
{
	// GIVEN a running driver
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 500 * kMs, 20 * kMs);
	// WHEN the bus sticks (every transfer times out)
	h.model.stuck = 1;
	const uint64_t t_stuck = h.t_ns;
	h.runUntil(t_stuck + 1500 * kMs, 20 * kMs);
	// THEN it is not FAILED before the 2 s timeout ...
	EXPECT_NE(bb_imu_get_state(h.imu), BB_IMU_FAILED);
	EXPECT_NE(bb_imu_get_state(h.imu), BB_IMU_OK);
	h.runUntil(t_stuck + 2100 * kMs, 20 * kMs);
	// ... and FAILED after it, retrying only once a second
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_FAILED);
	EXPECT_EQ(bb_imu_get_counters(h.imu)->failures, 1u);
	const uint64_t xfers = h.model.xfers;
	h.runUntil(h.t_ns + 3000 * kMs, 20 * kMs);
	EXPECT_LE(h.model.xfers - xfers, 4u);
	EXPECT_GT(bb_imu_get_counters(h.imu)->timeouts, 10u);
	// WHEN the bus comes back
	h.model.stuck = 0;
	h.runUntil(h.t_ns + 1200 * kMs, 20 * kMs);
	// THEN it recovers by itself and streams again
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	const size_t n = h.samples.size();
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	EXPECT_NEAR((double)(h.samples.size() - n), 200, 6);
	EXPECT_EQ(bb_imu_get_counters(h.imu)->failures, 1u);
	expectNoGarbage(h);
}

TEST(ImuBusErrors, ChipResetBehindOurBackIsReinitialised)
{
	// GIVEN a running driver
	Harness h;
	ASSERT_TRUE(h.start());
	h.runUntil(h.t_ns + 500 * kMs, 20 * kMs);
	// WHEN the chip resets itself (brown-out): it answers, but streams nothing
	const uint8_t rst[2] = {BB_ICM42688_REG_DEVICE_CONFIG, 0x01};
	ASSERT_EQ(h.bus.ops->xfer(h.bus.ctx, 0x68, rst, 2, nullptr, 0), 0);
	h.runUntil(h.t_ns + 1500 * kMs, 20 * kMs);
	// THEN the no-data timeout re-runs start-up and data flows again
	EXPECT_EQ(bb_imu_get_counters(h.imu)->no_data, 1u);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	const size_t n = h.samples.size();
	h.runUntil(h.t_ns + 1000 * kMs, 20 * kMs);
	EXPECT_NEAR((double)(h.samples.size() - n), 200, 6);
	expectNoGarbage(h);
}
