// SPDX-License-Identifier: MIT
// PPS discipline against a simulated GNSS receiver: 1 Hz edges with
// Gaussian jitter on a monotonic clock running 50 ppm fast, and a time
// sentence for each second 50-500 ms after its edge.
#include <bb/pps.h>
#include <bb/sample.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <vector>

namespace {

constexpr int64_t kS = BB_NS_PER_S;
constexpr int64_t kMs = BB_NS_PER_MS;
constexpr int64_t kUs = BB_NS_PER_US;

struct Receiver {
	uint64_t m0 = 86400 * kS + 123456789; // mono at UTC second 0 of the run
	int64_t u0 = 1700000000LL * kS;       // UTC second 0 of the run
	double ppm = 50.0;                    // mono runs fast by this much
	double jitter_ns = 1000.0;            // edge timestamp jitter, 1 sigma
	int seconds = 120;
	std::set<int> no_edge;                // seconds whose pulse is lost
	std::set<int> no_sentence;
	std::vector<std::pair<int, int64_t>> edge_shift; // (second, shift): pulse displaced
	std::vector<double> spurious_s;       // extra edges at these (fractional) seconds
	std::function<int64_t(int)> sentence_utc; // UTC reported for second N (default: truth)
	uint32_t seed = 1;

	uint64_t trueEdge(double n) const { return m0 + (uint64_t)std::llround(n * kS * (1 + ppm * 1e-6)); }
	int64_t trueUtc(uint64_t mono) const
	{
		return u0 + std::llround((double)(int64_t)(mono - m0) / (1 + ppm * 1e-6));
	}
};

struct Event {
	uint64_t t;
	int kind; // 0 edge, 1 sentence
	int64_t utc;
	int second;
};

struct Second {
	bb_pps_status st;
	double err_ns;        // mapped UTC - true UTC at the true edge time; NAN if unknown
};

std::vector<Event> events(const Receiver &rx)
{
	std::mt19937_64 rng(rx.seed);
	std::normal_distribution<double> jit(0.0, rx.jitter_ns);
	std::uniform_int_distribution<int64_t> delay(50 * kMs, 500 * kMs);
	std::vector<Event> ev;
	for (int n = 0; n < rx.seconds; n++) {
		const uint64_t e = rx.trueEdge(n);
		const double j = jit(rng);
		const int64_t d = delay(rng);
		if (!rx.no_edge.count(n)) {
			int64_t shift = 0;
			for (auto [s, sh] : rx.edge_shift)
				if (s == n)
					shift = sh;
			ev.push_back({ e + (uint64_t)std::llround(j) + (uint64_t)shift, 0, 0, n });
		}
		if (!rx.no_sentence.count(n))
			ev.push_back({ e + (uint64_t)d, 1, rx.sentence_utc ? rx.sentence_utc(n) : rx.u0 + n * kS, n });
	}
	for (double s : rx.spurious_s)
		ev.push_back({ rx.trueEdge(s), 0, 0, -1 });
	std::stable_sort(ev.begin(), ev.end(), [](const Event &a, const Event &b) { return a.t < b.t; });
	return ev;
}

// Feed the events in time order; one status per second, taken just before
// the next second's edge is due.
std::vector<Second> run(const Receiver &rx, bb_pps *pps)
{
	std::vector<Event> ev = events(rx);
	std::vector<Second> out;
	size_t i = 0;
	for (int n = 0; n < rx.seconds; n++) {
		const uint64_t check = rx.trueEdge(n + 0.9);
		for (; i < ev.size() && ev[i].t < check; i++) {
			int r = ev[i].kind == 0 ? bb_pps_add_edge(pps, ev[i].t)
						: bb_pps_add_utc(pps, ev[i].t, ev[i].utc);
			EXPECT_GE(r, 0) << "event " << i;
		}
		Second s;
		bb_pps_get_status(pps, check, &s.st);
		const int64_t utc = bb_pps_mono_to_utc_ns(pps, rx.trueEdge(n));
		s.err_ns = utc == BB_UTC_UNKNOWN ? NAN : (double)(utc - (rx.u0 + n * kS));
		out.push_back(s);
	}
	return out;
}

struct Figures {
	double rms_err_ns, max_err_ns, mean_jitter_ns;
};

Figures figures(const std::vector<Second> &s, int from, int to)
{
	double ss = 0, mx = 0, jit = 0;
	int n = 0;
	for (int i = from; i < to; i++) {
		ss += s[i].err_ns * s[i].err_ns;
		mx = std::max(mx, std::fabs(s[i].err_ns));
		jit += s[i].st.jitter_ns;
		n++;
	}
	return { std::sqrt(ss / n), mx, jit / n };
}

struct Pps {
	bb_pps *p = nullptr;
	Pps() { EXPECT_EQ(bb_pps_create(&p, nullptr), 0); }
	~Pps() { bb_pps_destroy(p); }
};

} // namespace

