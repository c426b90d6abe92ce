/* SPDX-License-Identifier: MIT */
/*
 * bb/i2c_bus.h - an I2C bus as a small ops table.
 *
 * The real back end is Linux i2c-dev (i2c_dev.c); the unit tests plug a
 * register-level chip model in through the same table. Every transfer is
 * one combined transaction: an optional write (register address, data)
 * followed by an optional read with a repeated start, as I2C_RDWR does it.
 */
#ifndef BB_I2C_BUS_H
#define BB_I2C_BUS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* i2c-dev refuses messages longer than this (I2C_RDWR, 8192 bytes). */
#define BB_I2C_MAX_MSG_BYTES 8192

struct bb_i2c_bus_ops {
	/*
	 * One combined transfer to 7-bit address addr: write wr_len bytes
	 * (may be 0), then read rd_len bytes (may be 0).
	 * Returns 0 or a negative errno:
	 *   -ENXIO / -EREMOTEIO  no ACK (chip absent, busy or in reset)
	 *   -EIO                 bus error, arbitration lost
	 *   -ETIMEDOUT           bus stuck (SDA/SCL held low)
	 *   -EINVAL              bad arguments
	 */
	int (*xfer)(void *ctx, uint8_t addr, const uint8_t *wr, size_t wr_len, uint8_t *rd, size_t rd_len);
	/* Release ctx; may be NULL. */
	void (*close)(void *ctx);
};

struct bb_i2c_bus {
	const struct bb_i2c_bus_ops *ops;
	void *ctx;
	char name[64]; /* "/dev/i2c-1", used in error messages */
};

/*
 * Open a Linux i2c-dev node (e.g. "/dev/i2c-1") into *bus.
 * Returns 0, -ENOENT when the node does not exist, -EACCES, or another
 * negative errno from open(2)/ioctl(I2C_FUNCS) (-EOPNOTSUPP when the
 * adapter cannot do combined I2C_RDWR transfers).
 */
int bb_i2c_dev_open(const char *path, struct bb_i2c_bus *bus);

/* Close a bus opened by any back end; safe on a zeroed struct. */
void bb_i2c_bus_close(struct bb_i2c_bus *bus);

/* Read len bytes starting at register reg (one write + read transfer). */
int bb_i2c_read_regs(const struct bb_i2c_bus *bus, uint8_t addr, uint8_t reg, uint8_t *buf, size_t len);

/* Write one register. */
int bb_i2c_write_reg(const struct bb_i2c_bus *bus, uint8_t addr, uint8_t reg, uint8_t val);

/* Is err one of the transient bus errors the driver retries? */
int bb_i2c_err_is_bus(int err);

#ifdef __cplusplus
}
#endif

#endif /* BB_I2C_BUS_H */
