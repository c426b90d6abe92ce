// SPDX-License-Identifier: MIT
// Chip timestamp -> CLOCK_MONOTONIC, pure (no clock reads): see
// bb/imu_timestamper.h for the contract and docs/IMU.md for the method.
//
// Every record in a burst was sampled before the FIFO count was read, so
// each burst gives a point (tick of its last record, read time) lying on or
// above the true line t(tick). Read times late by a variable amount (the
// phase of the read against the sample clock, scheduling) only move points
// up, so the line is fitted under them: one minimum per window, the lower
// convex hull of those minima, and of the hull the edge over the mean tick
// (the line below all points closest to them on average). Emitted times
// follow the fitted line but move at most slew_ns per sample, so a new fit
// never makes a jump in the sample spacing.
#include <bb/imu_timestamper.h>

#include <errno.h>
#include <math.h>
#include <string.h>

/* Windows that set the offset (the slope uses all of them). */
#define BB_IMU_CLOCK_RECENT 5

void bb_imu_clock_params_default(struct bb_imu_clock_params *p, uint32_t tick_ns, uint8_t tick_bits,
				 uint32_t period_ticks)
{
	memset(p, 0, sizeof(*p));
	p->tick_ns = tick_ns;
	p->tick_bits = tick_bits;
	p->period_ticks = period_ticks;
	p->window_ns = 2000000000ull;
	p->max_ppm = 20000;
	p->slew_ns = 1000;
	p->step_ns = 1000000ull;
	p->reset_ns = 50000000ull;
}

void bb_imu_clock_init(struct bb_imu_clock *c, const struct bb_imu_clock_params *p)
{
	memset(c, 0, sizeof(*c));
	c->p = *p;
	c->k_ns = p->tick_ns;
}

double bb_imu_clock_ppm(const struct bb_imu_clock *c)
{
	if (!c->have_line || c->k_ns <= 0)
		return 0;
	return ((double)c->p.tick_ns / c->k_ns - 1.0) * 1e6;
}

int bb_imu_clock_settled(const struct bb_imu_clock *c)
{
	/* Three windows: the first slope fit (see fit()). */
	return c->have_line && c->npts >= 2;
}

static uint64_t tick_mask(const struct bb_imu_clock *c)
{
	return c->p.tick_bits >= 32 ? 0xffffffffull : (1ull << c->p.tick_bits) - 1;
}

/* The unwrapped value of raw closest to target. */
static int64_t unwrap_near(const struct bb_imu_clock *c, uint32_t raw, int64_t target)
{
	const uint64_t mask = tick_mask(c), span = mask + 1;
	int64_t d = (int64_t)(((uint64_t)raw - (uint64_t)target) & mask);

	if ((uint64_t)d >= span / 2)
		d -= (int64_t)span;
	return target + d;
}

static double line_at(const struct bb_imu_clock *c, int64_t tick)
{
	return c->ref_ns + c->k_ns * (double)(tick - c->ref_tick);
}

static void restart(struct bb_imu_clock *c)
{
	c->have_line = c->have_emit = c->have_cur = 0;
	c->npts = c->head = 0;
	c->k_ns = c->p.tick_ns;
	c->resets++;
}

static const struct bb_imu_clock_point *point(const struct bb_imu_clock *c, unsigned i)
{
	return &c->pts[(c->head + i) % BB_IMU_CLOCK_POINTS];
}

static void push_point(struct bb_imu_clock *c, const struct bb_imu_clock_point *pt)
{
	if (c->npts == BB_IMU_CLOCK_POINTS) {
		c->pts[c->head] = *pt;
		c->head = (c->head + 1) % BB_IMU_CLOCK_POINTS;
	} else {
		c->pts[(c->head + c->npts) % BB_IMU_CLOCK_POINTS] = *pt;
		c->npts++;
	}
}