TEST(PpsDiscipline, ConvergesWithJitterAndOscillatorError)
{
	// GIVEN 1 us jitter and a 50 ppm fast monotonic clock for 120 s
	Receiver rx;
	Pps pps;
	auto s = run(rx, pps.p);
	// THEN it locks within a few seconds and stays locked
	int first_lock = -1;
	for (int n = 0; n < rx.seconds; n++)
		if (s[n].st.locked && first_lock < 0)
			first_lock = n;
	EXPECT_GE(first_lock, 3);
	EXPECT_LE(first_lock, 5);
	for (int n = first_lock; n < rx.seconds; n++)
		EXPECT_TRUE(s[n].st.locked) << n;
	// AND once the window is full the mapping is good to well under the jitter
	Figures f = figures(s, 40, rx.seconds);
	printf("[ figures  ] 1 us jitter, 50 ppm: offset error rms %.0f ns max %.0f ns, "
	       "jitter estimate mean %.0f ns, rate %.4f ppm, lock at %d s\n",
	       f.rms_err_ns, f.max_err_ns, f.mean_jitter_ns, s.back().st.freq_error_ppm, first_lock);
	EXPECT_LT(f.rms_err_ns, 600);
	EXPECT_LT(f.max_err_ns, 2000);
	// AND it reports the injected jitter and the oscillator error
	EXPECT_NEAR(f.mean_jitter_ns, 1000, 150);
	EXPECT_NEAR(s.back().st.jitter_ns, 1000, 350);
	EXPECT_NEAR(s.back().st.freq_error_ppm, 50.0, 0.1);
	EXPECT_EQ(s.back().st.pulses_used, 32u);
	EXPECT_EQ(s.back().st.outliers, 0u);
	EXPECT_EQ(s.back().st.missing, 0u);
	EXPECT_EQ(s.back().st.sentences_matched, (uint64_t)rx.seconds);
	// AND the sentence delays (what latency_ms should be) are measured
	EXPECT_GE(s.back().st.sentence_delay_min_ns, 50 * kMs - 5 * kUs);
	EXPECT_LE(s.back().st.sentence_delay_max_ns, 500 * kMs + 5 * kUs);
	EXPECT_NEAR((double)s.back().st.sentence_delay_mean_ns, 275.0 * kMs, 25.0 * kMs);
	// AND offset_ns is UTC - mono at the last pulse
	EXPECT_NEAR((double)(s.back().st.offset_ns + (int64_t)s.back().st.t_last_pulse_mono_ns -
			     rx.trueUtc(s.back().st.t_last_pulse_mono_ns)),
		    0.0, 2000.0);
}

TEST(PpsDiscipline, ReportsLargerJitterAndWidensItsGate)
{
	// GIVEN a noisy interrupt path: 10 us jitter
	Receiver rx;
	rx.jitter_ns = 10000;
	rx.seed = 5;
	Pps pps;
	auto s = run(rx, pps.p);
	Figures f = figures(s, 40, rx.seconds);
	printf("[ figures  ] 10 us jitter: offset error rms %.0f ns max %.0f ns, jitter estimate mean %.0f ns\n",
	       f.rms_err_ns, f.max_err_ns, f.mean_jitter_ns);
	EXPECT_NEAR(f.mean_jitter_ns, 10000, 1500);
	EXPECT_LT(f.rms_err_ns, 6000);
	EXPECT_EQ(s.back().st.outliers, 0u); // 6 sigma gate: no good pulse thrown away
	EXPECT_TRUE(s.back().st.locked);
}

