// SPDX-License-Identifier: MIT
/*
 * status_led.c - status LED patterns and their stepper.
 *
 * A pattern is one period of segments (end time, value); steady patterns
 * have no period. The values chosen follow common appliance practice: fast
 * blink while starting, a lit LED when all is well, slow blink for a
 * degraded but working box, and a double flash, unlike any blink rate, for a
 * fault.
 */
#include <bb/status_led.h>
#include <bb/time.h>

#include <errno.h>
#include <stdlib.h>

#define MS BB_NS_PER_MS

struct segment {
	uint64_t end_ns;
	int value;
};

struct pattern {
	const char *name;
	uint64_t period_ns;     /* 0: steady at value */
	int value;
	unsigned int n;
	struct segment seg[4];
};

static const struct pattern patterns[] = {
	[BB_STATUS_OFF] = { "off", 0, 0, 0, { { 0, 0 } } },
	[BB_STATUS_BOOTING] = { "booting", 250 * MS, 0, 2, { { 125 * MS, 1 }, { 250 * MS, 0 } } },
	[BB_STATUS_HEALTHY] = { "healthy", 2000 * MS, 0, 2, { { 1900 * MS, 1 }, { 2000 * MS, 0 } } },
	[BB_STATUS_DEGRADED] = { "degraded", 1000 * MS, 0, 2, { { 500 * MS, 1 }, { 1000 * MS, 0 } } },
	[BB_STATUS_FAULT] = { "fault", 1000 * MS, 0, 4,
			      { { 100 * MS, 1 }, { 200 * MS, 0 }, { 300 * MS, 1 }, { 1000 * MS, 0 } } },
};

#define N_PATTERNS (sizeof(patterns) / sizeof(patterns[0]))

static const struct pattern *lookup(enum bb_status_pattern p)
{
	return (unsigned int)p < N_PATTERNS ? &patterns[p] : NULL;
}

static unsigned int segment_at(const struct pattern *pt, uint64_t phase_ns)
{
	unsigned int i = 0;

	while (i + 1 < pt->n && phase_ns >= pt->seg[i].end_ns)
		i++;
	return i;
}

int bb_status_led_value(enum bb_status_pattern p, uint64_t t_ns)
{
	const struct pattern *pt = lookup(p);

	if (!pt)
		return -EINVAL;
	if (!pt->period_ns)
		return pt->value;
	return pt->seg[segment_at(pt, t_ns % pt->period_ns)].value;
}

uint64_t bb_status_led_next_change_ns(enum bb_status_pattern p, uint64_t t_ns)
{
	const struct pattern *pt = lookup(p);
	uint64_t base, phase;
	unsigned int i;
	int v;

	if (!pt || !pt->period_ns)
		return BB_GPIO_NEVER;
	base = t_ns - t_ns % pt->period_ns;
	phase = t_ns - base;
	i = segment_at(pt, phase);
	v = pt->seg[i].value;
	/* Walk at most one period of segments to the next different value. */
	for (unsigned int k = 0; k < pt->n; k++) {
		uint64_t end = base + pt->seg[i].end_ns;

		i++;
		if (i == pt->n) {
			i = 0;
			base += pt->period_ns;
		}
		if (pt->seg[i].value != v)
			return end;
	}
	return BB_GPIO_NEVER;
}

const char *bb_status_pattern_name(enum bb_status_pattern p)
{
	const struct pattern *pt = lookup(p);

	return pt ? pt->name : "?";
}

struct bb_status_led {
	struct bb_gpio_line *line;  /* NULL: not fitted */
	enum bb_status_pattern pattern;
	uint64_t t_start_ns;
	int written;                /* last value written, -1 before the first step */
};

int bb_status_led_open(struct bb_status_led **out, struct bb_gpio_chip *chip, int line, const char *consumer)
{
	struct bb_status_led *led;
	int ret;

	if (!out || (line >= 0 && !chip))
		return -EINVAL;
	led = calloc(1, sizeof(*led));
	if (!led)
		return -ENOMEM;
	led->pattern = BB_STATUS_OFF;
	led->written = -1;
	if (line >= 0) {
		ret = bb_gpio_request_output(&led->line, chip, (unsigned int)line, 0,
					     consumer ? consumer : "bridgebox-status");
		if (ret < 0) {
			free(led);
			return ret;
		}
	}
	*out = led;
	return 0;
}

int bb_status_led_set_pattern(struct bb_status_led *led, enum bb_status_pattern p, uint64_t t_now_ns)
{
	if (!led || !lookup(p))
		return -EINVAL;
	if (p == led->pattern)
		return 0;
	led->pattern = p;
	led->t_start_ns = t_now_ns;
	return 0;
}

int bb_status_led_step(struct bb_status_led *led, uint64_t t_now_ns, uint64_t *t_next_ns)
{
	uint64_t rel, next;
	int v, ret;

	if (!led)
		return -EINVAL;
	if (!led->line) {
		if (t_next_ns)
			*t_next_ns = BB_GPIO_NEVER;
		return 0;
	}
	/* A step before the pattern start (caller's clocks out of order) holds its first state. */
	rel = t_now_ns > led->t_start_ns ? t_now_ns - led->t_start_ns : 0;
	v = bb_status_led_value(led->pattern, rel);
	if (v != led->written) {
		ret = bb_gpio_line_set_value(led->line, v, t_now_ns);
		if (ret < 0)
			return ret;
		led->written = v;
	}
	next = bb_status_led_next_change_ns(led->pattern, rel);
	if (t_next_ns)
		*t_next_ns = next == BB_GPIO_NEVER ? BB_GPIO_NEVER : led->t_start_ns + next;
	return 0;
}

void bb_status_led_close(struct bb_status_led *led)
{
	if (!led)
		return;
	bb_gpio_line_release(led->line);
	free(led);
}
