/* SPDX-License-Identifier: MIT */
/*
 * bb/gpio.h - GPIO chips, lines and edge events.
 *
 * A chip is opened through a backend: the Linux GPIO character device
 * (libgpiod, gpiod_v1.c) or the simulated chip of bb/gpio_sim.h. Both sit
 * behind the same ops table, so everything above a line (edge reader, LED
 * steppers) is tested on the simulator and runs unchanged on hardware.
 *
 * Clock: every timestamp given out is CLOCK_MONOTONIC in ns. Kernel line
 * events of the v1 uAPI are CLOCK_MONOTONIC from Linux 5.7 and
 * CLOCK_REALTIME before; the driver converts them (see docs/GPIO.md).
 *
 * Errors are negative errno values (bb/err.h). Nothing here logs: the caller
 * has the context (which config key named the line) and logs.
 *
 * Thread safety: a chip and its lines belong to one thread at a time.
 */
#ifndef BB_GPIO_H
#define BB_GPIO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct bb_gpio_chip;
struct bb_gpio_line;
struct bb_gpio_edge_reader;

#define BB_GPIO_NAME_MAX 32

/* What `bridgebox probe` prints for each chip. */
struct bb_gpio_chip_info {
	char name[BB_GPIO_NAME_MAX];   /* "gpiochip0" */
	char label[BB_GPIO_NAME_MAX];  /* driver label, "pinctrl-bcm2711" */
	unsigned int num_lines;
};

enum bb_gpio_edge_mode {
	BB_GPIO_EDGE_RISING = 1,
	BB_GPIO_EDGE_FALLING = 2,
	BB_GPIO_EDGE_BOTH = 3,
};

/* One edge as read from a line; t_mono_ns is CLOCK_MONOTONIC. */
struct bb_gpio_event {
	uint64_t t_mono_ns;
	uint32_t line_seqno;  /* backend sequence number (1, 2, ...); 0 if it has none (uAPI v1) */
	uint8_t rising;       /* 1 rising, 0 falling */
};

/**
 * bb_gpio_list_chips() - enumerate the GPIO chips under /dev.
 * @out: array filled with up to @max entries, sorted by name; may be NULL if @max is 0.
 * @max: capacity of @out.
 *
 * Return: the number of chips found (may exceed @max; only @max are
 * written), 0 if there are none, or a negative errno if /dev cannot be read.
 * Entries that are not GPIO chips (or cannot be opened) are skipped.
 */
int bb_gpio_list_chips(struct bb_gpio_chip_info *out, unsigned int max);

/* As bb_gpio_list_chips(), in directory @dev_dir instead of /dev (tests). */
int bb_gpio_list_chips_in(const char *dev_dir, struct bb_gpio_chip_info *out, unsigned int max);

/**
 * bb_gpio_chip_open() - open a GPIO chip of the Linux character device.
 * @out: the chip on success.
 * @name: a path ("/dev/gpiochip0"), a device name ("gpiochip0"), a number
 *        ("0"), or a chip label ("pinctrl-rp1"), tried in that order.
 *
 * Return: 0 or a negative errno.
 * Errors: -ENOENT no such chip (no device node and no chip with that label);
 *         -EACCES/-EPERM no permission (udev group); -ENODEV or -ENOTTY the
 *         node is not a GPIO chip; -EINVAL @name empty; -ENOMEM.
 * Use bb_gpio_open_error_string() for a message to log.
 */
int bb_gpio_chip_open(struct bb_gpio_chip **out, const char *name);

/**
 * bb_gpio_open_error_string() - a message explaining a failed chip open.
 * @err: the negative errno that bb_gpio_chip_open() returned.
 * @name: the name that was passed to it.
 * @buf, @len: output, NUL-terminated, truncated to @len.
 *
 * Return: @buf.
 */
const char *bb_gpio_open_error_string(int err, const char *name, char *buf, size_t len);

/* Name, label and line count of an open chip. */
void bb_gpio_chip_get_info(const struct bb_gpio_chip *chip, struct bb_gpio_chip_info *out);

/* Backend name: "gpiod-v1" or "sim". */
const char *bb_gpio_chip_backend(const struct bb_gpio_chip *chip);

/* Close a chip. Every line must have been released. NULL is a no-op. */
void bb_gpio_chip_close(struct bb_gpio_chip *chip);

/**
 * bb_gpio_request_input() - request a line as an input with edge detection.
 * @out: the line on success.
 * @chip: an open chip.
 * @offset: line offset on the chip.
 * @edge: edges to report.
 * @consumer: name shown by gpioinfo ("bridgebox-pps").
 *
 * Return: 0 or a negative errno.
 * Errors: -EINVAL offset out of range or bad @edge; -EBUSY line already
 *         requested; others from the kernel.
 */
int bb_gpio_request_input(struct bb_gpio_line **out, struct bb_gpio_chip *chip, unsigned int offset,
			  enum bb_gpio_edge_mode edge, const char *consumer);

/**
 * bb_gpio_request_output() - request a line as an output.
 * @value: initial value, 0 or 1 (logical; the line is active-high).
 *
 * Return, Errors: as bb_gpio_request_input().
 */
