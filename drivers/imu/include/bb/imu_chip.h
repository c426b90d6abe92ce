/* SPDX-License-Identifier: MIT */
/*
 * bb/imu_chip.h - what a chip file provides to the IMU driver.
 *
 * One small ops table per chip (icm42688.c; a second chip is one more file
 * of the same shape). The I/O ops talk to the chip through struct
 * bb_imu_dev; decode() and the scale functions are pure, so replay runs
 * exactly the conversion the live driver ran.
 */
#ifndef BB_IMU_CHIP_H
#define BB_IMU_CHIP_H

#include <bb/i2c_bus.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What the service asks of the chip. */
struct bb_imu_config {
	int odr_hz;            /* output data rate: 100, 200, 500 or 1000 */
	int accel_range_g;     /* full scale: 2, 4, 8 or 16 */
	int gyro_range_dps;    /* full scale: 125, 250, 500, 1000 or 2000 */
	int aaf_hz;            /* anti-alias filter 3 dB bandwidth; 0 = chip default */
	int watermark_samples; /* INT1 on FIFO watermark of this many samples; 0 = data-ready */
	int self_test;         /* run the chip self-test during start-up */
};

/* One FIFO record in chip units, before time mapping and scaling. */
struct bb_imu_raw {
	int16_t accel[3];
	int16_t gyro[3];
	float temp_c;  /* NAN when the record has no temperature */
	uint32_t tick; /* chip timestamp, tick_bits wide, wraps */
	uint8_t valid; /* 0: the chip marked the data invalid (sensor off) */
};

/* Self-test result (see docs/IMU.md for the procedure). */
struct bb_imu_self_test {
	int done;              /* 1 once the test ran to the end */
	int passed;            /* 1 if every axis passed */
	uint8_t axis_pass;     /* bit i: axis i passed; 0..2 accel XYZ, 3..5 gyro XYZ */
	float response[6];     /* measured ST response: accel in g, gyro in dps */
	float ratio[6];        /* response / factory ST response (0 if no factory value) */
	/* working state, private to the chip file */
	int step;
	int n;
	int32_t sum[2][6];
};

struct bb_imu_dev {
	const struct bb_i2c_bus *bus;
	uint8_t addr;
};

struct bb_imu_chip {
	const char *name;         /* "icm42688p": config and recording metadata */
	const char *part;         /* "ICM-42688-P": human messages */
	const char *encoding;     /* recording encoding of raw FIFO bursts */
	uint8_t who_am_i_reg;
	uint8_t who_am_i;         /* expected WHO_AM_I value */
	uint8_t tick_bits;        /* width of the FIFO timestamp */
	uint32_t tick_ns;         /* nominal duration of one timestamp tick */
	uint16_t fifo_bytes;      /* FIFO size; a count this large means overflow */
	uint16_t record_bytes;    /* bytes per FIFO record; bursts are whole records */
	uint64_t reset_settle_ns; /* no bus access this long after reset() */

	/* Is cfg something this chip can do? 0 or -EINVAL. */
	int (*check_config)(const struct bb_imu_config *cfg);
	/* Start a soft reset; the caller waits reset_settle_ns. */
	int (*reset)(const struct bb_imu_dev *d);
	/* Program cfg and start the FIFO; *settle_ns: discard data until then. */
	int (*configure)(const struct bb_imu_dev *d, const struct bb_imu_config *cfg, uint64_t *settle_ns);
	/* FIFO fill in bytes and whether the chip reports an overflow. */
	int (*fifo_status)(const struct bb_imu_dev *d, size_t *count, int *overflow);
	/* One burst read of len bytes (whole records) from the FIFO. */
	int (*fifo_read)(const struct bb_imu_dev *d, uint8_t *buf, size_t len);
	/* Discard the FIFO content (resynchronises record boundaries). */
	int (*fifo_flush)(const struct bb_imu_dev *d);
	/*
	 * One step of the self-test; NULL if the chip has none. Returns 0 when
	 * finished (st->done set), 1 with *wait_ns set to call again after that
	 * long, or a negative errno from the bus.
	 */
	int (*self_test_step)(const struct bb_imu_dev *d, struct bb_imu_self_test *st, uint64_t *wait_ns);

	/*
	 * Pure: decode len bytes of a burst into at most max records. Returns
	 * the number of records; *desync is set to 1 when decoding stopped at
	 * bytes that are not a record (the records before are good).
	 */
	int (*decode)(const uint8_t *buf, size_t len, struct bb_imu_raw *out, size_t max, int *desync);
	double (*accel_lsb_m_s2)(int range_g);
	double (*gyro_lsb_rad_s)(int range_dps);
};

extern const struct bb_imu_chip bb_imu_chip_icm42688;

/* A chip by name ("icm42688p") or by recording encoding; NULL if unknown. */
const struct bb_imu_chip *bb_imu_chip_find(const char *name_or_encoding);

#ifdef __cplusplus
}
#endif

#endif /* BB_IMU_CHIP_H */
