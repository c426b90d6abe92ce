// SPDX-License-Identifier: MIT
/*
 * edge_reader.c - numbered edges of one input line (PPS, data-ready).
 *
 * seq counts the edges the line produced, lost ones included, so that the
 * consumer sees a loss as a gap, as with every other sample (bb/sample.h).
 */
#include <bb/gpio.h>

#include <errno.h>
#include <stdlib.h>

struct bb_gpio_edge_reader {
	struct bb_gpio_line *line;
	enum bb_gpio_edge_mode mode;
	uint32_t seq;           /* seq of the last edge given out */
	uint32_t last_seqno;    /* backend seqno of the last edge, 0 before the first */
	int last_rising;        /* -1 before the first edge */
	struct bb_gpio_edge_stats stats;
};

int bb_gpio_edge_reader_open(struct bb_gpio_edge_reader **out, struct bb_gpio_chip *chip, unsigned int offset,
			     enum bb_gpio_edge_mode edge, const char *consumer)
{
	struct bb_gpio_edge_reader *r;
	int ret;

	if (!out)
		return -EINVAL;
	r = calloc(1, sizeof(*r));
	if (!r)
		return -ENOMEM;
	ret = bb_gpio_request_input(&r->line, chip, offset, edge, consumer);
	if (ret < 0) {
		free(r);
		return ret;
	}
	r->mode = edge;
	r->last_rising = -1;
	*out = r;
	return 0;
}

int bb_gpio_edge_reader_fd(const struct bb_gpio_edge_reader *r)
{
	return bb_gpio_line_fd(r->line);
}

/* How many edges were lost just before @ev. */
static uint32_t lost_before(const struct bb_gpio_edge_reader *r, const struct bb_gpio_event *ev)
{
	if (ev->line_seqno) {
		/* Backend numbers every edge, dropped ones too (sim, uAPI v2). */
		uint32_t expect = r->last_seqno + 1;

		return ev->line_seqno > expect ? ev->line_seqno - expect : 0;
	}
	/*
	 * uAPI v1 has no numbers. With both edges requested the polarity
	 * must alternate; a repeat means at least one edge of the other
	 * polarity (and an unknown number of pairs) was lost.
	 */
	if (r->mode == BB_GPIO_EDGE_BOTH && r->last_rising == (int)ev->rising)
		return 1;
	return 0;
}

int bb_gpio_edge_reader_read(struct bb_gpio_edge_reader *r, struct bb_gpio_edge *out, unsigned int max)
{
	struct bb_gpio_event ev[16];
	int n;

	if (!r || (!out && max))
		return -EINVAL;
	if (max > 16)
		max = 16;
	n = bb_gpio_line_read_events(r->line, ev, max);
	for (int i = 0; i < n; i++) {
		uint32_t lost = lost_before(r, &ev[i]);

		if (lost) {
			r->stats.missed += lost;
			r->stats.overruns++;
		}
		r->seq += lost + 1;
		r->last_seqno = ev[i].line_seqno;
		r->last_rising = ev[i].rising;
		r->stats.edges++;
		out[i].t_mono_ns = ev[i].t_mono_ns;
		out[i].seq = r->seq;
		out[i].rising = ev[i].rising;
	}
	return n;
}

void bb_gpio_edge_reader_stats(const struct bb_gpio_edge_reader *r, struct bb_gpio_edge_stats *out)
{
	*out = r->stats;
}

void bb_gpio_edge_reader_close(struct bb_gpio_edge_reader *r)
{
	if (!r)
		return;
	bb_gpio_line_release(r->line);
	free(r);
}
