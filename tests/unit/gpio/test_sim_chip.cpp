// SPDX-License-Identifier: MIT
// The simulated chip and the edge reader: edges in with timestamps, edges
// out in order with seq; losses show as seq gaps and in the counters.
#include <bb/gpio.h>
#include <bb/gpio_sim.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <poll.h>
#include <vector>

namespace {

struct SimChip {
	bb_gpio_chip *chip = nullptr;
	explicit SimChip(bb_gpio_sim_config cfg = { nullptr, nullptr, 8, 0, 0, 0 })
	{
		EXPECT_EQ(bb_gpio_sim_open(&chip, &cfg), 0);
	}
	~SimChip() { bb_gpio_chip_close(chip); }
};

int pollIn(int fd)
{
	pollfd p = { fd, POLLIN, 0 };
	return poll(&p, 1, 0);
}

std::vector<bb_gpio_edge> readAll(bb_gpio_edge_reader *r)
{
	std::vector<bb_gpio_edge> out;
	bb_gpio_edge buf[5]; // smaller than the queue: exercises partial reads
	int n;
	while ((n = bb_gpio_edge_reader_read(r, buf, 5)) > 0)
		out.insert(out.end(), buf, buf + n);
	EXPECT_EQ(n, 0);
	return out;
}

} // namespace

TEST(GpioSim, ChipInfo)
{
	SimChip s;
	bb_gpio_chip_info info;
	bb_gpio_chip_get_info(s.chip, &info);
	EXPECT_STREQ(info.name, "gpiosim0");
	EXPECT_STREQ(info.label, "bb-gpio-sim");
	EXPECT_EQ(info.num_lines, 8u);
	EXPECT_STREQ(bb_gpio_chip_backend(s.chip), "sim");
}

TEST(GpioSim, RequestErrors)
{
	SimChip s;
	bb_gpio_line *a = nullptr, *b = nullptr;
	// GIVEN line 3 is taken THEN a second request is -EBUSY, as in the kernel.
	ASSERT_EQ(bb_gpio_request_input(&a, s.chip, 3, BB_GPIO_EDGE_RISING, "t"), 0);
	EXPECT_EQ(bb_gpio_request_output(&b, s.chip, 3, 0, "t"), -EBUSY);
	EXPECT_EQ(bb_gpio_request_input(&b, s.chip, 8, BB_GPIO_EDGE_RISING, "t"), -EINVAL);
	EXPECT_EQ(bb_gpio_request_input(&b, s.chip, 1, (bb_gpio_edge_mode)0, "t"), -EINVAL);
	EXPECT_EQ(bb_gpio_line_set_value(a, 1, 0), -EINVAL); // an input
	EXPECT_EQ(bb_gpio_sim_requested(s.chip, 3), 1);
	bb_gpio_line_release(a);
	EXPECT_EQ(bb_gpio_sim_requested(s.chip, 3), 0);
	// AND the hardware open path refuses a sim chip's name
	bb_gpio_sim_config bad = { nullptr, nullptr, 0, 0, 0, 0 };
	bb_gpio_chip *c = nullptr;
	EXPECT_EQ(bb_gpio_sim_open(&c, &bad), -EINVAL);
}

