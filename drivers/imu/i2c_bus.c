// SPDX-License-Identifier: MIT
// Register helpers on top of the bus ops table (any back end).
#include <bb/i2c_bus.h>

#include <errno.h>

int bb_i2c_read_regs(const struct bb_i2c_bus *bus, uint8_t addr, uint8_t reg, uint8_t *buf, size_t len)
{
	if (!bus || !bus->ops || !bus->ops->xfer || len > BB_I2C_MAX_MSG_BYTES)
		return -EINVAL;
	return bus->ops->xfer(bus->ctx, addr, &reg, 1, buf, len);
}

int bb_i2c_write_reg(const struct bb_i2c_bus *bus, uint8_t addr, uint8_t reg, uint8_t val)
{
	const uint8_t wr[2] = {reg, val};

	if (!bus || !bus->ops || !bus->ops->xfer)
		return -EINVAL;
	return bus->ops->xfer(bus->ctx, addr, wr, sizeof(wr), NULL, 0);
}

void bb_i2c_bus_close(struct bb_i2c_bus *bus)
{
	if (bus && bus->ops && bus->ops->close)
		bus->ops->close(bus->ctx);
	if (bus) {
		bus->ops = NULL;
		bus->ctx = NULL;
	}
}

int bb_i2c_err_is_bus(int err)
{
	return err == -ENXIO || err == -EREMOTEIO || err == -EIO || err == -ETIMEDOUT || err == -EAGAIN;
}