int bb_gpio_request_output(struct bb_gpio_line **out, struct bb_gpio_chip *chip, unsigned int offset,
			   int value, const char *consumer);

/* Pollable fd of an input line (POLLIN when events are queued), or -EINVAL for an output. */
int bb_gpio_line_fd(const struct bb_gpio_line *line);

/* Offset of the line on its chip. */
unsigned int bb_gpio_line_offset(const struct bb_gpio_line *line);

/**
 * bb_gpio_line_read_events() - read queued edge events without blocking.
 * @ev: output array of @max events, oldest first, t_mono_ns on CLOCK_MONOTONIC.
 *
 * Return: the number of events read (0 if none is queued) or a negative errno.
 */
int bb_gpio_line_read_events(struct bb_gpio_line *line, struct bb_gpio_event *ev, unsigned int max);

/**
 * bb_gpio_line_set_value() - drive an output line.
 * @value: 0 or 1.
 * @t_mono_ns: the caller's CLOCK_MONOTONIC time of the change. Hardware
 *             ignores it; the simulated chip records it in the line history.
 *
 * Return: 0 or a negative errno (-EINVAL for an input line).
 */
int bb_gpio_line_set_value(struct bb_gpio_line *line, int value, uint64_t t_mono_ns);

/* Release a line. NULL is a no-op. */
void bb_gpio_line_release(struct bb_gpio_line *line);

/*
 * Event clock handling, exposed for tests and for `bridgebox probe`.
 *
 * bb_gpio_v1_event_clock() - which clock v1 uAPI line events use on a kernel
 * with this release string ("6.1.0-rpi7-rpi-v8"): 0 CLOCK_MONOTONIC (5.7 and
 * later), 1 CLOCK_REALTIME (earlier), -EINVAL if it cannot be parsed.
 */
enum bb_gpio_event_clock {
	BB_GPIO_CLOCK_MONOTONIC = 0,
	BB_GPIO_CLOCK_REALTIME = 1,
};

int bb_gpio_v1_event_clock(const char *kernel_release);

/**
 * bb_gpio_event_clock_check() - which clock a fresh event timestamp is on.
 * @t_ns: the event timestamp, clock unknown.
 * @mono_now_ns, @real_now_ns: both clocks read just after the event was read.
 * @hint: the clock expected from the kernel version.
 *
 * An event lies in the recent past on its own clock (within 60 s). If that
 * holds for exactly one clock, that clock is returned; if it holds for both
 * (a box whose realtime clock is still near 1970) or neither, @hint.
 */
enum bb_gpio_event_clock bb_gpio_event_clock_check(uint64_t t_ns, uint64_t mono_now_ns, int64_t real_now_ns,
						   enum bb_gpio_event_clock hint);

/* A realtime timestamp mapped to CLOCK_MONOTONIC by a pair of clock readings. */
uint64_t bb_gpio_realtime_to_mono_ns(int64_t t_real_ns, uint64_t mono_now_ns, int64_t real_now_ns);

/*
 * Edge reader: PPS and data-ready interrupts.
 *
 * Wraps an input line and numbers its edges: seq counts every edge the line
 * produced, including lost ones, so a gap in seq is a loss. Losses are known
 * from the backend's sequence numbers (simulator, uAPI v2) or, on uAPI v1
 * with both edges requested, from two consecutive edges of the same polarity.
 */
struct bb_gpio_edge {
	uint64_t t_mono_ns;  /* CLOCK_MONOTONIC, kernel timestamp of the edge */
	uint32_t seq;        /* 1, 2, ...; a gap means lost edges */
	uint8_t rising;
};

struct bb_gpio_edge_stats {
	uint64_t edges;      /* edges delivered */
	uint64_t missed;     /* edges known to be lost */
	uint64_t overruns;   /* episodes of loss (one queue overflow loses several edges) */
};

/**
 * bb_gpio_edge_reader_open() - request @offset as an edge input and wrap it.
 *
 * Return, Errors: as bb_gpio_request_input().
 */
int bb_gpio_edge_reader_open(struct bb_gpio_edge_reader **out, struct bb_gpio_chip *chip, unsigned int offset,
			     enum bb_gpio_edge_mode edge, const char *consumer);

/* Pollable fd (POLLIN when edges are queued). */
int bb_gpio_edge_reader_fd(const struct bb_gpio_edge_reader *r);

/**
 * bb_gpio_edge_reader_read() - read queued edges without blocking.
 * @ev: output array of @max edges, oldest first.
 *
 * Return: the number of edges (0 if none) or a negative errno.
 */
int bb_gpio_edge_reader_read(struct bb_gpio_edge_reader *r, struct bb_gpio_edge *ev, unsigned int max);

void bb_gpio_edge_reader_stats(const struct bb_gpio_edge_reader *r, struct bb_gpio_edge_stats *out);

/* Release the line and free the reader. NULL is a no-op. */
void bb_gpio_edge_reader_close(struct bb_gpio_edge_reader *r);

#ifdef __cplusplus
}
#endif

#endif /* BB_GPIO_H */
