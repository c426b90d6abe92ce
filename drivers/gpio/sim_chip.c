// SPDX-License-Identifier: MIT
/*
 * sim_chip.c - a simulated GPIO chip behind the backend ops.
 *
 * Each input line has a bounded event queue and a pipe that holds one byte
 * per queued event, so its read end polls like a kernel line-event fd.
 * Each output line records every change with the caller's timestamp.
 */
#define _GNU_SOURCE /* pipe2 */
#include "gpio_backend.h"

#include <bb/gpio_sim.h>
#include <bb/time.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SIM_MAX_LINES 1024
#define SIM_DEFAULT_DEPTH 16

struct sim_line {
	struct sim_chip *chip;
	unsigned int offset;
	int requested;
	int output;
	enum bb_gpio_edge_mode edge;
	int value;
	/* inputs */
	struct bb_gpio_raw_event *queue;
	unsigned int head, count;
	uint32_t next_seqno;
	long dropped;
	int pipe_rd, pipe_wr;
	/* outputs */
	struct bb_gpio_sim_sample *history;
	unsigned int history_len, history_cap;
};

struct sim_chip {
	unsigned int num_lines;
	unsigned int depth;
	int realtime_events;
	int no_seqno;
	struct sim_line *lines;
};

static void line_reset(struct sim_line *l)
{
	if (l->pipe_rd >= 0)
		close(l->pipe_rd);
	if (l->pipe_wr >= 0)
		close(l->pipe_wr);
	l->pipe_rd = l->pipe_wr = -1;
	free(l->queue);
	l->queue = NULL;
	l->head = l->count = 0;
	l->requested = 0;
	l->output = 0;
}

int bb_gpio_sim_open(struct bb_gpio_chip **out, const struct bb_gpio_sim_config *cfg)
{
	struct bb_gpio_chip_info info;
	struct sim_chip *c;
	int ret;

	if (!out || !cfg || cfg->num_lines == 0 || cfg->num_lines > SIM_MAX_LINES)
		return -EINVAL;
	c = calloc(1, sizeof(*c));
	if (!c)
		return -ENOMEM;
	c->lines = calloc(cfg->num_lines, sizeof(*c->lines));
	if (!c->lines) {
		free(c);
		return -ENOMEM;
	}
	c->num_lines = cfg->num_lines;
	c->depth = cfg->queue_depth ? cfg->queue_depth : SIM_DEFAULT_DEPTH;
	c->realtime_events = cfg->realtime_events;
	c->no_seqno = cfg->no_seqno;
	for (unsigned int i = 0; i < c->num_lines; i++) {
		c->lines[i].chip = c;
		c->lines[i].offset = i;
		c->lines[i].pipe_rd = c->lines[i].pipe_wr = -1;
	}
	memset(&info, 0, sizeof(info));
	snprintf(info.name, sizeof(info.name), "%s", cfg->name ? cfg->name : "gpiosim0");
	snprintf(info.label, sizeof(info.label), "%s", cfg->label ? cfg->label : "bb-gpio-sim");
	info.num_lines = c->num_lines;
	ret = bb_gpio_chip_wrap(out, &bb_gpio_sim_ops, c, &info);
	if (ret < 0)
		bb_gpio_sim_ops.close(c);
	return ret;
}

static void sim_close(void *chip_priv)
{
	struct sim_chip *c = chip_priv;

	for (unsigned int i = 0; i < c->num_lines; i++) {
		line_reset(&c->lines[i]);
		free(c->lines[i].history);
	}
	free(c->lines);
	free(c);
}

static int sim_open(void **chip_priv, const char *path, struct bb_gpio_chip_info *info)
{
	/* Sim chips are made with bb_gpio_sim_open(), never by path. */
	(void)chip_priv, (void)path, (void)info;
	return -ENODEV;
}

static int claim(struct sim_chip *c, unsigned int offset, struct sim_line **out)
{
	if (offset >= c->num_lines)
		return -EINVAL;
	if (c->lines[offset].requested)
		return -EBUSY;
	*out = &c->lines[offset];
	return 0;
}

static int sim_request_input(void *chip_priv, unsigned int offset, enum bb_gpio_edge_mode edge,
			     const char *consumer, void **line_priv)
{
	struct sim_chip *c = chip_priv;
	struct sim_line *l;
	int fds[2];
	int ret = claim(c, offset, &l);

	(void)consumer;
	if (ret < 0)
		return ret;
	l->queue = calloc(c->depth, sizeof(*l->queue));
	if (!l->queue)
		return -ENOMEM;
	if (pipe2(fds, O_CLOEXEC | O_NONBLOCK) < 0) {
		ret = -errno;
		free(l->queue);
		l->queue = NULL;
		return ret;
	}
	l->pipe_rd = fds[0];
	l->pipe_wr = fds[1];
	l->edge = edge;
	l->output = 0;
	l->requested = 1;
	l->next_seqno = 1; /* a fresh request starts counting again, as in the kernel */
	*line_priv = l;
	return 0;
}

