/* SPDX-License-Identifier: MIT */
/*
 * bb/imu_timestamper.h - raw FIFO bursts to timestamped SI samples. Pure:
 * no I/O, no clock reads, no malloc; replay runs this same code on the
 * recorded bursts and gets the same samples bit for bit.
 *
 * Time: each FIFO record carries the chip's own timestamp (a wrapping tick
 * counter on the chip's oscillator). bb_imu_clock unwraps it and maps it
 * onto CLOCK_MONOTONIC with a line t = a + k * tick fitted under the
 * (last record tick, read time) points of past bursts: every record of a
 * burst was sampled before the burst's FIFO count was read, so the read
 * times bound the sample times from above and the lower envelope is the
 * estimate. Corrections are slewed (at most slew_ns per sample) so sample
 * spacing stays smooth. docs/IMU.md has the method and the measured bounds.
 */
#ifndef BB_IMU_TIMESTAMPER_H
#define BB_IMU_TIMESTAMPER_H

#include <bb/imu_chip.h>
#include <bb/sample.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BB_IMU_MAX_BURST_BYTES 2048   /* the ICM-42688-P FIFO; bursts are capped here */
#define BB_IMU_MAX_BURST_SAMPLES 256  /* records in one burst, any chip */
#define BB_IMU_CLOCK_POINTS 64        /* envelope history (windows) */

struct bb_imu_clock_params {
	uint32_t tick_ns;      /* nominal tick length */
	uint8_t tick_bits;     /* timestamp width (16 for the ICM-42688-P) */
	uint32_t period_ticks; /* nominal sample period in ticks */
	uint64_t window_ns;    /* one envelope point per window (default 2 s) */
	uint32_t max_ppm;      /* chip clock error beyond this is clamped (default 20000) */
	uint32_t slew_ns;      /* largest correction applied per sample (default 1000) */
	uint64_t step_ns;      /* corrections larger than this are stepped (default 1 ms) */
	uint64_t reset_ns;     /* a burst this far off the line restarts the fit (default 50 ms) */
};

struct bb_imu_clock_point {
	int64_t tick;  /* unwrapped tick of the burst's last record */
	double t_ns;   /* observed time, relative to base_ns */
};

struct bb_imu_clock {
	struct bb_imu_clock_params p;
	int have_tick, have_line, have_emit, have_cur;
	uint32_t last_raw;
	int64_t last_tick;
	int64_t base_ns;       /* origin of the relative times below */
	int64_t ref_tick;      /* line: t = ref_ns + k_ns * (tick - ref_tick) */
	double ref_ns, k_ns;
	int64_t emit_tick;     /* last emitted sample */
	double emit_ns;
	struct bb_imu_clock_point pts[BB_IMU_CLOCK_POINTS];
	unsigned npts, head;   /* ring of window minima, oldest at head */
	struct bb_imu_clock_point cur;
	double cur_start_ns;
	uint64_t steps;        /* corrections stepped, not slewed */
	uint64_t resets;       /* fits restarted */
};

/* Fill in the defaults for a chip tick and a sample period. */
void bb_imu_clock_params_default(struct bb_imu_clock_params *p, uint32_t tick_ns, uint8_t tick_bits,
				 uint32_t period_ticks);

void bb_imu_clock_init(struct bb_imu_clock *c, const struct bb_imu_clock_params *p);

/*
 * Map one burst: raw[n] are the records' timestamps in FIFO order,
 * t_obs_ns the CLOCK_MONOTONIC time by which the last record had been
 * sampled (read time minus known latency, or a data-ready edge).
 * Writes t_out[n] and lost[n] (records missing before record i, from
 * timestamp gaps). Returns n, or the number of leading records with sane
 * timestamps when record i is not after record i-1 (the rest is garbage).
 */
int bb_imu_clock_burst(struct bb_imu_clock *c, const uint32_t *raw, size_t n, int64_t t_obs_ns, uint64_t *t_out,
		       uint32_t *lost);

/*
 * Has the fit seen enough windows (about 3 * window_ns of data) to slew
 * instead of following the line? Before that, samples carry
 * BB_SAMPLE_TIME_EST and their spacing may jump.
 */
int bb_imu_clock_settled(const struct bb_imu_clock *c);

/* Chip clock rate estimate in ppm (positive: chip fast); 0 before a fit. */
double bb_imu_clock_ppm(const struct bb_imu_clock *c);

struct bb_imu_ts_stats {
	uint64_t bursts;
	uint64_t samples;          /* emitted */
	uint64_t samples_lost;     /* from timestamp gaps */
	uint64_t samples_invalid;  /* records the chip marked invalid */
	uint64_t samples_dropped;  /* after a desync in the same burst */
	uint64_t desyncs;          /* bursts with bytes that are not records */
};

struct bb_imu_timestamper {
	const struct bb_imu_chip *chip;
	struct bb_imu_config cfg;
	double accel_lsb_m_s2, gyro_lsb_rad_s;
	int64_t latency_ns;
	uint16_t source;
	uint16_t replay;           /* set BB_SAMPLE_REPLAY on output */
	uint32_t seq;
	int last_desync;           /* the last burst ended in bytes that are not records */
	struct bb_imu_clock clock;
	struct bb_imu_ts_stats stats;
};

/*
 * Set up for a chip and its configuration (ODR and ranges must be what the
 * chip was programmed with; replay takes them from the channel metadata).
 * latency_ns: read time minus the time the FIFO count was latched.
 * Returns 0 or -EINVAL.
 */
int bb_imu_timestamper_init(struct bb_imu_timestamper *ts, const struct bb_imu_chip *chip,
			    const struct bb_imu_config *cfg, int64_t latency_ns, uint16_t source);

/*
 * Convert one burst (bytes exactly as read from the FIFO) read at
 * t_read_ns (CLOCK_MONOTONIC, when the FIFO count was read) into samples.
 * t_edge_ns: 0, or the data-ready edge time of the burst's last record,
 * which is then used instead of the read time.
 * Returns the number of samples written (chip axes, SI units), or
 * -ENOSPC when max is smaller than the records in the burst (nothing is
 * consumed). ts->last_desync tells the caller to flush the FIFO.
 */
int bb_imu_timestamper_feed(struct bb_imu_timestamper *ts, const uint8_t *bytes, size_t len, uint64_t t_read_ns,
			    uint64_t t_edge_ns, struct bb_imu_sample *out, size_t max);

#ifdef __cplusplus
}
#endif

#endif /* BB_IMU_TIMESTAMPER_H */
