// SPDX-License-Identifier: MIT
/*
 * gpiod_v1.c - the GPIO character-device backend on libgpiod 1.6 (Debian 12).
 *
 * This is the only file that includes <gpiod.h>. For libgpiod 2 write
 * gpiod_v2.c with the same ops (gpiod_line_request, gpiod_edge_event_buffer;
 * events then carry a sequence number and a chosen clock) and swap it in
 * drivers/gpio/CMakeLists.txt; nothing else changes.
 */
#define _POSIX_C_SOURCE 200809L
#include "gpio_backend.h"

#include <bb/time.h>

#include <errno.h>
#include <fcntl.h>
#include <gpiod.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>

struct v1_chip {
	struct gpiod_chip *chip;
	enum bb_gpio_event_clock event_clock;
};

struct v1_line {
	struct gpiod_line *line;
	int fd;
	enum bb_gpio_event_clock event_clock;
};

static enum bb_gpio_event_clock kernel_event_clock(void)
{
	struct utsname u;
	int clock;

	if (uname(&u) < 0)
		return BB_GPIO_CLOCK_MONOTONIC;
	clock = bb_gpio_v1_event_clock(u.release);
	return clock < 0 ? BB_GPIO_CLOCK_MONOTONIC : (enum bb_gpio_event_clock)clock;
}

static int v1_open(void **chip_priv, const char *path, struct bb_gpio_chip_info *info)
{
	struct v1_chip *c;
	struct gpiod_chip *chip;
	int ret;

	chip = gpiod_chip_open(path);
	if (!chip)
		return errno ? -errno : -ENODEV;
	c = calloc(1, sizeof(*c));
	if (!c) {
		ret = -ENOMEM;
		gpiod_chip_close(chip);
		return ret;
	}
	c->chip = chip;
	c->event_clock = kernel_event_clock();
	snprintf(info->name, sizeof(info->name), "%s", gpiod_chip_name(chip));
	snprintf(info->label, sizeof(info->label), "%s", gpiod_chip_label(chip));
	info->num_lines = gpiod_chip_num_lines(chip);
	*chip_priv = c;
	return 0;
}

static void v1_close(void *chip_priv)
{
	struct v1_chip *c = chip_priv;

	gpiod_chip_close(c->chip);
	free(c);
}

static int v1_request(struct v1_chip *c, unsigned int offset, int type, int value, const char *consumer,
		      void **line_priv)
{
	struct gpiod_line_request_config cfg = { .consumer = consumer, .request_type = type, .flags = 0 };
	struct v1_line *l;
	struct gpiod_line *line;
	int ret;

	line = gpiod_chip_get_line(c->chip, offset);
	if (!line)
		return -errno;
	if (gpiod_line_request(line, &cfg, value) < 0)
		return -errno;
	l = calloc(1, sizeof(*l));
	if (!l) {
		gpiod_line_release(line);
		return -ENOMEM;
	}
	l->line = line;
	l->fd = -1;
	l->event_clock = c->event_clock;
	if (type != GPIOD_LINE_REQUEST_DIRECTION_OUTPUT) {
		l->fd = gpiod_line_event_get_fd(line);
		/* libgpiod 1.6 reads block; the driver contract is non-blocking. */
		if (l->fd < 0 || fcntl(l->fd, F_SETFL, fcntl(l->fd, F_GETFL) | O_NONBLOCK) < 0) {
			ret = l->fd < 0 ? -EIO : -errno;
			gpiod_line_release(line);
			free(l);
			return ret;
		}
	}
	*line_priv = l;
	return 0;
}

static int v1_request_input(void *chip_priv, unsigned int offset, enum bb_gpio_edge_mode edge,
			    const char *consumer, void **line_priv)
{
	int type = edge == BB_GPIO_EDGE_RISING ? GPIOD_LINE_REQUEST_EVENT_RISING_EDGE
		 : edge == BB_GPIO_EDGE_FALLING ? GPIOD_LINE_REQUEST_EVENT_FALLING_EDGE
		 : GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES;

	return v1_request(chip_priv, offset, type, 0, consumer, line_priv);
}

static int v1_request_output(void *chip_priv, unsigned int offset, int value, const char *consumer,
			     void **line_priv)
{
	return v1_request(chip_priv, offset, GPIOD_LINE_REQUEST_DIRECTION_OUTPUT, value, consumer, line_priv);
}

static int v1_line_fd(void *line_priv)
{
	struct v1_line *l = line_priv;

	return l->fd;
}

static int v1_read_events(void *line_priv, struct bb_gpio_raw_event *ev, unsigned int max)
{
	struct v1_line *l = line_priv;
	struct gpiod_line_event e[16];
	int n;

	if (max > 16)
		max = 16;
	n = gpiod_line_event_read_fd_multiple(l->fd, e, max);
	if (n < 0)
		return errno == EAGAIN ? 0 : -errno;
	for (int i = 0; i < n; i++) {
		ev[i].t_ns = (uint64_t)e[i].ts.tv_sec * BB_NS_PER_S + (uint64_t)e[i].ts.tv_nsec;
		ev[i].seqno = 0; /* the v1 uAPI has no sequence numbers */
		ev[i].rising = e[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE;
		ev[i].clock = l->event_clock;
		ev[i].clock_inferred = 1;
	}
	return n;
}

static int v1_set_value(void *line_priv, int value, uint64_t t_mono_ns)
{
	struct v1_line *l = line_priv;

	(void)t_mono_ns;
	return gpiod_line_set_value(l->line, value) < 0 ? -errno : 0;
}

static void v1_release(void *line_priv)
{
	struct v1_line *l = line_priv;

	gpiod_line_release(l->line);
	free(l);
}

const struct bb_gpio_backend_ops bb_gpio_cdev_ops = {
	.name = "gpiod-v1",
	.open = v1_open,
	.close = v1_close,
	.request_input = v1_request_input,
	.request_output = v1_request_output,
	.line_fd = v1_line_fd,
	.read_events = v1_read_events,
	.set_value = v1_set_value,
	.release = v1_release,
};