TEST(GpioSim, EdgesInTimestampsOutInOrderWithSeq)
{
	SimChip s;
	bb_gpio_edge_reader *r = nullptr;
	ASSERT_EQ(bb_gpio_edge_reader_open(&r, s.chip, 2, BB_GPIO_EDGE_BOTH, "pps"), 0);
	const int fd = bb_gpio_edge_reader_fd(r);
	ASSERT_GE(fd, 0);
	EXPECT_EQ(pollIn(fd), 0); // nothing queued yet

	// GIVEN ten alternating edges, 1.0 s and 100 ms pulses
	std::vector<uint64_t> t;
	for (int i = 0; i < 10; i++)
		t.push_back(1000 * BB_NS_PER_S + (i / 2) * BB_NS_PER_S + (i % 2) * 100 * BB_NS_PER_MS + i);
	for (int i = 0; i < 10; i++)
		ASSERT_EQ(bb_gpio_sim_inject_edge(s.chip, 2, i % 2 == 0, t[i]), 1);
	// THEN the fd polls readable and the edges come out as they went in
	EXPECT_EQ(pollIn(fd), 1);
	auto ev = readAll(r);
	ASSERT_EQ(ev.size(), 10u);
	for (int i = 0; i < 10; i++) {
		EXPECT_EQ(ev[i].t_mono_ns, t[i]) << i;
		EXPECT_EQ(ev[i].seq, (uint32_t)(i + 1)) << i;
		EXPECT_EQ(ev[i].rising, i % 2 == 0) << i;
	}
	EXPECT_EQ(pollIn(fd), 0); // drained
	bb_gpio_edge_stats st;
	bb_gpio_edge_reader_stats(r, &st);
	EXPECT_EQ(st.edges, 10u);
	EXPECT_EQ(st.missed, 0u);
	EXPECT_EQ(st.overruns, 0u);
	bb_gpio_edge_reader_close(r);
}

TEST(GpioSim, RisingOnlyFiltersFallingEdges)
{
	SimChip s;
	bb_gpio_edge_reader *r = nullptr;
	ASSERT_EQ(bb_gpio_edge_reader_open(&r, s.chip, 0, BB_GPIO_EDGE_RISING, "pps"), 0);
	EXPECT_EQ(bb_gpio_sim_inject_edge(s.chip, 0, 1, 100), 1);
	EXPECT_EQ(bb_gpio_sim_inject_edge(s.chip, 0, 0, 200), 0);
	EXPECT_EQ(bb_gpio_sim_inject_edge(s.chip, 0, 1, 300), 1);
	auto ev = readAll(r);
	ASSERT_EQ(ev.size(), 2u);
	EXPECT_EQ(ev[0].t_mono_ns, 100u);
	EXPECT_EQ(ev[1].t_mono_ns, 300u);
	EXPECT_EQ(ev[1].seq, 2u); // a filtered edge is not a loss
	bb_gpio_edge_reader_close(r);
}

TEST(GpioSim, QueueOverflowShowsAsSeqGap)
{
	bb_gpio_sim_config cfg = { "gpiochip9", "overflow", 4, 16, 0, 0 };
	SimChip s(cfg);
	bb_gpio_edge_reader *r = nullptr;
	ASSERT_EQ(bb_gpio_edge_reader_open(&r, s.chip, 1, BB_GPIO_EDGE_RISING, "drdy"), 0);
	// GIVEN a consumer that stalls for 20 data-ready pulses with a 16-deep queue
	for (int i = 0; i < 20; i++)
		EXPECT_EQ(bb_gpio_sim_inject_edge(s.chip, 1, 1, 1000 + i), i < 16 ? 1 : -ENOSPC) << i;
	EXPECT_EQ(bb_gpio_sim_dropped(s.chip, 1), 4);
	auto ev = readAll(r);
	ASSERT_EQ(ev.size(), 16u);
	EXPECT_EQ(ev.back().seq, 16u);
	// WHEN the next pulse arrives THEN its seq shows the four lost ones
	EXPECT_EQ(bb_gpio_sim_inject_edge(s.chip, 1, 1, 2000), 1);
	ev = readAll(r);
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_EQ(ev[0].seq, 21u);
	bb_gpio_edge_stats st;
	bb_gpio_edge_reader_stats(r, &st);
	EXPECT_EQ(st.edges, 17u);
	EXPECT_EQ(st.missed, 4u);
	EXPECT_EQ(st.overruns, 1u);
	bb_gpio_edge_reader_close(r);
}

