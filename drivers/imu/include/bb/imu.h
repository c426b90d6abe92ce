/* SPDX-License-Identifier: MIT */
/*
 * bb/imu.h - the IMU driver: start-up, FIFO bursts, timestamps, recovery.
 *
 * The driver never reads a clock and never sleeps. The caller (service/app)
 * calls bb_imu_poll() with the current CLOCK_MONOTONIC time, typically on
 * the INT1 edge or a timer; every wait (reset settle, sensor start-up,
 * retry backoff) is a "not before" time the poll checks, and
 * bb_imu_next_poll_ns() says when calling again is useful.
 *
 * Thread-safety: one struct bb_imu per thread; no global state.
 */
#ifndef BB_IMU_H
#define BB_IMU_H

#include <bb/i2c_bus.h>
#include <bb/imu_chip.h>
#include <bb/imu_timestamper.h>
#include <bb/sample.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Health the service shows. */
enum bb_imu_state {
	BB_IMU_OK = 0,       /* running, data flowing */
	BB_IMU_RETRYING = 1, /* a transfer failed; retrying with backoff */
	BB_IMU_REINIT = 2,   /* (re)running the start-up sequence */
	BB_IMU_FAILED = 3,   /* failing for longer than fail_timeout_ns; still retrying slowly */
};

struct bb_imu_params {
	struct bb_imu_config cfg;
	uint16_t source;             /* bb_sample_hdr.source of the samples */
	uint32_t max_read_bytes;     /* per burst, <= BB_IMU_MAX_BURST_BYTES (default 2048) */
	int64_t latency_ns;          /* t_now_ns passed to poll minus the FIFO count latch (default 0) */
	uint64_t backoff_min_ns;     /* first retry delay (default 1 ms), doubling ... */
	uint64_t backoff_max_ns;     /* ... up to this (default 100 ms) */
	uint32_t reinit_after;       /* consecutive failures before re-running start-up (default 3) */
	uint64_t fail_timeout_ns;    /* failing this long -> BB_IMU_FAILED (default 2 s) */
	uint64_t failed_retry_ns;    /* retry period once FAILED (default 1 s) */
	uint64_t no_data_timeout_ns; /* FIFO empty this long while running -> reinit (default 500 ms) */
};

struct bb_imu_counters {
	uint64_t bursts;          /* FIFO burst reads */
	uint64_t samples;         /* samples returned */
	uint64_t samples_lost;    /* missing from timestamp gaps (overflow, flush, chip stop) */
	uint64_t samples_invalid; /* records the chip marked invalid */
	uint64_t samples_dropped; /* records discarded after a desync in their burst */
	uint64_t overflows;       /* FIFO full seen (INT_STATUS or count) */
	uint64_t desyncs;         /* bursts with bytes that were not records */
	uint64_t flushes;         /* FIFO flushes (overflow, desync, start) */
	uint64_t xfer_errors;     /* failed transfers, all causes */
	uint64_t nacks;           /* -ENXIO / -EREMOTEIO */
	uint64_t timeouts;        /* -ETIMEDOUT */
	uint64_t io_errors;       /* -EIO and others */
	uint64_t retries;         /* retries scheduled */
	uint64_t reinits;         /* start-up sequence re-run after failures */
	uint64_t failures;        /* entries into BB_IMU_FAILED */
	uint64_t no_data;         /* no-data timeouts */
	uint64_t time_steps;      /* timestamp corrections stepped instead of slewed */
};

/* The bytes of one FIFO burst read, exactly as read: what the service records. */
struct bb_imu_burst {
	uint64_t t_read_ns; /* the t_now_ns of the poll that read it (record as log_time) */
	size_t len;         /* 0: this poll read no burst */
	uint8_t bytes[BB_IMU_MAX_BURST_BYTES];
};

struct bb_imu;

/* Defaults: 200 Hz, +-4 g, +-500 dps, chip AAF, data-ready, no self-test. */
void bb_imu_params_default(struct bb_imu_params *p);

/*
 * Create a driver for chip at addr on bus. No bus access happens here;
 * the start-up sequence runs in the first polls. The bus must outlive the
 * driver. Returns 0, -EINVAL (bad parameters or a config the chip cannot
 * do) or -ENOMEM.
 */
int bb_imu_open(struct bb_imu **out, const struct bb_i2c_bus *bus, uint8_t addr, const struct bb_imu_chip *chip,
		const struct bb_imu_params *p);

void bb_imu_close(struct bb_imu *imu);

/*
 * Do whatever is due at t_now_ns (CLOCK_MONOTONIC): the next start-up step,
 * or one FIFO burst. Writes up to max samples to out (max should be at
 * least BB_IMU_MAX_BURST_SAMPLES; a smaller max shortens the burst) and,
 * if raw_out is not NULL, the bytes read (raw_out->len = 0 if none).
 * Returns the number of samples, or a negative errno for this call:
 *   -ENODEV     WHO_AM_I mismatch (bb_imu_get_last_error() names bus, address, value)
 *   -ENXIO, -EREMOTEIO, -EIO, -ETIMEDOUT  the transfer failed; retry scheduled
 * A negative return never needs action by the caller: the state machine
 * retries, re-initialises and reports through bb_imu_get_state().
 */
int bb_imu_poll(struct bb_imu *imu, uint64_t t_now_ns, struct bb_imu_sample *out, size_t max,
		struct bb_imu_burst *raw_out);

/* Data-ready edge time (CLOCK_MONOTONIC) seen since the last poll; 0 = none. */
void bb_imu_set_edge(struct bb_imu *imu, uint64_t t_edge_ns);

/* Earliest time at which a poll does anything but return 0. */
uint64_t bb_imu_next_poll_ns(const struct bb_imu *imu);

enum bb_imu_state bb_imu_get_state(const struct bb_imu *imu);
const char *bb_imu_state_name(enum bb_imu_state s);
const struct bb_imu_counters *bb_imu_get_counters(const struct bb_imu *imu);
/* The last error, with context ("/dev/i2c-1 addr 0x68: ..."); "" if none. */
const char *bb_imu_get_last_error(const struct bb_imu *imu);
/* Self-test result (done == 0 if it did not run). */
const struct bb_imu_self_test *bb_imu_get_self_test(const struct bb_imu *imu);
/* The timestamper in use (its clock rate estimate, stats). */
const struct bb_imu_timestamper *bb_imu_get_timestamper(const struct bb_imu *imu);

struct bb_imu_probe_result {
	const struct bb_imu_chip *chip; /* NULL if no known chip answered */
	int who_am_i;                   /* value read from the first chip's WHO_AM_I register; -1 if none */
	int err;                        /* 0, or the negative errno returned */
	char msg[160];                  /* human summary */
};

/*
 * For `bridgebox probe`: open i2c_dev_path, read the WHO_AM_I register of
 * every known chip at addr, close. Returns 0 when a known chip answered,
 * -ENOENT when the bus device does not exist, -ENODEV when something
 * answered with an unknown ID, or the bus error (-ENXIO: nothing at addr).
 */
int bb_imu_probe(const char *i2c_dev_path, uint8_t addr, struct bb_imu_probe_result *out);

/* The same on an open bus (used by bb_imu_probe and the tests). */
int bb_imu_probe_bus(const struct bb_i2c_bus *bus, uint8_t addr, struct bb_imu_probe_result *out);

#ifdef __cplusplus
}
#endif

#endif /* BB_IMU_H */
