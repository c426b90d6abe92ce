// SPDX-License-Identifier: MIT
// `bridgebox probe`: which IMU, if any, answers at an address. Reads only
// WHO_AM_I registers (harmless on any chip), never resets or configures.
#include <bb/err.h>
#include <bb/imu.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>

static const struct bb_imu_chip *const chips[] = {
	&bb_imu_chip_icm42688,
};

const struct bb_imu_chip *bb_imu_chip_find(const char *name_or_encoding)
{
	if (!name_or_encoding)
		return NULL;
	for (size_t i = 0; i < sizeof(chips) / sizeof(chips[0]); i++)
		if (!strcmp(chips[i]->name, name_or_encoding) || !strcmp(chips[i]->encoding, name_or_encoding))
			return chips[i];
	return NULL;
}

int bb_imu_probe_bus(const struct bb_i2c_bus *bus, uint8_t addr, struct bb_imu_probe_result *out)
{
	int first_err = 0;

	memset(out, 0, sizeof(*out));
	out->who_am_i = -1;
	for (size_t i = 0; i < sizeof(chips) / sizeof(chips[0]); i++) {
		uint8_t id;
		int ret = bb_i2c_read_regs(bus, addr, chips[i]->who_am_i_reg, &id, 1);

		if (ret) {
			if (!first_err)
				first_err = ret;
			continue;
		}
		if (out->who_am_i < 0)
			out->who_am_i = id;
		if (id == chips[i]->who_am_i) {
			out->chip = chips[i];
			out->who_am_i = id;
			snprintf(out->msg, sizeof(out->msg), "%s addr 0x%02x: %s (WHO_AM_I 0x%02x)", bus->name, addr,
				 chips[i]->part, id);
			return 0;
		}
	}
	if (out->who_am_i >= 0) {
		out->err = -ENODEV;
		snprintf(out->msg, sizeof(out->msg), "%s addr 0x%02x: WHO_AM_I 0x%02x, expected 0x%02x (%s)", bus->name,
			 addr, out->who_am_i, chips[0]->who_am_i, chips[0]->part);
		return -ENODEV;
	}
	out->err = first_err;
	snprintf(out->msg, sizeof(out->msg), "%s addr 0x%02x: no answer: %s", bus->name, addr, bb_strerror(first_err));
	return first_err;
}

int bb_imu_probe(const char *i2c_dev_path, uint8_t addr, struct bb_imu_probe_result *out)
{
	struct bb_i2c_bus bus;
	int ret;

	if (!i2c_dev_path || !out || addr > 0x7f)
		return -EINVAL;
	memset(&bus, 0, sizeof(bus));
	ret = bb_i2c_dev_open(i2c_dev_path, &bus);
	if (ret) {
		memset(out, 0, sizeof(*out));
		out->who_am_i = -1;
		out->err = ret;
		snprintf(out->msg, sizeof(out->msg), "%s: %s", i2c_dev_path, bb_strerror(ret));
		return ret;
	}
	ret = bb_imu_probe_bus(&bus, addr, out);
	bb_i2c_bus_close(&bus);
	return ret;
}