TEST(GpioSim, V1StyleLossInferredFromPolarity)
{
	// GIVEN events without sequence numbers (uAPI v1) on a both-edge line
	bb_gpio_sim_config cfg = { nullptr, nullptr, 2, 16, 0, 1 };
	SimChip s(cfg);
	bb_gpio_edge_reader *r = nullptr;
	ASSERT_EQ(bb_gpio_edge_reader_open(&r, s.chip, 0, BB_GPIO_EDGE_BOTH, "pps"), 0);
	// WHEN a falling edge goes missing (rise, rise)
	bb_gpio_sim_inject_edge(s.chip, 0, 1, 10);
	bb_gpio_sim_inject_edge(s.chip, 0, 0, 20);
	bb_gpio_sim_inject_edge(s.chip, 0, 1, 30);
	bb_gpio_sim_inject_edge(s.chip, 0, 1, 50);
	auto ev = readAll(r);
	ASSERT_EQ(ev.size(), 4u);
	// THEN the repeat counts as one lost edge and seq skips one
	EXPECT_EQ(ev[2].seq, 3u);
	EXPECT_EQ(ev[3].seq, 5u);
	bb_gpio_edge_stats st;
	bb_gpio_edge_reader_stats(r, &st);
	EXPECT_EQ(st.missed, 1u);
	EXPECT_EQ(st.overruns, 1u);
	bb_gpio_edge_reader_close(r);
}

TEST(GpioSim, RealtimeStampedEventsComeOutMonotonic)
{
	// GIVEN a chip that stamps like a pre-5.7 kernel (CLOCK_REALTIME)
	bb_gpio_sim_config cfg = { nullptr, nullptr, 1, 16, 1, 0 };
	SimChip s(cfg);
	bb_gpio_line *line = nullptr;
	ASSERT_EQ(bb_gpio_request_input(&line, s.chip, 0, BB_GPIO_EDGE_RISING, "pps"), 0);
	const uint64_t t = bb_time_monotonic_ns() - 5 * BB_NS_PER_MS;
	ASSERT_EQ(bb_gpio_sim_inject_edge(s.chip, 0, 1, t), 1);
	bb_gpio_event ev;
	ASSERT_EQ(bb_gpio_line_read_events(line, &ev, 1), 1);
	// THEN the driver hands out CLOCK_MONOTONIC (to the clock-pair precision)
	EXPECT_LT(std::llabs((long long)(ev.t_mono_ns - t)), 1000LL * 1000) << ev.t_mono_ns << " vs " << t;
	EXPECT_EQ(ev.line_seqno, 1u);
	bb_gpio_line_release(line);
}

TEST(GpioSim, OutputHistoryRecordsEveryChange)
{
	SimChip s;
	bb_gpio_line *out = nullptr;
	ASSERT_EQ(bb_gpio_request_output(&out, s.chip, 5, 1, "led"), 0);
	EXPECT_EQ(bb_gpio_sim_value(s.chip, 5), 1);
	EXPECT_EQ(bb_gpio_line_fd(out), -EINVAL);
	EXPECT_EQ(bb_gpio_line_set_value(out, 0, 100), 0);
	EXPECT_EQ(bb_gpio_line_set_value(out, 7, 250), 0); // any non-zero is 1
	const bb_gpio_sim_sample *h = nullptr;
	ASSERT_EQ(bb_gpio_sim_history(s.chip, 5, &h), 2);
	EXPECT_EQ(h[0].t_mono_ns, 100u);
	EXPECT_EQ(h[0].value, 0);
	EXPECT_EQ(h[1].t_mono_ns, 250u);
	EXPECT_EQ(h[1].value, 1);
	EXPECT_EQ(bb_gpio_sim_value(s.chip, 5), 1);
	bb_gpio_line_release(out);
	// The history outlives the request, for the test to read.
	EXPECT_EQ(bb_gpio_sim_history(s.chip, 5, &h), 2);
	EXPECT_EQ(bb_gpio_sim_history(s.chip, 99, &h), -EINVAL);
}