/* z-component of (b - a) x (p - a): > 0 when p is left of a->b. */
static double cross(const struct bb_imu_clock_point *a, const struct bb_imu_clock_point *b,
		    const struct bb_imu_clock_point *p)
{
	const double bx = (double)(b->tick - a->tick), by = b->t_ns - a->t_ns;
	const double px = (double)(p->tick - a->tick), py = p->t_ns - a->t_ns;

	return bx * py - by * px;
}

/* Fit the line under the window minima plus the current window's minimum. */
static void fit(struct bb_imu_clock *c)
{
	struct bb_imu_clock_point pts[BB_IMU_CLOCK_POINTS + 1];
	struct bb_imu_clock_point hull[BB_IMU_CLOCK_POINTS + 1];
	unsigned n = 0, h = 0;
	double mean = 0, k = c->k_ns;
	const double k0 = c->p.tick_ns, lim = c->p.max_ppm * 1e-6;
	int have_edge = 0;

	for (unsigned i = 0; i < c->npts; i++)
		pts[n++] = *point(c, i);
	if (c->have_cur)
		pts[n++] = c->cur;
	/* Lower hull (Andrew's monotone chain; points are in tick order). */
	for (unsigned i = 0; i < n; i++) {
		while (h >= 2 && cross(&hull[h - 2], &hull[h - 1], &pts[i]) <= 0)
			h--;
		hull[h++] = pts[i];
		mean += (double)(pts[i].tick - pts[0].tick);
	}
	mean = n ? mean / n + (double)pts[0].tick : 0;
	/* Three windows at least before the slope is trusted over the nominal rate. */
	if (n >= 3 && h >= 2) {
		unsigned j = 0;

		while (j + 2 < h && (double)hull[j + 1].tick < mean)
			j++;
		if (hull[j + 1].tick > hull[j].tick) {
			k = (hull[j + 1].t_ns - hull[j].t_ns) / (double)(hull[j + 1].tick - hull[j].tick);
			have_edge = 1;
		}
	}
	/* k is ns per tick: a fast chip has shorter ticks. */
	if (k > k0 * (1 + lim) || k < k0 * (1 - lim) || !have_edge)
		k = have_edge ? fmin(fmax(k, k0 * (1 - lim)), k0 * (1 + lim)) : c->k_ns;
	c->k_ns = k;
	/*
	 * Offset: the line through the lowest of the recent points for this
	 * slope. Recent, not all: a slope error of a few ppm over the whole
	 * history would otherwise move today's times by tens of us.
	 */
	c->ref_tick = pts[n - 1].tick;
	c->ref_ns = pts[n - 1].t_ns;
	for (unsigned i = n > BB_IMU_CLOCK_RECENT ? n - BB_IMU_CLOCK_RECENT : 0; i < n; i++) {
		const double t = pts[i].t_ns + k * (double)(c->ref_tick - pts[i].tick);

		if (t < c->ref_ns)
			c->ref_ns = t;
	}
	c->have_line = 1;
}

/* Window bookkeeping: keep the burst with the lowest point per window. */
static void observe(struct bb_imu_clock *c, int64_t tick, double t_ns)
{
	const struct bb_imu_clock_point pt = {tick, t_ns};

	if (c->have_cur && t_ns - c->cur_start_ns >= (double)c->p.window_ns) {
		push_point(c, &c->cur);
		c->have_cur = 0;
	}
	if (!c->have_cur) {
		c->cur = pt;
		c->cur_start_ns = t_ns;
		c->have_cur = 1;
		return;
	}
	/* Lower relative to the current slope (nominal before a fit). */
	if (t_ns - c->k_ns * (double)(tick - c->cur.tick) < c->cur.t_ns)
		c->cur = pt;
}

