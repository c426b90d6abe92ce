// SPDX-License-Identifier: MIT
/*
 * pps_discipline.c - map CLOCK_MONOTONIC to UTC from PPS edges.
 *
 * Pulses are numbered by whole seconds k on a "chain"; each accepted pulse
 * is a point (mono_i, k_i). A sentence labels one point with its UTC second,
 * which fixes utc_k0 = UTC of chain second 0; the labels of all other points
 * follow by counting seconds, so a pulse without its sentence (or the other
 * way round) costs nothing.
 *
 * The model is a least-squares line through the window of points,
 *     y(x) = a + b x,   x = mono - mono_ref,   y = (k - k_ref) 1e9 - x,
 * i.e. the offset of the chain time from the monotonic time relative to the
 * newest point (mono_ref, k_ref). Working relative to the newest point keeps
 * every double small (the full UTC offset, ~1.7e18 ns, would lose ns in a
 * double); the large parts stay in int64.
 *
 * A least-squares fit rather than a PI loop: with a few tens of points it
 * settles in one window, needs no gain tuning, gives the jitter (RMS of the
 * residuals) and the rate directly, and a rejected point simply is not added.
 */
#include <bb/pps.h>
#include <bb/sample.h> /* BB_UTC_UNKNOWN */
#include <bb/time.h>

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NS_PER_S_D 1e9
#define PENDING_MAX 4

struct point {
	uint64_t mono_ns;
	int64_t k;
};

struct pending {
	uint64_t rx_ns;
	int64_t utc_ns;
};

struct bb_pps {
	struct bb_pps_config cfg;

	/* accepted pulses, oldest first; ring */
	struct point pts[BB_PPS_WINDOW_MAX];
	unsigned int head, n;

	/* model, relative to the newest point */
	uint64_t ref_mono_ns;
	int64_t ref_k;
	double a_ns, b, rms_ns;

	uint32_t run;               /* accepted since the last loss or reset */
	uint64_t last_edge_ns;      /* newest edge seen, accepted or not */
	int have_edge;

	uint64_t cand_mono_ns;      /* newest rejected pulse */
	uint32_t cand_run;          /* rejected pulses 1 s apart among themselves */

	int anchored;
	int64_t utc_k0_ns;
	int64_t relabel_cand_ns;
	uint32_t relabel_run;

	struct pending pending[PENDING_MAX];
	unsigned int npending;

	int64_t delay_sum_ns;
	struct bb_pps_status st;    /* counters; the rest is filled on demand */
};

void bb_pps_config_default(struct bb_pps_config *cfg)
{
	cfg->window = 32;
	cfg->window_span_ns = 64 * BB_NS_PER_S;
	cfg->min_lock_points = 4;
	cfg->lost_timeout_ns = 2500 * BB_NS_PER_MS;
	cfg->acquire_tol_ns = BB_NS_PER_MS;
	cfg->gate_min_ns = 20 * 1000;
	cfg->gate_sigma = 6.0;
	cfg->holdover_ppm = 1.0;
	cfg->reset_after = 4;
	cfg->sentence_min_delay_ns = 0;
	cfg->sentence_max_delay_ns = 900 * BB_NS_PER_MS;
	cfg->relabel_after = 3;
}

static int config_ok(const struct bb_pps_config *c)
{
	return c->window >= 3 && c->window <= BB_PPS_WINDOW_MAX && c->min_lock_points >= 2 &&
	       c->min_lock_points <= c->window && c->lost_timeout_ns > BB_NS_PER_S &&
	       c->acquire_tol_ns > 0 && c->acquire_tol_ns < 100 * BB_NS_PER_MS && c->gate_sigma > 0 &&
	       c->holdover_ppm >= 0 && c->reset_after >= 2 &&
	       c->sentence_max_delay_ns > c->sentence_min_delay_ns && c->sentence_max_delay_ns < BB_NS_PER_S &&
	       c->relabel_after >= 1 && c->window_span_ns >= (uint64_t)c->window * BB_NS_PER_S / 2;
}

int bb_pps_create(struct bb_pps **out, const struct bb_pps_config *cfg)
{
	struct bb_pps *p;

	if (!out)
		return -EINVAL;
	p = calloc(1, sizeof(*p));
	if (!p)
		return -ENOMEM;
	if (cfg)
		p->cfg = *cfg;
	else
		bb_pps_config_default(&p->cfg);
	if (!config_ok(&p->cfg)) {
		free(p);
		return -EINVAL;
	}
	*out = p;
	return 0;
}

