// SPDX-License-Identifier: MIT
/*
 * chip.c - the front end of struct bb_gpio_chip: name resolution, argument
 * checks, and the conversion of every event timestamp to CLOCK_MONOTONIC.
 */
#define _POSIX_C_SOURCE 200809L
#include "gpio_backend.h"

#include <bb/time.h>

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

struct bb_gpio_line {
	struct bb_gpio_chip *chip;
	void *priv;
	unsigned int offset;
	int output;
};

/* Enough for one read syscall's worth; callers loop for more. */
#define READ_BATCH 16

int bb_gpio_chip_wrap(struct bb_gpio_chip **out, const struct bb_gpio_backend_ops *ops, void *priv,
		      const struct bb_gpio_chip_info *info)
{
	struct bb_gpio_chip *chip = calloc(1, sizeof(*chip));

	if (!chip)
		return -ENOMEM;
	chip->ops = ops;
	chip->priv = priv;
	chip->info = *info;
	*out = chip;
	return 0;
}

static int all_digits(const char *s)
{
	if (!*s)
		return 0;
	for (; *s; s++)
		if (!isdigit((unsigned char)*s))
			return 0;
	return 1;
}

static int path_exists(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0;
}

/* A label is only looked up when no device node has that name. */
static int find_by_label(const char *label, char *path, size_t len)
{
	struct bb_gpio_chip_info info[64];
	int n = bb_gpio_list_chips(info, 64);

	if (n > 64)
		n = 64;
	for (int i = 0; i < n; i++) {
		if (!strcmp(info[i].label, label)) {
			snprintf(path, len, "/dev/%s", info[i].name);
			return 0;
		}
	}
	return -ENOENT;
}

static int resolve_path(const char *name, char *path, size_t len)
{
	if (strchr(name, '/')) {
		snprintf(path, len, "%s", name);
		return 0;
	}
	if (all_digits(name)) {
		snprintf(path, len, "/dev/gpiochip%s", name);
		return 0;
	}
	snprintf(path, len, "/dev/%s", name);
	if (path_exists(path))
		return 0;
	if (find_by_label(name, path, len) == 0)
		return 0;
	/* Keep /dev/<name> so the error names the node that was expected. */
	snprintf(path, len, "/dev/%s", name);
	return 0;
}

int bb_gpio_chip_open(struct bb_gpio_chip **out, const char *name)
{
	struct bb_gpio_chip_info info;
	char path[256];
	void *priv = NULL;
	int ret;

	if (!out || !name || !*name)
		return -EINVAL;
	resolve_path(name, path, sizeof(path));
	memset(&info, 0, sizeof(info));
	ret = bb_gpio_cdev_ops.open(&priv, path, &info);
	if (ret < 0)
		return ret;
	ret = bb_gpio_chip_wrap(out, &bb_gpio_cdev_ops, priv, &info);
	if (ret < 0)
		bb_gpio_cdev_ops.close(priv);
	return ret;
}

const char *bb_gpio_open_error_string(int err, const char *name, char *buf, size_t len)
{
	char path[256];
	const char *why;

	if (!name || !*name) {
		snprintf(buf, len, "gpio: no chip name given");
		return buf;
	}
	resolve_path(name, path, sizeof(path));
	switch (-err) {
	case ENOENT:
		why = "not found: no such device node and no chip with that label "
		      "(is the GPIO character device enabled, CONFIG_GPIO_CDEV? "
		      "`bridgebox probe` lists the chips present)";
		break;
	case EACCES:
	case EPERM:
		why = "permission denied (is the user in the gpio group? see deploy/udev)";
		break;
	case ENODEV:
	case ENOTTY:
		why = "not a GPIO chip";
		break;
	default:
		why = strerror(err < 0 ? -err : err);
		break;
	}
	snprintf(buf, len, "gpio chip '%s' (%s): %s [%s]", name, path, why, strerror(err < 0 ? -err : err));
	return buf;
}

void bb_gpio_chip_get_info(const struct bb_gpio_chip *chip, struct bb_gpio_chip_info *out)
{
	*out = chip->info;
}

const char *bb_gpio_chip_backend(const struct bb_gpio_chip *chip)
{
	return chip->ops->name;
}