int bb_imu_clock_burst(struct bb_imu_clock *c, const uint32_t *raw, size_t n, int64_t t_obs_ns, uint64_t *t_out,
		       uint32_t *lost)
{
	int64_t ticks[BB_IMU_MAX_BURST_SAMPLES];
	const uint64_t mask = tick_mask(c);
	const double P = c->p.period_ticks;
	size_t good = n;
	double t_obs;
	int continuous = 0;

	if (n == 0)
		return 0;
	if (n > BB_IMU_MAX_BURST_SAMPLES || !c->p.period_ticks)
		return -EINVAL;
	if (!c->have_tick && !c->have_line)
		c->base_ns = t_obs_ns;
	t_obs = (double)(t_obs_ns - c->base_ns);

	/* Offsets within the burst: consecutive records are one period apart. */
	ticks[0] = 0;
	lost[0] = 0;
	for (size_t i = 1; i < n; i++) {
		const int64_t d = (int64_t)(((uint64_t)raw[i] - raw[i - 1]) & mask);

		if (d < P / 2) { /* not after the previous record: garbage from here */
			good = i;
			break;
		}
		ticks[i] = ticks[i - 1] + d;
		lost[i] = d > 1.5 * P ? (uint32_t)llround(d / P) - 1 : 0;
	}
	n = good;

	/* Place the burst: by continuity, else by the line and the read time. */
	if (c->have_tick) {
		const int64_t d = (int64_t)(((uint64_t)raw[0] - c->last_raw) & mask);

		continuous = d >= 0.75 * P && d <= 1.25 * P;
		if (continuous) {
			for (size_t i = n; i-- > 0;)
				ticks[i] += c->last_tick + d;
		}
	}
	if (!continuous) {
		int64_t last;

		if (c->have_line) {
			/* The last record is less than one period before the read. */
			const double pred = (double)c->ref_tick + (t_obs - c->ref_ns) / c->k_ns - P / 2;

			last = unwrap_near(c, raw[n - 1], (int64_t)llround(pred));
		} else {
			last = (int64_t)raw[n - 1];
		}
		last -= ticks[n - 1];
		for (size_t i = 0; i < n; i++)
			ticks[i] += last;
		if (c->have_tick) {
			const double gap = (double)(ticks[0] - c->last_tick) / P;

			lost[0] = gap > 1.5 ? (uint32_t)llround(gap) - 1 : 0;
			if (gap < 0.5) /* the line no longer fits the chip: start over */
				restart(c);
		}
	}
	/* A line far off this burst (time jump, chip clock restart): start over. */
	if (c->have_line && fabs(t_obs - line_at(c, ticks[n - 1])) > (double)c->p.reset_ns)
		restart(c);

	observe(c, ticks[n - 1], t_obs);
	fit(c);

	for (size_t i = 0; i < n; i++) {
		const double t_line = line_at(c, ticks[i]);
		double t = t_line;

		if (c->have_emit && bb_imu_clock_settled(c)) {
			/* Where continuing the previous spacing would put it, ... */
			const double t_cont = c->emit_ns + c->k_ns * (double)(ticks[i] - c->emit_tick);
			double corr = t_cont - t_line;

			/* ... moved towards the line by at most slew_ns. */
			if (fabs(corr) > (double)c->p.step_ns) {
				corr = 0;
				c->steps++;
			} else if (corr > c->p.slew_ns) {
				corr -= c->p.slew_ns;
			} else if (corr < -(double)c->p.slew_ns) {
				corr += c->p.slew_ns;
			} else {
				corr = 0;
			}
			t = t_line + corr;
		}
		/* Before the fit settles the line moves freely: follow it, stay monotonic. */
		if (c->have_emit && t <= c->emit_ns)
			t = c->emit_ns + 1;
		c->emit_ns = t;
		c->emit_tick = ticks[i];
		c->have_emit = 1;
		t_out[i] = (uint64_t)(c->base_ns + (int64_t)llround(t));
	}
	c->last_raw = raw[n - 1];
	c->last_tick = ticks[n - 1];
	c->have_tick = 1;
	return (int)n;
}