void bb_pps_destroy(struct bb_pps *pps)
{
	free(pps);
}

static void restart_chain(struct bb_pps *p)
{
	p->head = p->n = 0;
	p->a_ns = p->b = p->rms_ns = 0;
	p->run = 0;
	p->cand_run = 0;
	p->anchored = 0;
	p->relabel_run = 0;
}

void bb_pps_reset(struct bb_pps *pps)
{
	restart_chain(pps);
	pps->have_edge = 0;
	pps->npending = 0;
}

static const struct point *pt(const struct bb_pps *p, unsigned int i)
{
	return &p->pts[(p->head + i) % BB_PPS_WINDOW_MAX];
}

static void fit(struct bb_pps *p)
{
	const struct point *ref = pt(p, p->n - 1);
	double sx = 0, sy = 0, sxx = 0, sxy = 0, ssr = 0, xm, ym;

	p->ref_mono_ns = ref->mono_ns;
	p->ref_k = ref->k;
	if (p->n == 1) {
		/* One point fixes the offset only; keep the last rate (0 after a reset). */
		p->a_ns = 0;
		p->rms_ns = 0;
		return;
	}
	for (unsigned int i = 0; i < p->n; i++) {
		double x = (double)(int64_t)(pt(p, i)->mono_ns - ref->mono_ns);
		double y = (double)((pt(p, i)->k - ref->k) * BB_NS_PER_S) - x;

		sx += x;
		sy += y;
	}
	xm = sx / p->n;
	ym = sy / p->n;
	for (unsigned int i = 0; i < p->n; i++) {
		double x = (double)(int64_t)(pt(p, i)->mono_ns - ref->mono_ns) - xm;
		double y = (double)((pt(p, i)->k - ref->k) * BB_NS_PER_S) - (x + xm) - ym;

		sxx += x * x;
		sxy += x * y;
	}
	p->b = sxy / sxx;
	p->a_ns = ym - p->b * xm;
	for (unsigned int i = 0; i < p->n; i++) {
		double x = (double)(int64_t)(pt(p, i)->mono_ns - ref->mono_ns);
		double y = (double)((pt(p, i)->k - ref->k) * BB_NS_PER_S) - x;
		double r = y - (p->a_ns + p->b * x);

		ssr += r * r;
	}
	/* n - 2 degrees of freedom: the line takes two. */
	p->rms_ns = p->n > 2 ? sqrt(ssr / (p->n - 2)) : 0;
}

static void push_point(struct bb_pps *p, uint64_t mono_ns, int64_t k)
{
	if (p->n == p->cfg.window) {
		p->head = (p->head + 1) % BB_PPS_WINDOW_MAX;
		p->n--;
	}
	p->pts[(p->head + p->n) % BB_PPS_WINDOW_MAX] = (struct point){ mono_ns, k };
	p->n++;
	while (p->n > 2 && mono_ns - pt(p, 0)->mono_ns > p->cfg.window_span_ns) {
		p->head = (p->head + 1) % BB_PPS_WINDOW_MAX;
		p->n--;
	}
	fit(p);
}

/* Whole seconds between two pulses if their spacing fits the acquisition tolerance, else 0. */
static int64_t whole_seconds(const struct bb_pps *p, uint64_t from_ns, uint64_t to_ns)
{
	int64_t d = (int64_t)(to_ns - from_ns);
	int64_t s = (d + BB_NS_PER_S / 2) / BB_NS_PER_S;

	if (s < 1 || llabs(d - s * BB_NS_PER_S) > (int64_t)p->cfg.acquire_tol_ns * s)
		return 0;
	return s;
}

static int associate(struct bb_pps *p, uint64_t rx_ns, int64_t utc_ns);

static void retry_pending(struct bb_pps *p)
{
	unsigned int keep = 0;

	for (unsigned int i = 0; i < p->npending; i++) {
		struct pending s = p->pending[i];

		if (associate(p, s.rx_ns, s.utc_ns) == BB_PPS_UTC_PENDING)
			p->pending[keep++] = s;
	}
	p->npending = keep;
}