TEST(PpsDiscipline, RejectsSpuriousOffSpacingAndMissingPulses)
{
	// GIVEN a glitch 0.3 s after second 40, pulse 50 late by 300 us, pulse 60 lost
	Receiver rx;
	rx.spurious_s = { 40.3 };
	rx.edge_shift = { { 50, 300 * kUs } };
	rx.no_edge = { 60 };
	Pps pps;
	auto s = run(rx, pps.p);
	// THEN the glitch and the late pulse are rejected, the lost one counted
	const bb_pps_status &st = s.back().st;
	EXPECT_EQ(st.outliers, 2u);
	EXPECT_EQ(st.missing, 2u); // seconds 50 (rejected) and 60 (lost) had no usable pulse
	EXPECT_EQ(st.losses, 0u);
	EXPECT_EQ(st.resets, 0u);
	EXPECT_EQ(st.sentences_unmatched, 2u);
	EXPECT_EQ(st.pulses_accepted, (uint64_t)rx.seconds - 2);
	// AND it stays locked throughout, with the mapping unharmed
	for (int n = 5; n < rx.seconds; n++)
		EXPECT_TRUE(s[n].st.locked) << n;
	Figures f = figures(s, 40, rx.seconds);
	EXPECT_LT(f.max_err_ns, 2000);
}

TEST(PpsDiscipline, SurvivesTenSecondLossThenRelocks)
{
	// GIVEN the PPS is gone for seconds 70-79 while the sentences go on
	Receiver rx;
	for (int n = 70; n < 80; n++)
		rx.no_edge.insert(n);
	Pps pps;
	auto s = run(rx, pps.p);
	EXPECT_TRUE(s[69].st.locked);
	EXPECT_TRUE(s[70].st.locked); // one missing pulse is tolerated
	// THEN it unlocks (holdover) once lost_timeout (2.5 s) has passed
	for (int n = 71; n < 80; n++) {
		EXPECT_FALSE(s[n].st.locked) << n;
		EXPECT_TRUE(s[n].st.holdover) << n;
	}
	// AND holdover extrapolates the rate: still within a few us after 10 s
	double worst_holdover = 0;
	for (int n = 70; n < 80; n++)
		worst_holdover = std::max(worst_holdover, std::fabs(s[n].err_ns));
	// AND it relocks after min_lock_points pulses
	int relock = -1;
	for (int n = 80; n < rx.seconds && relock < 0; n++)
		if (s[n].st.locked)
			relock = n;
	printf("[ figures  ] 10 s PPS loss: worst holdover error %.0f ns, relocked at second %d\n", worst_holdover,
	       relock);
	EXPECT_LT(worst_holdover, 5000);
	EXPECT_EQ(relock, 83);
	for (int n = relock; n < rx.seconds; n++)
		EXPECT_TRUE(s[n].st.locked) << n;
	EXPECT_EQ(s.back().st.losses, 1u);
	EXPECT_EQ(s.back().st.missing, 0u);
	EXPECT_EQ(s.back().st.resets, 0u);
	EXPECT_LT(figures(s, 85, rx.seconds).max_err_ns, 2000);
}

TEST(PpsDiscipline, SpuriousFirstPulseIsOutvotedByTheRealOnes)
{
	// GIVEN a glitch 0.4 s before the first real pulse
	Receiver rx;
	rx.spurious_s = { -0.4 };
	rx.m0 += 10 * kS;
	Pps pps;
	auto s = run(rx, pps.p);
	// THEN after reset_after consistent rejections it restarts on the real pulses
	EXPECT_EQ(s.back().st.resets, 1u);
	EXPECT_TRUE(s[8].st.locked);
	EXPECT_LT(figures(s, 40, rx.seconds).max_err_ns, 2000);
}

TEST(PpsDiscipline, FollowsWholeSecondUtcStepAfterThreeSentences)
{
	// GIVEN the receiver's UTC moves by +1 s from second 50 (leap-second count arrives)
	Receiver rx;
	rx.sentence_utc = [&](int n) { return rx.u0 + n * kS + (n >= 50 ? kS : 0); };
	Pps pps;
	auto s = run(rx, pps.p);
	// THEN the first two disagreeing sentences are only counted, the third relabels
	EXPECT_NEAR(s[50].err_ns, 0, 2000);
	EXPECT_NEAR(s[51].err_ns, 0, 2000);
	EXPECT_NEAR(s[52].err_ns, (double)kS, 2000);
	EXPECT_NEAR(s.back().err_ns, (double)kS, 2000);
	EXPECT_EQ(s.back().st.label_mismatches, 3u);
	EXPECT_EQ(s.back().st.relabels, 1u);
	EXPECT_TRUE(s.back().st.locked);
}

