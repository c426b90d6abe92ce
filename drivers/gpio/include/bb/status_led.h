/* SPDX-License-Identifier: MIT */
/*
 * bb/status_led.h - the status LED: pattern as a pure function of time,
 * and a stepper that drives a GPIO line with it.
 *
 * Patterns (docs/GPIO.md has the table), times from the pattern start:
 *   OFF       dark
 *   BOOTING   fast blink, 4 Hz, 50 %: on 125 ms, off 125 ms
 *   HEALTHY   heartbeat: on, with a 100 ms dark blink every 2 s (steady on
 *             would look the same when the service hangs with the LED lit)
 *   DEGRADED  slow blink, 1 Hz, 50 %: on 500 ms, off 500 ms
 *   FAULT     fast double flash every 1 s: on 100, off 100, on 100, off 700 ms
 *
 * The stepper never reads a clock or sleeps: the caller passes t_now_ns
 * (CLOCK_MONOTONIC) and gets back when the next change is due.
 */
#ifndef BB_STATUS_LED_H
#define BB_STATUS_LED_H

#include <bb/gpio.h>

#ifdef __cplusplus
extern "C" {
#endif

enum bb_status_pattern {
	BB_STATUS_OFF = 0,
	BB_STATUS_BOOTING = 1,
	BB_STATUS_HEALTHY = 2,
	BB_STATUS_DEGRADED = 3,
	BB_STATUS_FAULT = 4,
};

#define BB_GPIO_NEVER UINT64_MAX

/**
 * bb_status_led_value() - LED state of pattern @p at @t_ns after its start.
 *
 * Return: 1 on, 0 off, -EINVAL unknown pattern.
 */
int bb_status_led_value(enum bb_status_pattern p, uint64_t t_ns);

/**
 * bb_status_led_next_change_ns() - the first time after @t_ns (same
 * origin) at which bb_status_led_value() changes; BB_GPIO_NEVER for a
 * steady or unknown pattern.
 */
uint64_t bb_status_led_next_change_ns(enum bb_status_pattern p, uint64_t t_ns);

/* Human name: "booting", ...; "?" if unknown. */
const char *bb_status_pattern_name(enum bb_status_pattern p);

struct bb_status_led;

/**
 * bb_status_led_open() - drive the status LED on @line of @chip.
 * @line: line offset, or -1 (sensors.gpio.status_led_line not set): the
 *        object is created and every call succeeds and does nothing.
 * @chip: may be NULL when @line is -1.
 *
 * The line is requested as an output, off, with pattern OFF.
 * Return: 0 or a negative errno from bb_gpio_request_output().
 */
int bb_status_led_open(struct bb_status_led **out, struct bb_gpio_chip *chip, int line, const char *consumer);

/**
 * bb_status_led_set_pattern() - switch to @p from @t_now_ns on.
 *
 * A new pattern starts from its beginning at @t_now_ns (so FAULT starts with
 * a flash); setting the current pattern again changes nothing, so callers
 * may set it on every health check. Takes effect at the next step.
 * Return: 0 or -EINVAL.
 */
int bb_status_led_set_pattern(struct bb_status_led *led, enum bb_status_pattern p, uint64_t t_now_ns);

/**
 * bb_status_led_step() - put the line in the state due at @t_now_ns.
 * @t_next_ns: set to the CLOCK_MONOTONIC time of the next change, or
 *             BB_GPIO_NEVER; call again then (or earlier: a step between
 *             changes writes nothing).
 *
 * The line is written only when its state changes.
 * Return: 0 or a negative errno from the line.
 */
int bb_status_led_step(struct bb_status_led *led, uint64_t t_now_ns, uint64_t *t_next_ns);

/* Release the line (its level afterwards is up to the kernel) and free. */
void bb_status_led_close(struct bb_status_led *led);

#ifdef __cplusplus
}
#endif

#endif /* BB_STATUS_LED_H */