static int reject(struct bb_pps *p, uint64_t t_ns, int result)
{
	p->st.outliers++;
	if (p->cand_run && whole_seconds(p, p->cand_mono_ns, t_ns))
		p->cand_run++;
	else
		p->cand_run = 1;
	p->cand_mono_ns = t_ns;
	if (p->cand_run < p->cfg.reset_after)
		return result;
	/* Several pulses agree among themselves but not with the model: the pulse moved. */
	p->st.resets++;
	restart_chain(p);
	push_point(p, t_ns, 0);
	p->run = 1;
	return BB_PPS_EDGE_RESET;
}

int bb_pps_add_edge(struct bb_pps *p, uint64_t t_ns)
{
	const struct bb_pps_config *c = &p->cfg;
	double x, y_pred, gate, resid;
	uint64_t since_ns;
	int64_t dk;
	int ret;

	if (p->have_edge && t_ns < p->last_edge_ns)
		return -EINVAL;
	p->have_edge = 1;
	p->last_edge_ns = t_ns;

	if (p->n == 0) {
		push_point(p, t_ns, 0);
		p->run = 1;
		p->st.pulses_accepted++;
		retry_pending(p);
		return BB_PPS_EDGE_ACCEPTED;
	}

	x = (double)(int64_t)(t_ns - p->ref_mono_ns);
	y_pred = p->a_ns + p->b * x;
	dk = llround((x + y_pred) / NS_PER_S_D);
	resid = ((double)(dk * BB_NS_PER_S) - x) - y_pred;
	since_ns = t_ns - p->ref_mono_ns;

	if (dk <= 0) {
		ret = reject(p, t_ns, BB_PPS_EDGE_DUPLICATE);
		retry_pending(p);
		return ret;
	}
	if (p->n >= c->min_lock_points) {
		gate = fmax(c->gate_sigma * p->rms_ns, (double)c->gate_min_ns) +
		       c->holdover_ppm * 1e-6 * (double)since_ns;
	} else {
		/* Acquiring: the rate is not known yet, allow a cheap crystal's error. */
		gate = (double)c->acquire_tol_ns * (double)dk;
	}
	if (fabs(resid) > gate) {
		ret = reject(p, t_ns, BB_PPS_EDGE_OUTLIER);
		retry_pending(p);
		return ret;
	}

	if (since_ns >= c->lost_timeout_ns) {
		p->st.losses++;
		p->run = 1;
	} else {
		p->st.missing += (uint64_t)(dk - 1);
		p->run++;
	}
	p->cand_run = 0;
	p->st.pulses_accepted++;
	push_point(p, t_ns, p->ref_k + dk);
	retry_pending(p);
	return BB_PPS_EDGE_ACCEPTED;
}

static int apply_label(struct bb_pps *p, int64_t k, int64_t utc_ns, int64_t delay_ns)
{
	int64_t implied = utc_ns - k * BB_NS_PER_S;
	uint64_t m = ++p->st.sentences_matched;

	if (m == 1 || delay_ns < p->st.sentence_delay_min_ns)
		p->st.sentence_delay_min_ns = delay_ns;
	if (m == 1 || delay_ns > p->st.sentence_delay_max_ns)
		p->st.sentence_delay_max_ns = delay_ns;
	p->delay_sum_ns += delay_ns;
	p->st.sentence_delay_mean_ns = p->delay_sum_ns / (int64_t)m;

	if (!p->anchored) {
		p->anchored = 1;
		p->utc_k0_ns = implied;
		return BB_PPS_UTC_MATCHED;
	}
	if (implied == p->utc_k0_ns) {
		p->relabel_run = 0;
		return BB_PPS_UTC_MATCHED;
	}
	/*
	 * A receiver may report UTC off by whole seconds until it has the
	 * leap-second count; follow it only when it insists.
	 */
	p->st.label_mismatches++;
	if (p->relabel_run && implied == p->relabel_cand_ns) {
		p->relabel_run++;
	} else {
		p->relabel_cand_ns = implied;
		p->relabel_run = 1;
	}
	if (p->relabel_run >= p->cfg.relabel_after) {
		p->utc_k0_ns = implied;
		p->st.relabels++;
		p->relabel_run = 0;
	}
	return BB_PPS_UTC_MISMATCH;
}