TEST(PpsDiscipline, NoSentencesNoUtcButRateKnown)
{
	Receiver rx;
	rx.seconds = 40;
	for (int n = 0; n < rx.seconds; n++)
		rx.no_sentence.insert(n);
	Pps pps;
	auto s = run(rx, pps.p);
	EXPECT_FALSE(s.back().st.anchored);
	EXPECT_FALSE(s.back().st.locked);
	EXPECT_TRUE(std::isnan(s.back().err_ns));
	EXPECT_NEAR(s.back().st.freq_error_ppm, 50.0, 0.2);
	uint64_t m;
	EXPECT_EQ(bb_pps_utc_to_mono_ns(pps.p, rx.u0, &m), -EAGAIN);
}

TEST(PpsDiscipline, SentenceBeforeItsEdgeIsKeptPending)
{
	// GIVEN the UART thread delivers the sentence before the PPS thread delivers the edge
	Pps pps;
	const uint64_t e = 1000 * kS;
	EXPECT_EQ(bb_pps_add_utc(pps.p, e + 200 * kMs, 1700000000LL * kS), BB_PPS_UTC_PENDING);
	EXPECT_EQ(bb_pps_mono_to_utc_ns(pps.p, e), BB_UTC_UNKNOWN);
	EXPECT_EQ(bb_pps_add_edge(pps.p, e), BB_PPS_EDGE_ACCEPTED);
	// THEN the edge picks it up
	EXPECT_EQ(bb_pps_mono_to_utc_ns(pps.p, e), 1700000000LL * kS);
	bb_pps_status st;
	bb_pps_get_status(pps.p, e, &st);
	EXPECT_EQ(st.sentences_matched, 1u);
	EXPECT_EQ(st.sentence_delay_mean_ns, 200 * kMs);
	// AND a sentence whose window has passed without an edge is unmatched
	EXPECT_EQ(bb_pps_add_edge(pps.p, e + kS), BB_PPS_EDGE_ACCEPTED);
	EXPECT_EQ(bb_pps_add_edge(pps.p, e + 3 * kS), BB_PPS_EDGE_ACCEPTED);
	EXPECT_EQ(bb_pps_add_utc(pps.p, e + 2 * kS + 300 * kMs, 1700000002LL * kS), BB_PPS_UTC_UNMATCHED);
	// AND a sentence disagreeing by a second is a mismatch
	EXPECT_EQ(bb_pps_add_utc(pps.p, e + 3 * kS + 100 * kMs, 1700000004LL * kS), BB_PPS_UTC_MISMATCH);
}

TEST(PpsDiscipline, MonoUtcRoundTrip)
{
	Receiver rx;
	rx.seconds = 60;
	Pps pps;
	run(rx, pps.p);
	for (uint64_t m : { rx.trueEdge(59), rx.trueEdge(10.5), rx.trueEdge(3600), rx.m0 - 3600 * kS }) {
		const int64_t u = bb_pps_mono_to_utc_ns(pps.p, m);
		uint64_t back = 0;
		ASSERT_EQ(bb_pps_utc_to_mono_ns(pps.p, u, &back), 0);
		EXPECT_LE(std::llabs((long long)(back - m)), 1) << m;
		// and against the truth: the rate from a 32 s window (about 0.02 ppm
		// 1-sigma at 1 us jitter) extrapolates an hour to ~70 us 1-sigma
		EXPECT_NEAR((double)(u - rx.trueUtc(m)), 0.0, 300.0 * kUs) << m;
	}
	uint64_t back;
	EXPECT_EQ(bb_pps_utc_to_mono_ns(pps.p, 0, &back), -ERANGE); // 1970: before boot
}

TEST(PpsDiscipline, CallerErrors)
{
	Pps pps;
	EXPECT_EQ(bb_pps_add_edge(pps.p, 10 * kS), BB_PPS_EDGE_ACCEPTED);
	EXPECT_EQ(bb_pps_add_edge(pps.p, 9 * kS), -EINVAL); // out of order
	EXPECT_EQ(bb_pps_add_edge(pps.p, 10 * kS + 1000), BB_PPS_EDGE_DUPLICATE);
	EXPECT_EQ(bb_pps_add_utc(pps.p, 10 * kS, 1700000000LL * kS + 500 * kMs), -EINVAL);
	bb_pps_config cfg;
	bb_pps_config_default(&cfg);
	cfg.sentence_max_delay_ns = 1500 * kMs; // would make labels ambiguous
	bb_pps *p = nullptr;
	EXPECT_EQ(bb_pps_create(&p, &cfg), -EINVAL);
	bb_pps_config_default(&cfg);
	cfg.window = 65;
	EXPECT_EQ(bb_pps_create(&p, &cfg), -EINVAL);
}
