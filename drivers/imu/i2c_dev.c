// SPDX-License-Identifier: MIT
// Linux i2c-dev back end: /dev/i2c-N, one I2C_RDWR ioctl per transfer so the
// register address write and the data read are one combined transaction
// (repeated start, no stop in between: the chip keeps its register pointer
// and no other master can slip in).
#define _GNU_SOURCE
#include <bb/i2c_bus.h>

#include <errno.h>
#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <unistd.h>

struct i2c_dev_ctx {
	int fd;
};

/*
 * The kernel's adapters report a missing ACK as -ENXIO (most, including
 * i2c-bcm2835 on the Pi) or -EREMOTEIO (i2c-designware, i2c-imx), a lost
 * arbitration or bus error as -EIO/-EAGAIN and a stuck bus as -ETIMEDOUT.
 * Pass them through; everything else is unexpected and stays as it is too.
 */
static int i2c_dev_xfer(void *ctx, uint8_t addr, const uint8_t *wr, size_t wr_len, uint8_t *rd, size_t rd_len)
{
	struct i2c_dev_ctx *c = ctx;
	struct i2c_msg msgs[2];
	struct i2c_rdwr_ioctl_data data = {.msgs = msgs, .nmsgs = 0};

	if (wr_len > BB_I2C_MAX_MSG_BYTES || rd_len > BB_I2C_MAX_MSG_BYTES || (!wr_len && !rd_len))
		return -EINVAL;
	if (wr_len) {
		msgs[data.nmsgs].addr = addr;
		msgs[data.nmsgs].flags = 0;
		msgs[data.nmsgs].len = (uint16_t)wr_len;
		msgs[data.nmsgs].buf = (uint8_t *)wr; /* the kernel only reads it */
		data.nmsgs++;
	}
	if (rd_len) {
		msgs[data.nmsgs].addr = addr;
		msgs[data.nmsgs].flags = I2C_M_RD;
		msgs[data.nmsgs].len = (uint16_t)rd_len;
		msgs[data.nmsgs].buf = rd;
		data.nmsgs++;
	}
	if (ioctl(c->fd, I2C_RDWR, &data) < 0)
		return -errno;
	return 0;
}

static void i2c_dev_close(void *ctx)
{
	struct i2c_dev_ctx *c = ctx;

	if (c) {
		close(c->fd);
		free(c);
	}
}

static const struct bb_i2c_bus_ops i2c_dev_ops = {
	.xfer = i2c_dev_xfer,
	.close = i2c_dev_close,
};

int bb_i2c_dev_open(const char *path, struct bb_i2c_bus *bus)
{
	struct i2c_dev_ctx *c;
	unsigned long funcs = 0;
	int fd, ret;

	if (!path || !bus)
		return -EINVAL;
	fd = open(path, O_RDWR | O_CLOEXEC);
	if (fd < 0)
		return -errno;
	if (ioctl(fd, I2C_FUNCS, &funcs) < 0) {
		ret = -errno;
		close(fd);
		return ret;
	}
	if (!(funcs & I2C_FUNC_I2C)) {
		/* SMBus-only adapter: no combined transfers, no long bursts. */
		close(fd);
		return -EOPNOTSUPP;
	}
	c = calloc(1, sizeof(*c));
	if (!c) {
		close(fd);
		return -ENOMEM;
	}
	c->fd = fd;
	bus->ops = &i2c_dev_ops;
	bus->ctx = c;
	snprintf(bus->name, sizeof(bus->name), "%s", path);
	return 0;
}
