/* SPDX-License-Identifier: MIT */
/*
 * bb/pps.h - PPS discipline: CLOCK_MONOTONIC to UTC from GNSS pulses.
 *
 * Pure: no I/O, no clock reads. Fed with
 *   - PPS edge times, CLOCK_MONOTONIC ns, in time order (bb_gpio_edge_reader);
 *   - (t_sentence_rx_mono_ns, utc_second_ns) pairs: the receive time of a
 *     ZDA/RMC sentence and the whole UTC second it reports. The sentence
 *     for second N arrives after the edge of second N, within
 *     [sentence_min_delay_ns, sentence_max_delay_ns] (typically 50-500 ms).
 *
 * It numbers the pulses by whole seconds, labels them with UTC from the
 * sentences, and fits UTC - mono = offset + rate * (mono - t_ref) by least
 * squares over a window of accepted pulses; pulses far from the prediction
 * are rejected. See docs/GPIO.md for the algorithm and measured figures.
 *
 * Without PPS (no line, or not locked) the service uses the sentence
 * receive time minus the configured latency instead (BB_SAMPLE_TIME_EST);
 * the sentence delays measured here are what that latency should be set to.
 *
 * Thread safety: none; one owner.
 */
#ifndef BB_PPS_H
#define BB_PPS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BB_PPS_WINDOW_MAX 64

struct bb_pps_config {
	uint32_t window;                /* pulses in the fit, 3..BB_PPS_WINDOW_MAX; 32 */
	uint64_t window_span_ns;        /* and none older than this before the newest; 64 s */
	uint32_t min_lock_points;       /* consecutive accepted pulses before locking; 4 */
	uint64_t lost_timeout_ns;       /* no accepted pulse for longer: unlocked (holdover); 2.5 s */
	uint64_t acquire_tol_ns;        /* spacing tolerance per second while acquiring; 1 ms */
	uint32_t gate_min_ns;           /* smallest outlier gate once locked; 20 us */
	double gate_sigma;              /* gate in units of the jitter estimate; 6 */
	double holdover_ppm;            /* gate growth per second since the last accepted pulse; 1 ppm */
	uint32_t reset_after;           /* rejected pulses, 1 s apart among themselves, before reacquiring; 4 */
	uint64_t sentence_min_delay_ns; /* sentence for second N: rx - edge N >= this; 0 */
	uint64_t sentence_max_delay_ns; /* ... and <= this (< 1 s); 900 ms */
	uint32_t relabel_after;         /* sentences agreeing on a new UTC label before relabelling; 3 */
};

/* Fill @cfg with the defaults above. */
void bb_pps_config_default(struct bb_pps_config *cfg);

/* bb_pps_add_edge() results, >= 0 */
enum bb_pps_edge_result {
	BB_PPS_EDGE_ACCEPTED = 0,
	BB_PPS_EDGE_OUTLIER = 1,    /* too far from a whole second of the model: rejected */
	BB_PPS_EDGE_DUPLICATE = 2,  /* a second pulse within the same second: rejected */
	BB_PPS_EDGE_RESET = 3,      /* the model no longer fits: reacquiring from this pulse */
};

/* bb_pps_add_utc() results, >= 0 */
enum bb_pps_utc_result {
	BB_PPS_UTC_MATCHED = 0,     /* labels its pulse, agrees with the model */
	BB_PPS_UTC_PENDING = 1,     /* its pulse may still come; kept and retried */
	BB_PPS_UTC_UNMATCHED = 2,   /* no accepted pulse in its window (a missing pulse) */
	BB_PPS_UTC_MISMATCH = 3,    /* disagrees with the current labels (counted; see relabel_after) */
};

struct bb_pps_status {
	uint8_t locked;             /* mapping good to the jitter figure */
	uint8_t anchored;           /* UTC labels known: bb_pps_mono_to_utc_ns() answers */
	uint8_t holdover;           /* anchored, but no accepted pulse for lost_timeout_ns */
	int64_t offset_ns;          /* UTC - mono at the newest accepted pulse (from the fit) */
	double freq_error_ppm;      /* rate of CLOCK_MONOTONIC against UTC; + runs fast */
	double jitter_ns;           /* RMS of the fit residuals over the window */
	uint32_t pulses_used;       /* pulses in the fit */
	uint64_t t_last_pulse_mono_ns;  /* newest accepted pulse, 0 if none */
	uint64_t pulses_accepted;
	uint64_t outliers;          /* rejected pulses: spurious, duplicate, off the 1 s spacing */
	uint64_t missing;           /* seconds without an accepted pulse, in gaps < lost_timeout_ns */
	uint64_t losses;            /* gaps >= lost_timeout_ns */
	uint64_t resets;            /* reacquisitions */
	uint64_t sentences_matched;
	uint64_t sentences_unmatched;
	uint64_t label_mismatches;
	uint64_t relabels;          /* UTC labels moved by whole seconds (e.g. a leap-second update) */
	int64_t sentence_delay_min_ns;  /* rx - pulse over matched sentences; 0 if none */
	int64_t sentence_delay_max_ns;
	int64_t sentence_delay_mean_ns;
};

struct bb_pps;

/**
 * bb_pps_create() - a discipline in the unlocked state.
 * @cfg: NULL for the defaults.
 * Return: 0, -EINVAL (a config field out of range) or -ENOMEM.
 */
int bb_pps_create(struct bb_pps **out, const struct bb_pps_config *cfg);

void bb_pps_destroy(struct bb_pps *pps);

/* Forget everything but the config and the counters. */
void bb_pps_reset(struct bb_pps *pps);

/**
 * bb_pps_add_edge() - a PPS edge at @t_edge_mono_ns (CLOCK_MONOTONIC).
 * Return: enum bb_pps_edge_result, or -EINVAL if older than the previous edge.
 */
int bb_pps_add_edge(struct bb_pps *pps, uint64_t t_edge_mono_ns);

/**
 * bb_pps_add_utc() - a time sentence received at @t_sentence_rx_mono_ns
 * reporting UTC second @utc_second_ns (ns since 1970, a whole second).
 * Return: enum bb_pps_utc_result, or -EINVAL (not a whole second).
 */
int bb_pps_add_utc(struct bb_pps *pps, uint64_t t_sentence_rx_mono_ns, int64_t utc_second_ns);

/* State at @t_now_ns (CLOCK_MONOTONIC; only used for the lost-pulse timeout). */
void bb_pps_get_status(const struct bb_pps *pps, uint64_t t_now_ns, struct bb_pps_status *out);

/**
 * bb_pps_mono_to_utc_ns() - UTC (ns since 1970) at @t_mono_ns by the model.
 * Return: the UTC, or BB_UTC_UNKNOWN (INT64_MIN) until anchored. In holdover
 * the model is extrapolated; check the status.
 */
int64_t bb_pps_mono_to_utc_ns(const struct bb_pps *pps, uint64_t t_mono_ns);

/**
 * bb_pps_utc_to_mono_ns() - the inverse.
 * Return: 0, -EAGAIN (not anchored) or -ERANGE (before the monotonic epoch).
 */
int bb_pps_utc_to_mono_ns(const struct bb_pps *pps, int64_t t_utc_ns, uint64_t *t_mono_ns);

#ifdef __cplusplus
}
#endif

#endif /* BB_PPS_H */
