/* SPDX-License-Identifier: MIT */
/*
 * bb/gpio_sim.h - a simulated GPIO chip behind the same ops as hardware.
 *
 * Inputs: a test injects edges with CLOCK_MONOTONIC timestamps; they queue
 * like kernel line events (bounded queue; when it is full the new edge is
 * dropped, as the kernel does) and the line fd becomes readable. Every edge
 * gets a sequence number, dropped ones included, as the v2 uAPI does.
 * Outputs: every bb_gpio_line_set_value() is recorded as (t_mono_ns, value).
 *
 * The chip reads no clock unless realtime_events is set.
 */
#ifndef BB_GPIO_SIM_H
#define BB_GPIO_SIM_H

#include <bb/gpio.h>

#ifdef __cplusplus
extern "C" {
#endif

struct bb_gpio_sim_config {
	const char *name;           /* chip name; NULL: "gpiosim0" */
	const char *label;          /* chip label; NULL: "bb-gpio-sim" */
	unsigned int num_lines;     /* 1..1024 */
	unsigned int queue_depth;   /* events per line; 0: 16, the v1 kernel fifo */
	int realtime_events;        /* 1: stamp events on CLOCK_REALTIME like a pre-5.7 kernel */
	int no_seqno;               /* 1: events carry no sequence number, like the v1 uAPI */
};

/* One recorded output change. */
struct bb_gpio_sim_sample {
	uint64_t t_mono_ns;
	int value;
};

/**
 * bb_gpio_sim_open() - create a simulated chip.
 *
 * Return: 0, -EINVAL (bad config) or -ENOMEM.
 */
int bb_gpio_sim_open(struct bb_gpio_chip **out, const struct bb_gpio_sim_config *cfg);

/**
 * bb_gpio_sim_inject_edge() - an edge arrives on line @offset at @t_mono_ns.
 *
 * Return: 1 queued; 0 not delivered (line not requested as an input, or the
 * edge is not one it watches); -ENOSPC dropped because the queue was full
 * (counted, and its sequence number is used up); -EINVAL not a sim chip or
 * bad offset.
 */
int bb_gpio_sim_inject_edge(struct bb_gpio_chip *chip, unsigned int offset, int rising, uint64_t t_mono_ns);

/**
 * bb_gpio_sim_history() - the output changes of line @offset, oldest first.
 * @out: set to the internal array, valid until the next change or close.
 *
 * Return: the number of samples, or -EINVAL.
 */
int bb_gpio_sim_history(struct bb_gpio_chip *chip, unsigned int offset, const struct bb_gpio_sim_sample **out);

/* Current output value of a line (0 or 1), or -EINVAL. */
int bb_gpio_sim_value(struct bb_gpio_chip *chip, unsigned int offset);

/* Edges dropped on a full queue on line @offset, or -EINVAL. */
long bb_gpio_sim_dropped(struct bb_gpio_chip *chip, unsigned int offset);

/* 1 if line @offset is requested (input or output), 0 if free, -EINVAL. */
int bb_gpio_sim_requested(struct bb_gpio_chip *chip, unsigned int offset);

#ifdef __cplusplus
}
#endif

#endif /* BB_GPIO_SIM_H */
