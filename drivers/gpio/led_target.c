// SPDX-License-Identifier: MIT
/*
 * led_target.c - LED target modulation schedule and its stepper.
 *
 * A square wave is turned into an integer period and on-time once, so the
 * schedule is exact in ns and the vision side can rebuild it bit for bit.
 */
#include <bb/led_target.h>
#include <bb/time.h>

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#define MIN_BIT_NS BB_NS_PER_MS

void bb_led_square_ns(const struct bb_led_modulation *m, uint64_t *period_ns, uint64_t *on_ns)
{
	uint64_t period = (uint64_t)llround(1e9 / m->freq_hz);

	*period_ns = period;
	*on_ns = (uint64_t)llround((double)period * m->duty);
}

int bb_led_modulation_check(const struct bb_led_modulation *m)
{
	uint64_t period, on;

	if (!m)
		return -EINVAL;
	switch (m->mode) {
	case BB_LED_OFF:
	case BB_LED_ON:
		return 0;
	case BB_LED_SQUARE:
		if (!(m->freq_hz > 0.0 && m->freq_hz <= BB_LED_MAX_FREQ_HZ) || !(m->duty > 0.0 && m->duty < 1.0))
			return -ERANGE;
		bb_led_square_ns(m, &period, &on);
		return on == 0 || on >= period ? -ERANGE : 0;
	case BB_LED_CODE:
		if (m->code_bits < 1 || m->code_bits > 32)
			return -EINVAL;
		return m->bit_ns < MIN_BIT_NS ? -ERANGE : 0;
	}
	return -EINVAL;
}

static int code_bit(const struct bb_led_modulation *m, uint64_t bit)
{
	unsigned int i = (unsigned int)(bit % m->code_bits);

	return (m->code >> (m->code_bits - 1 - i)) & 1;
}

int bb_led_modulation_value(const struct bb_led_modulation *m, uint64_t t_ns)
{
	uint64_t period, on;

	if (bb_led_modulation_check(m) < 0)
		return -EINVAL;
	switch (m->mode) {
	case BB_LED_OFF:
		return 0;
	case BB_LED_ON:
		return 1;
	case BB_LED_SQUARE:
		bb_led_square_ns(m, &period, &on);
		return t_ns % period < on;
	case BB_LED_CODE:
		return code_bit(m, t_ns / m->bit_ns);
	}
	return -EINVAL;
}

uint64_t bb_led_modulation_next_change_ns(const struct bb_led_modulation *m, uint64_t t_ns)
{
	uint64_t period, on, base, bit;
	int v;

	if (bb_led_modulation_check(m) < 0)
		return BB_GPIO_NEVER;
	switch (m->mode) {
	case BB_LED_SQUARE:
		bb_led_square_ns(m, &period, &on);
		base = t_ns - t_ns % period;
		return t_ns - base < on ? base + on : base + period;
	case BB_LED_CODE:
		bit = t_ns / m->bit_ns;
		v = code_bit(m, bit);
		for (uint32_t k = 1; k <= m->code_bits; k++)
			if (code_bit(m, bit + k) != v)
				return (bit + k) * m->bit_ns;
		return BB_GPIO_NEVER; /* all ones or all zeros */
	default:
		return BB_GPIO_NEVER;
	}
}

struct channel {
	struct bb_gpio_line *line;  /* NULL: not fitted */
	struct bb_led_modulation mod;
	uint64_t t_epoch_ns;
	int written;                /* -1 before the first step */
};

struct bb_led_target {
	struct channel ch[BB_LED_COLOURS];
};

static const char *const default_consumer[BB_LED_COLOURS] = {
	"bridgebox-target-blue", "bridgebox-target-red", "bridgebox-target-green",
};

void bb_led_target_close(struct bb_led_target *t)
{
	if (!t)
		return;
	for (int c = 0; c < BB_LED_COLOURS; c++)
		bb_gpio_line_release(t->ch[c].line);
	free(t);
}

int bb_led_target_open(struct bb_led_target **out, struct bb_gpio_chip *chip, const int line[BB_LED_COLOURS],
		       const char *consumer)
{
	struct bb_led_target *t;
	int ret;

	if (!out || !line)
		return -EINVAL;
	t = calloc(1, sizeof(*t));
	if (!t)
		return -ENOMEM;
	for (int c = 0; c < BB_LED_COLOURS; c++) {
		t->ch[c].written = -1;
		t->ch[c].mod.mode = BB_LED_OFF;
		if (line[c] < 0)
			continue;
		ret = chip ? bb_gpio_request_output(&t->ch[c].line, chip, (unsigned int)line[c], 0,
						    consumer ? consumer : default_consumer[c])
			   : -EINVAL;
		if (ret < 0) {
			bb_led_target_close(t);
			return ret;
		}
	}
	*out = t;
	return 0;
}

int bb_led_target_fitted(const struct bb_led_target *t, enum bb_led_colour c)
{
	return t && (unsigned int)c < BB_LED_COLOURS && t->ch[c].line;
}

int bb_led_target_set(struct bb_led_target *t, enum bb_led_colour c, const struct bb_led_modulation *m,
		      uint64_t t_epoch_ns)
{
	int ret;

	if (!t || (unsigned int)c >= BB_LED_COLOURS)
		return -EINVAL;
	ret = bb_led_modulation_check(m);
	if (ret < 0)
		return ret;
	t->ch[c].mod = *m;
	t->ch[c].t_epoch_ns = t_epoch_ns;
	return 0;
}

static int step_channel(struct channel *ch, uint64_t t_now_ns, uint64_t *next)
{
	uint64_t rel_next;
	int v, ret;

	if (t_now_ns < ch->t_epoch_ns) {
		v = 0;
		*next = ch->t_epoch_ns;
	} else {
		v = bb_led_modulation_value(&ch->mod, t_now_ns - ch->t_epoch_ns);
		rel_next = bb_led_modulation_next_change_ns(&ch->mod, t_now_ns - ch->t_epoch_ns);
		*next = rel_next == BB_GPIO_NEVER ? BB_GPIO_NEVER : ch->t_epoch_ns + rel_next;
	}
	if (v == ch->written)
		return 0;
	ret = bb_gpio_line_set_value(ch->line, v, t_now_ns);
	if (ret == 0)
		ch->written = v;
	return ret;
}

int bb_led_target_step(struct bb_led_target *t, uint64_t t_now_ns, uint64_t *t_next_ns)
{
	uint64_t earliest = BB_GPIO_NEVER;
	int first_err = 0;

	if (!t)
		return -EINVAL;
	for (int c = 0; c < BB_LED_COLOURS; c++) {
		uint64_t next;
		int ret;

		if (!t->ch[c].line)
			continue;
		ret = step_channel(&t->ch[c], t_now_ns, &next);
		if (ret < 0 && !first_err)
			first_err = ret;
		if (next < earliest)
			earliest = next;
	}
	if (t_next_ns)
		*t_next_ns = earliest;
	return first_err;
}