/*
 * The pulse of a sentence lies in [rx - max_delay, rx - min_delay]. Edges
 * come in time order, so once an edge later than that window has been seen
 * the answer is final.
 */
static int associate(struct bb_pps *p, uint64_t rx_ns, int64_t utc_ns)
{
	uint64_t lo = rx_ns > p->cfg.sentence_max_delay_ns ? rx_ns - p->cfg.sentence_max_delay_ns : 0;
	uint64_t hi = rx_ns >= p->cfg.sentence_min_delay_ns ? rx_ns - p->cfg.sentence_min_delay_ns : 0;

	for (unsigned int i = p->n; i-- > 0;) {
		const struct point *q = pt(p, i);

		if (q->mono_ns >= lo && q->mono_ns <= hi)
			return apply_label(p, q->k, utc_ns, (int64_t)(rx_ns - q->mono_ns));
	}
	if (p->have_edge && p->last_edge_ns > hi) {
		p->st.sentences_unmatched++;
		return BB_PPS_UTC_UNMATCHED;
	}
	return BB_PPS_UTC_PENDING;
}

int bb_pps_add_utc(struct bb_pps *p, uint64_t rx_ns, int64_t utc_second_ns)
{
	int ret;

	if (utc_second_ns % BB_NS_PER_S)
		return -EINVAL;
	ret = associate(p, rx_ns, utc_second_ns);
	if (ret != BB_PPS_UTC_PENDING)
		return ret;
	if (p->npending == PENDING_MAX) {
		/* Oldest first out; it had its chance. */
		memmove(p->pending, p->pending + 1, (PENDING_MAX - 1) * sizeof(p->pending[0]));
		p->npending--;
		p->st.sentences_unmatched++;
	}
	p->pending[p->npending++] = (struct pending){ rx_ns, utc_second_ns };
	return BB_PPS_UTC_PENDING;
}

/* Chain time minus mono_ref at @t_mono_ns: x + a + b x. */
static int64_t model_ns(const struct bb_pps *p, uint64_t t_mono_ns)
{
	int64_t x = (int64_t)(t_mono_ns - p->ref_mono_ns);

	return x + llround(p->a_ns + p->b * (double)x);
}

int64_t bb_pps_mono_to_utc_ns(const struct bb_pps *p, uint64_t t_mono_ns)
{
	if (!p->anchored || !p->n)
		return BB_UTC_UNKNOWN;
	return p->utc_k0_ns + p->ref_k * BB_NS_PER_S + model_ns(p, t_mono_ns);
}

int bb_pps_utc_to_mono_ns(const struct bb_pps *p, int64_t t_utc_ns, uint64_t *t_mono_ns)
{
	int64_t d, x;

	if (!p->anchored || !p->n)
		return -EAGAIN;
	d = t_utc_ns - p->utc_k0_ns - p->ref_k * BB_NS_PER_S;
	x = llround(((double)d - p->a_ns) / (1.0 + p->b));
	if (x < 0 && (uint64_t)(-x) > p->ref_mono_ns)
		return -ERANGE;
	*t_mono_ns = (uint64_t)((int64_t)p->ref_mono_ns + x);
	return 0;
}

void bb_pps_get_status(const struct bb_pps *p, uint64_t t_now_ns, struct bb_pps_status *out)
{
	const struct bb_pps_config *c = &p->cfg;
	uint64_t age_ns = 0;

	*out = p->st;
	out->pulses_used = p->n;
	out->jitter_ns = p->rms_ns;
	/* d(mono)/d(UTC) - 1 = -b / (1 + b) */
	out->freq_error_ppm = p->n >= 2 ? -p->b / (1.0 + p->b) * 1e6 : 0.0;
	out->anchored = p->anchored && p->n;
	out->t_last_pulse_mono_ns = p->n ? p->ref_mono_ns : 0;
	if (p->n && t_now_ns > p->ref_mono_ns)
		age_ns = t_now_ns - p->ref_mono_ns;
	out->offset_ns = out->anchored ? bb_pps_mono_to_utc_ns(p, p->ref_mono_ns) - (int64_t)p->ref_mono_ns : 0;
	out->holdover = out->anchored && age_ns > c->lost_timeout_ns;
	out->locked = out->anchored && !out->holdover && p->run >= c->min_lock_points &&
		      p->n >= c->min_lock_points;
}