void bb_gpio_chip_close(struct bb_gpio_chip *chip)
{
	if (!chip)
		return;
	chip->ops->close(chip->priv);
	free(chip);
}

static int request(struct bb_gpio_line **out, struct bb_gpio_chip *chip, unsigned int offset, int output,
		   enum bb_gpio_edge_mode edge, int value, const char *consumer)
{
	struct bb_gpio_line *line;
	int ret;

	if (!out || !chip || offset >= chip->info.num_lines)
		return -EINVAL;
	if (!consumer)
		consumer = "bridgebox";
	line = calloc(1, sizeof(*line));
	if (!line)
		return -ENOMEM;
	if (output)
		ret = chip->ops->request_output(chip->priv, offset, !!value, consumer, &line->priv);
	else
		ret = chip->ops->request_input(chip->priv, offset, edge, consumer, &line->priv);
	if (ret < 0) {
		free(line);
		return ret;
	}
	line->chip = chip;
	line->offset = offset;
	line->output = output;
	chip->lines_open++;
	*out = line;
	return 0;
}

int bb_gpio_request_input(struct bb_gpio_line **out, struct bb_gpio_chip *chip, unsigned int offset,
			  enum bb_gpio_edge_mode edge, const char *consumer)
{
	if (edge != BB_GPIO_EDGE_RISING && edge != BB_GPIO_EDGE_FALLING && edge != BB_GPIO_EDGE_BOTH)
		return -EINVAL;
	return request(out, chip, offset, 0, edge, 0, consumer);
}

int bb_gpio_request_output(struct bb_gpio_line **out, struct bb_gpio_chip *chip, unsigned int offset,
			   int value, const char *consumer)
{
	return request(out, chip, offset, 1, 0, value, consumer);
}

int bb_gpio_line_fd(const struct bb_gpio_line *line)
{
	if (!line || line->output)
		return -EINVAL;
	return line->chip->ops->line_fd(line->priv);
}

unsigned int bb_gpio_line_offset(const struct bb_gpio_line *line)
{
	return line->offset;
}

/*
 * The clocks are read once per batch and only when a timestamp needs it:
 * a realtime stamp needs the realtime-to-monotonic offset, an inferred clock
 * is checked against both clocks.
 */
static uint64_t to_mono(const struct bb_gpio_raw_event *raw, struct bb_clock_pair *pair, int *have_pair)
{
	enum bb_gpio_event_clock clock = raw->clock;

	if (clock == BB_GPIO_CLOCK_MONOTONIC && !raw->clock_inferred)
		return raw->t_ns;
	if (!*have_pair) {
		bb_time_clock_pair(pair);
		*have_pair = 1;
	}
	if (raw->clock_inferred)
		clock = bb_gpio_event_clock_check(raw->t_ns, pair->t_mono_ns, pair->t_utc_ns, clock);
	if (clock == BB_GPIO_CLOCK_MONOTONIC)
		return raw->t_ns;
	return bb_gpio_realtime_to_mono_ns((int64_t)raw->t_ns, pair->t_mono_ns, pair->t_utc_ns);
}

int bb_gpio_line_read_events(struct bb_gpio_line *line, struct bb_gpio_event *ev, unsigned int max)
{
	struct bb_gpio_raw_event raw[READ_BATCH];
	struct bb_clock_pair pair;
	int have_pair = 0;
	int n;

	if (!line || line->output || (!ev && max))
		return -EINVAL;
	if (max > READ_BATCH)
		max = READ_BATCH;
	if (!max)
		return 0;
	n = line->chip->ops->read_events(line->priv, raw, max);
	for (int i = 0; i < n; i++) {
		ev[i].t_mono_ns = to_mono(&raw[i], &pair, &have_pair);
		ev[i].line_seqno = raw[i].seqno;
		ev[i].rising = raw[i].rising;
	}
	return n;
}

int bb_gpio_line_set_value(struct bb_gpio_line *line, int value, uint64_t t_mono_ns)
{
	if (!line || !line->output)
		return -EINVAL;
	return line->chip->ops->set_value(line->priv, !!value, t_mono_ns);
}

void bb_gpio_line_release(struct bb_gpio_line *line)
{
	if (!line)
		return;
	line->chip->ops->release(line->priv);
	line->chip->lines_open--;
	free(line);
}
