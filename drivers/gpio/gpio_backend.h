/* SPDX-License-Identifier: MIT */
/*
 * gpio_backend.h - the ops table behind struct bb_gpio_chip (internal).
 *
 * One file per backend: gpiod_v1.c (libgpiod 1.6, Debian 12) or a future
 * gpiod_v2.c, and sim_chip.c. The front end (chip.c) owns the handles,
 * the argument checks and the clock conversion, so a backend only talks
 * to its library.
 */
#ifndef BB_GPIO_BACKEND_H
#define BB_GPIO_BACKEND_H

#include <bb/gpio.h>

/* An event as the backend read it: timestamp on the clock it names. */
struct bb_gpio_raw_event {
	uint64_t t_ns;
	uint32_t seqno;          /* 0 if the backend has none */
	uint8_t rising;
	uint8_t clock;           /* enum bb_gpio_event_clock */
	uint8_t clock_inferred;  /* 1: clock guessed (kernel version); verify against now */
};

struct bb_gpio_backend_ops {
	const char *name;
	/* Open the chip at @path (already resolved); fill @info. */
	int (*open)(void **chip_priv, const char *path, struct bb_gpio_chip_info *info);
	void (*close)(void *chip_priv);
	int (*request_input)(void *chip_priv, unsigned int offset, enum bb_gpio_edge_mode edge,
			     const char *consumer, void **line_priv);
	int (*request_output)(void *chip_priv, unsigned int offset, int value, const char *consumer,
			      void **line_priv);
	int (*line_fd)(void *line_priv);
	/* Non-blocking: count, 0 if none queued, or -errno. */
	int (*read_events)(void *line_priv, struct bb_gpio_raw_event *ev, unsigned int max);
	int (*set_value)(void *line_priv, int value, uint64_t t_mono_ns);
	void (*release)(void *line_priv);
};

/* The character-device backend: gpiod_v1.c (or gpiod_v2.c). */
extern const struct bb_gpio_backend_ops bb_gpio_cdev_ops;
/* The simulated chip: sim_chip.c. */
extern const struct bb_gpio_backend_ops bb_gpio_sim_ops;

struct bb_gpio_chip {
	const struct bb_gpio_backend_ops *ops;
	void *priv;
	struct bb_gpio_chip_info info;
	unsigned int lines_open;
};

/* Wrap an opened backend chip (used by sim_chip.c). */
int bb_gpio_chip_wrap(struct bb_gpio_chip **out, const struct bb_gpio_backend_ops *ops, void *priv,
		      const struct bb_gpio_chip_info *info);

/* The sim's private data if @chip is a sim chip, else NULL. */
static inline void *bb_gpio_chip_sim_priv(struct bb_gpio_chip *chip)
{
	return chip && chip->ops == &bb_gpio_sim_ops ? chip->priv : NULL;
}

#endif /* BB_GPIO_BACKEND_H */
