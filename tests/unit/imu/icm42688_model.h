/* SPDX-License-Identifier: MIT */
/*
 * A register-level model of the ICM-42688-P on I2C, for tests: register
 * banks, WHO_AM_I, soft reset (NACKs for 1 ms), the configuration
 * registers, a FIFO that fills at the programmed ODR on a chip clock with a
 * configurable error, from a motion profile (a function of time), with the
 * 2 KB stream-mode overflow, plus fault injection (NACKs, a stuck bus, a
 * wrong chip ID). It advances only when the test tells it the time.
 * Not a mock: the driver has to program it correctly to get samples.
 */
#ifndef BB_TEST_ICM42688_MODEL_H
#define BB_TEST_ICM42688_MODEL_H

#include <bb/i2c_bus.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Specific force (m/s^2) and rate (rad/s) in chip axes at CLOCK_MONOTONIC t_ns. */
typedef void (*icm_model_motion_fn)(void *ctx, uint64_t t_ns, double accel_m_s2[3], double gyro_rad_s[3]);

struct icm_model_truth {
	uint64_t t_ns;        /* monotonic time the sample was taken */
	uint16_t tick;        /* its FIFO timestamp */
	double accel_m_s2[3]; /* profile value (before quantisation) */
	double gyro_rad_s[3];
	int in_fifo;          /* 0: not written (FIFO off) or overwritten by overflow */
};

struct icm_model {
	uint8_t regs[5][256];
	uint64_t t_ns;
	double ppm;               /* chip clock error: positive runs fast */
	uint64_t chip_offset_ns;  /* chip clock at t = 0 */
	uint64_t reset_until_ns;  /* NACK everything until then */
	uint64_t next_sample_chip_ns;
	int sampling;
	uint8_t fifo[2048];
	size_t fifo_head, fifo_len;
	icm_model_motion_fn motion;
	void *motion_ctx;
	double temp_c;
	double st_scale;          /* self-test response relative to the factory value */
	/* fault injection */
	int nack_next;            /* NACK this many transfers */
	int nack_err;             /* -ENXIO (default) or -EREMOTEIO */
	int stuck;                /* every transfer -ETIMEDOUT */
	int who_am_i;             /* >= 0: report this instead of 0x47 */
	/* stats */
	uint64_t xfers, nacks_injected, reset_nacks, overflow_drops, resets, flushes;
	size_t ntruth_at_flush;   /* truth index of the first record after the last flush */
	struct icm_model_truth *truth;
	size_t ntruth, cap;
	/* index in truth of each FIFO record, in FIFO order */
	size_t fifo_idx[128];
};

void icm_model_init(struct icm_model *m, double ppm, icm_model_motion_fn motion, void *ctx);
void icm_model_free(struct icm_model *m);
/* Run the chip until t_ns (must not go backwards). */
void icm_model_advance(struct icm_model *m, uint64_t t_ns);
/* A bus whose transfers go to this model at address 0x68. */
void icm_model_bus(struct icm_model *m, struct bb_i2c_bus *bus);
/* Register value (bank b). */
uint8_t icm_model_reg(const struct icm_model *m, int b, uint8_t reg);

#ifdef __cplusplus
}
#endif

#endif /* BB_TEST_ICM42688_MODEL_H */