static int sim_request_output(void *chip_priv, unsigned int offset, int value, const char *consumer,
			      void **line_priv)
{
	struct sim_chip *c = chip_priv;
	struct sim_line *l;
	int ret = claim(c, offset, &l);

	(void)consumer;
	if (ret < 0)
		return ret;
	l->output = 1;
	l->requested = 1;
	l->value = value;
	*line_priv = l;
	return 0;
}

static int sim_line_fd(void *line_priv)
{
	struct sim_line *l = line_priv;

	return l->pipe_rd;
}

static int sim_read_events(void *line_priv, struct bb_gpio_raw_event *ev, unsigned int max)
{
	struct sim_line *l = line_priv;
	unsigned int n = l->count < max ? l->count : max;
	char drain[64];

	for (unsigned int i = 0; i < n; i++) {
		ev[i] = l->queue[l->head];
		l->head = (l->head + 1) % l->chip->depth;
	}
	l->count -= n;
	for (unsigned int left = n; left;) {
		ssize_t r = read(l->pipe_rd, drain, left < sizeof(drain) ? left : sizeof(drain));

		if (r <= 0)
			break;
		left -= (unsigned int)r;
	}
	return (int)n;
}

static int sim_set_value(void *line_priv, int value, uint64_t t_mono_ns)
{
	struct sim_line *l = line_priv;

	if (l->history_len == l->history_cap) {
		unsigned int cap = l->history_cap ? l->history_cap * 2 : 64;
		struct bb_gpio_sim_sample *h = realloc(l->history, cap * sizeof(*h));

		if (!h)
			return -ENOMEM;
		l->history = h;
		l->history_cap = cap;
	}
	l->history[l->history_len].t_mono_ns = t_mono_ns;
	l->history[l->history_len].value = value;
	l->history_len++;
	l->value = value;
	return 0;
}

static void sim_release(void *line_priv)
{
	line_reset(line_priv);
}

const struct bb_gpio_backend_ops bb_gpio_sim_ops = {
	.name = "sim",
	.open = sim_open,
	.close = sim_close,
	.request_input = sim_request_input,
	.request_output = sim_request_output,
	.line_fd = sim_line_fd,
	.read_events = sim_read_events,
	.set_value = sim_set_value,
	.release = sim_release,
};

static struct sim_line *sim_line(struct bb_gpio_chip *chip, unsigned int offset)
{
	struct sim_chip *c = bb_gpio_chip_sim_priv(chip);

	if (!c || offset >= c->num_lines)
		return NULL;
	return &c->lines[offset];
}

int bb_gpio_sim_inject_edge(struct bb_gpio_chip *chip, unsigned int offset, int rising, uint64_t t_mono_ns)
{
	struct sim_line *l = sim_line(chip, offset);
	struct bb_gpio_raw_event *e;
	unsigned int want;

	if (!l)
		return -EINVAL;
	if (!l->output)
		l->value = !!rising;
	if (!l->requested || l->output)
		return 0;
	want = rising ? BB_GPIO_EDGE_RISING : BB_GPIO_EDGE_FALLING;
	if (!(l->edge & want))
		return 0;
	if (l->count == l->chip->depth) {
		/* The kernel drops the new event when its fifo is full. */
		l->next_seqno++;
		l->dropped++;
		return -ENOSPC;
	}
	e = &l->queue[(l->head + l->count) % l->chip->depth];
	e->seqno = l->chip->no_seqno ? 0 : l->next_seqno;
	l->next_seqno++;
	e->rising = !!rising;
	e->clock_inferred = 0;
	if (l->chip->realtime_events) {
		struct bb_clock_pair p;

		bb_time_clock_pair(&p);
		e->t_ns = (uint64_t)(p.t_utc_ns + ((int64_t)t_mono_ns - (int64_t)p.t_mono_ns));
		e->clock = BB_GPIO_CLOCK_REALTIME;
	} else {
		e->t_ns = t_mono_ns;
		e->clock = BB_GPIO_CLOCK_MONOTONIC;
	}
	l->count++;
	if (write(l->pipe_wr, "e", 1) != 1)
		return -EIO;
	return 1;
}

int bb_gpio_sim_history(struct bb_gpio_chip *chip, unsigned int offset, const struct bb_gpio_sim_sample **out)
{
	struct sim_line *l = sim_line(chip, offset);

	if (!l || !out)
		return -EINVAL;
	*out = l->history;
	return (int)l->history_len;
}

int bb_gpio_sim_value(struct bb_gpio_chip *chip, unsigned int offset)
{
	struct sim_line *l = sim_line(chip, offset);

	return l ? l->value : -EINVAL;
}

long bb_gpio_sim_dropped(struct bb_gpio_chip *chip, unsigned int offset)
{
	struct sim_line *l = sim_line(chip, offset);

	return l ? l->dropped : -EINVAL;
}

int bb_gpio_sim_requested(struct bb_gpio_chip *chip, unsigned int offset)
{
	struct sim_line *l = sim_line(chip, offset);

	return l ? l->requested : -EINVAL;
}
