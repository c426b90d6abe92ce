/* SPDX-License-Identifier: MIT */
/*
 * bb/led_target.h - the three-colour LED target seen by the camera.
 *
 * Each channel (blue, red, green) is steady off, steady on, a square wave
 * (frequency and duty) or a repeating on/off code. The vision side tells
 * the LEDs apart by colour and by modulation, and measures camera timing
 * against the known schedule, so the schedule is a pure function of time
 * from an epoch the caller chooses (a PPS edge makes it UTC-aligned).
 *
 * As for the status LED: no clock reads and no sleeps; step with t_now_ns.
 */
#ifndef BB_LED_TARGET_H
#define BB_LED_TARGET_H

#include <bb/gpio.h>
#include <bb/status_led.h> /* BB_GPIO_NEVER */

#ifdef __cplusplus
extern "C" {
#endif

enum bb_led_colour {
	BB_LED_BLUE = 0,
	BB_LED_RED = 1,
	BB_LED_GREEN = 2,
	BB_LED_COLOURS = 3,
};

enum bb_led_mode {
	BB_LED_OFF = 0,
	BB_LED_ON = 1,
	BB_LED_SQUARE = 2,  /* freq_hz, duty */
	BB_LED_CODE = 3,    /* code, code_bits, bit_ns */
};

/* Camera frame rates make anything above this invisible; it also bounds the step rate. */
#define BB_LED_MAX_FREQ_HZ 1000.0

struct bb_led_modulation {
	enum bb_led_mode mode;
	double freq_hz;      /* SQUARE: (0, BB_LED_MAX_FREQ_HZ] */
	double duty;         /* SQUARE: fraction of the period on, (0, 1) */
	uint32_t code;       /* CODE: sent MSB first, 1 = on; repeats */
	uint32_t code_bits;  /* CODE: 1..32 */
	uint64_t bit_ns;     /* CODE: duration of one bit, >= 1 ms */
};

/**
 * bb_led_modulation_check() - validate a modulation.
 * Return: 0, or -EINVAL (unknown mode, zero code bits) or -ERANGE
 * (frequency, duty or bit time out of range; a duty that rounds to a
 * steady level at this frequency).
 */
int bb_led_modulation_check(const struct bb_led_modulation *m);

/* Period and on-time in ns of a SQUARE modulation (as the schedule uses them). */
void bb_led_square_ns(const struct bb_led_modulation *m, uint64_t *period_ns, uint64_t *on_ns);

/**
 * bb_led_modulation_value() - channel state @t_ns after the epoch.
 * Return: 1 on, 0 off, or -EINVAL (bb_led_modulation_check() fails).
 */
int bb_led_modulation_value(const struct bb_led_modulation *m, uint64_t t_ns);

/* First time after @t_ns at which the value changes; BB_GPIO_NEVER if steady or invalid. */
uint64_t bb_led_modulation_next_change_ns(const struct bb_led_modulation *m, uint64_t t_ns);

struct bb_led_target;

/**
 * bb_led_target_open() - request the target's lines as outputs, off.
 * @line: offsets indexed by enum bb_led_colour (sensors.gpio.led_target.*_line);
 *        -1: channel not fitted, skipped everywhere.
 * @chip: may be NULL if no channel is fitted.
 *
 * Return: 0 or a negative errno from bb_gpio_request_output() (then no line is held).
 */
int bb_led_target_open(struct bb_led_target **out, struct bb_gpio_chip *chip, const int line[BB_LED_COLOURS],
		       const char *consumer);

/* 1 if channel @c has a line, else 0. */
int bb_led_target_fitted(const struct bb_led_target *t, enum bb_led_colour c);

/**
 * bb_led_target_set() - give channel @c modulation @m, with phase 0 at
 * @t_epoch_ns (CLOCK_MONOTONIC). Before the epoch the channel is off.
 * Accepted and ignored for a channel that is not fitted. Takes effect at
 * the next step.
 * Return: 0, or the error of bb_led_modulation_check(), or -EINVAL.
 */
int bb_led_target_set(struct bb_led_target *t, enum bb_led_colour c, const struct bb_led_modulation *m,
		      uint64_t t_epoch_ns);

/**
 * bb_led_target_step() - put every fitted channel in its state at @t_now_ns.
 * @t_next_ns: set to the earliest next change of any channel, or BB_GPIO_NEVER.
 * Return: 0 or the first negative errno from a line (other channels are still stepped).
 */
int bb_led_target_step(struct bb_led_target *t, uint64_t t_now_ns, uint64_t *t_next_ns);

void bb_led_target_close(struct bb_led_target *t);

#ifdef __cplusplus
}
#endif

#endif /* BB_LED_TARGET_H */
