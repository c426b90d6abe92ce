// SPDX-License-Identifier: MIT
/*
 * list_chips.c - enumerate GPIO chips for `bridgebox probe`.
 *
 * Done by scanning the device directory rather than with libgpiod's chip
 * iterator, because libgpiod 2 dropped the iterator: the same code then
 * serves both library versions and only the open goes through the backend.
 */
#define _POSIX_C_SOURCE 200809L
#include "gpio_backend.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int by_name(const struct dirent **a, const struct dirent **b)
{
	/* gpiochip2 before gpiochip10 */
	size_t la = strlen((*a)->d_name), lb = strlen((*b)->d_name);

	if (la != lb)
		return la < lb ? -1 : 1;
	return strcmp((*a)->d_name, (*b)->d_name);
}

static int is_chip_name(const struct dirent *d)
{
	return !strncmp(d->d_name, "gpiochip", 8);
}

int bb_gpio_list_chips_in(const char *dev_dir, struct bb_gpio_chip_info *out, unsigned int max)
{
	struct dirent **names;
	unsigned int found = 0;
	int n;

	if (!dev_dir || (!out && max))
		return -EINVAL;
	n = scandir(dev_dir, &names, is_chip_name, by_name);
	if (n < 0)
		return -errno;
	for (int i = 0; i < n; i++) {
		struct bb_gpio_chip_info info;
		char path[512];
		void *priv;

		snprintf(path, sizeof(path), "%s/%s", dev_dir, names[i]->d_name);
		memset(&info, 0, sizeof(info));
		if (bb_gpio_cdev_ops.open(&priv, path, &info) == 0) {
			bb_gpio_cdev_ops.close(priv);
			if (found < max)
				out[found] = info;
			found++;
		}
		free(names[i]);
	}
	free(names);
	return (int)found;
}

int bb_gpio_list_chips(struct bb_gpio_chip_info *out, unsigned int max)
{
	return bb_gpio_list_chips_in("/dev", out, max);
}
