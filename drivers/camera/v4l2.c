// SPDX-License-Identifier: MIT
// V4L2 capture: negotiate, map (and export) buffers, stream, dequeue with
// poll, stamp, count drops, survive the device going away.
//
// Sequence (docs/CAMERA.md, "V4L2"):
//   open -> QUERYCAP -> ENUM_FMT (is the format offered?) -> S_FMT -> S_PARM
//   -> REQBUFS(n, MMAP) -> QUERYBUF + mmap (+ EXPBUF) per buffer
//   -> QBUF all -> STREAMON -> { poll, DQBUF, [G_CTRL exposure], QBUF on release }
//   -> STREAMOFF -> munmap -> REQBUFS(0) -> close
#define _GNU_SOURCE
#include <bb/v4l2_capture.h>

#include "v4l2_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_BUFFERS 16

struct buffer {
	void *cpu;
	size_t length;
	int dmabuf_fd;
	uint8_t held;   /* dequeued, owned by the caller */
};

struct bb_v4l2_capture {
	char path[128];
	struct bb_v4l2_config cfg;
	struct bb_v4l2_io io;
	enum bb_v4l2_state state;
	int fd;
	struct bb_v4l2_negotiated neg;
	struct buffer buf[MAX_BUFFERS];
	uint32_t n_buf;
	uint32_t n_held;
	/* sequence bookkeeping */
	int have_seq;
	uint32_t last_seq;
	uint32_t seq_base;      /* added to the driver's sequence: hdr.seq keeps counting over reopens */
	uint32_t next_hdr_seq;
	/* exposure */
	int exposure_ctrl;      /* V4L2_CID_EXPOSURE_ABSOLUTE is readable */
	uint32_t exposure_us;
	/* recovery */
	uint64_t retry_ns;
	uint64_t retry_interval_ns;
	struct bb_v4l2_counters counters;
	char err[256];
};

static void set_err(struct bb_v4l2_capture *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void set_err(struct bb_v4l2_capture *c, const char *fmt, ...)
{
	va_list ap;
	int n = snprintf(c->err, sizeof(c->err), "%s: ", c->path);

	if (n < 0 || (size_t)n >= sizeof(c->err))
		return;
	va_start(ap, fmt);
	vsnprintf(c->err + n, sizeof(c->err) - (size_t)n, fmt, ap);
	va_end(ap);
}

static int xioctl(struct bb_v4l2_capture *c, unsigned long req, void *arg)
{
	return c->io.ioctl(c->io.ctx, c->fd, req, arg);
}

int bb_v4l2_capture_new(struct bb_v4l2_capture **out, const char *path, const struct bb_v4l2_config *cfg,
			const struct bb_v4l2_io *io)
{
	struct bb_v4l2_capture *c;

	if (!out || !path || !cfg || strlen(path) >= sizeof(c->path) || !cfg->width_px || !cfg->height_px ||
	    cfg->buffer_count > MAX_BUFFERS || cfg->fps_hz < 0)
		return -EINVAL;
	if (cfg->fourcc != BB_CAMERA_FOURCC_YUYV && cfg->fourcc != BB_CAMERA_FOURCC_NV12 &&
	    cfg->fourcc != BB_CAMERA_FOURCC_MJPG)
		return -EINVAL;
	c = calloc(1, sizeof(*c));
	if (!c)
		return -ENOMEM;
	snprintf(c->path, sizeof(c->path), "%s", path);
	c->cfg = *cfg;
	if (!c->cfg.buffer_count)
		c->cfg.buffer_count = BB_V4L2_DEFAULT_BUFFERS;
	c->io = io ? *io : *bb_v4l2_io_default();
	c->fd = -1;
	c->retry_interval_ns = BB_V4L2_RETRY_MIN_NS;
	*out = c;
	return 0;
}

/* Undo whatever open() got through, in reverse. Safe at any stage. */
static void teardown(struct bb_v4l2_capture *c, int device_alive)
{
	if (c->fd >= 0 && device_alive && c->state == BB_V4L2_STREAMING) {
		int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;

		xioctl(c, VIDIOC_STREAMOFF, &type);
	}
	for (uint32_t i = 0; i < c->n_buf; i++) {
		struct buffer *b = &c->buf[i];

		if (b->dmabuf_fd >= 0)
			c->io.close(c->io.ctx, b->dmabuf_fd);
		b->dmabuf_fd = -1;
		/* A buffer the caller still reads from stays mapped until release. */
		if (b->cpu && !b->held) {
			c->io.munmap(c->io.ctx, b->cpu, b->length);
			b->cpu = NULL;
		}
	}
	if (c->fd >= 0 && device_alive && c->n_buf && !c->n_held) {
		struct v4l2_requestbuffers rb = {
			.count = 0, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP,
		};

		xioctl(c, VIDIOC_REQBUFS, &rb); /* frees the buffers; old kernels lack it: harmless */
	}
	if (!c->n_held)
		c->n_buf = 0;
	if (c->fd >= 0)
		c->io.close(c->io.ctx, c->fd);
	c->fd = -1;
}

static int find_format(struct bb_v4l2_capture *c)
{
	char want[5], offered[96] = "";
	size_t len = 0;

	for (uint32_t i = 0;; i++) {
		struct v4l2_fmtdesc d = {.index = i, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE};
		char fcc[5];
		int ret = xioctl(c, VIDIOC_ENUM_FMT, &d);

		if (ret == -EINVAL)
			break; /* end of the list */
		if (ret < 0) {
			set_err(c, "VIDIOC_ENUM_FMT: %s", strerror(-ret));
			return ret;
		}
		if (d.pixelformat == c->cfg.fourcc)
			return 0;
		if (len + 6 < sizeof(offered))
			len += (size_t)snprintf(offered + len, sizeof(offered) - len, "%s%s", len ? " " : "",
						bb_camera_fourcc_str(d.pixelformat, fcc));
	}
	set_err(c, "pixel format %s is not offered (offered: %s)", bb_camera_fourcc_str(c->cfg.fourcc, want),
		len ? offered : "none");
	return -ENOMSG;
}

static int set_format(struct bb_v4l2_capture *c)
{
	struct v4l2_format f = {.type = V4L2_BUF_TYPE_VIDEO_CAPTURE};
	char fcc[5];
	int ret;

	f.fmt.pix.width = c->cfg.width_px;
	f.fmt.pix.height = c->cfg.height_px;
	f.fmt.pix.pixelformat = c->cfg.fourcc;
	f.fmt.pix.field = V4L2_FIELD_NONE;
	ret = xioctl(c, VIDIOC_S_FMT, &f);
	if (ret < 0) {
		set_err(c, "VIDIOC_S_FMT %ux%u %s: %s", c->cfg.width_px, c->cfg.height_px,
			bb_camera_fourcc_str(c->cfg.fourcc, fcc), strerror(-ret));
		return ret;
	}
	/* S_FMT adjusts rather than fails: read back what we got. */
	if (f.fmt.pix.pixelformat != c->cfg.fourcc) {
		char got[5];

		set_err(c, "driver replaced pixel format %s by %s", bb_camera_fourcc_str(c->cfg.fourcc, fcc),
			bb_camera_fourcc_str(f.fmt.pix.pixelformat, got));
		return -ENOMSG;
	}
	if (f.fmt.pix.field != V4L2_FIELD_NONE && f.fmt.pix.field != V4L2_FIELD_ANY) {
		set_err(c, "driver offers only interlaced frames (field %u)", f.fmt.pix.field);
		return -ENOMSG;
	}
	c->neg.width_px = f.fmt.pix.width;
	c->neg.height_px = f.fmt.pix.height;
	c->neg.fourcc = f.fmt.pix.pixelformat;
	c->neg.bytesperline = f.fmt.pix.bytesperline;
	c->neg.sizeimage = f.fmt.pix.sizeimage;
	/* Some drivers leave bytesperline 0 for packed formats. */
	if (!c->neg.bytesperline && c->neg.fourcc != BB_CAMERA_FOURCC_MJPG)
		c->neg.bytesperline = c->neg.fourcc == BB_CAMERA_FOURCC_YUYV ? 2 * c->neg.width_px : c->neg.width_px;
	c->neg.size_changed = c->neg.width_px != c->cfg.width_px || c->neg.height_px != c->cfg.height_px;
	if (c->neg.size_changed)
		set_err(c, "asked for %ux%u, driver chose %ux%u", c->cfg.width_px, c->cfg.height_px,
			c->neg.width_px, c->neg.height_px);
	return 0;
}

static void set_rate(struct bb_v4l2_capture *c)
{
	struct v4l2_streamparm p = {.type = V4L2_BUF_TYPE_VIDEO_CAPTURE};
	struct v4l2_fract *tpf = &p.parm.capture.timeperframe;

	if (c->cfg.fps_hz > 0) {
		/* 1000 / (fps * 1000): 29.97 Hz is 1000/29970 */
		tpf->numerator = 1000;
		tpf->denominator = (uint32_t)lround(c->cfg.fps_hz * 1000.0);
		if (xioctl(c, VIDIOC_S_PARM, &p) < 0 || !(p.parm.capture.capability & V4L2_CAP_TIMEPERFRAME))
			memset(&p, 0, sizeof(p));
	}
	/* No S_PARM (or it was not honoured): ask what the rate is. */
	if (!tpf->numerator || !tpf->denominator) {
		memset(&p, 0, sizeof(p));
		p.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
		if (xioctl(c, VIDIOC_G_PARM, &p) < 0)
			memset(tpf, 0, sizeof(*tpf));
	}
	c->neg.interval.num = tpf->numerator;
	c->neg.interval.den = tpf->denominator;
	if (c->cfg.fps_hz > 0 && tpf->numerator && tpf->denominator) {
		const double fps = (double)tpf->denominator / tpf->numerator;

		c->neg.rate_changed = fabs(fps - c->cfg.fps_hz) > 0.01 * c->cfg.fps_hz;
	}
}

static void probe_exposure(struct bb_v4l2_capture *c)
{
	struct v4l2_control ctl = {.id = V4L2_CID_EXPOSURE_ABSOLUTE};

	c->exposure_us = c->cfg.exposure_us;
	c->exposure_ctrl = 0;
	if (c->cfg.exposure_us)
		return;
	/* UVC and most sensor drivers: units of 100 us. */
	if (xioctl(c, VIDIOC_G_CTRL, &ctl) == 0 && ctl.value > 0) {
		c->exposure_ctrl = 1;
		c->exposure_us = (uint32_t)ctl.value * 100;
	}
}

static int map_buffers(struct bb_v4l2_capture *c)
{
	struct v4l2_requestbuffers rb = {
		.count = c->cfg.buffer_count, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP,
	};
	int ret = xioctl(c, VIDIOC_REQBUFS, &rb);
	int try_expbuf = !c->cfg.no_dmabuf;

	if (ret < 0) {
		set_err(c, "VIDIOC_REQBUFS %u: %s", c->cfg.buffer_count, strerror(-ret));
		return ret;
	}
	if (rb.count < 2) {
		set_err(c, "driver granted %u buffer(s), need at least 2", rb.count);
		c->n_buf = rb.count;
		return -ENOMEM;
	}
	if (rb.count > MAX_BUFFERS)
		rb.count = MAX_BUFFERS;
	for (uint32_t i = 0; i < rb.count; i++)
		c->buf[i] = (struct buffer){.dmabuf_fd = -1};
	c->n_buf = rb.count;
	for (uint32_t i = 0; i < rb.count; i++) {
		struct v4l2_buffer b = {.index = i, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP};
		struct buffer *buf = &c->buf[i];

		ret = xioctl(c, VIDIOC_QUERYBUF, &b);
		if (ret < 0) {
			set_err(c, "VIDIOC_QUERYBUF %u: %s", i, strerror(-ret));
			return ret;
		}
		ret = c->io.mmap(c->io.ctx, c->fd, b.length, (off_t)b.m.offset, &buf->cpu);
		if (ret < 0) {
			buf->cpu = NULL;
			set_err(c, "mmap buffer %u (%u bytes): %s", i, b.length, strerror(-ret));
			return ret;
		}
		buf->length = b.length;
		if (try_expbuf) {
			struct v4l2_exportbuffer e = {
				.type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .index = i, .flags = O_RDONLY | O_CLOEXEC,
			};

			/* Not every driver exports (old kernels, some USB); keep going without. */
			if (xioctl(c, VIDIOC_EXPBUF, &e) == 0) {
				buf->dmabuf_fd = e.fd;
			} else {
				try_expbuf = 0;
				for (uint32_t k = 0; k < i; k++) {
					c->io.close(c->io.ctx, c->buf[k].dmabuf_fd);
					c->buf[k].dmabuf_fd = -1;
				}
			}
		}
	}
	c->neg.buffer_count = rb.count;
	c->neg.dmabuf = (uint8_t)try_expbuf;
	return 0;
}

int bb_v4l2_capture_open(struct bb_v4l2_capture *c)
{
	struct v4l2_capability cap;
	uint32_t caps;
	int ret;

	if (!c)
		return -EINVAL;
	/* Held frames of an earlier stream still occupy the buffer table. */
	if ((c->state != BB_V4L2_CLOSED && c->state != BB_V4L2_LOST) || c->n_held)
		return -EBUSY;
	c->err[0] = '\0';
	memset(&c->neg, 0, sizeof(c->neg));
	ret = c->io.open(c->io.ctx, c->path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
	if (ret < 0) {
		set_err(c, "open: %s", strerror(-ret));
		return ret;
	}
	c->fd = ret;
	ret = bb_v4l2_query_caps(&c->io, c->fd, &cap, &caps);
	if (ret == -ENOMSG)
		set_err(c, "not a video capture device with streaming I/O (device caps 0x%08x)", caps);
	else if (ret < 0)
		set_err(c, "VIDIOC_QUERYCAP: %s", strerror(-ret));
	if (ret < 0)
		goto fail;
	ret = find_format(c);
	if (ret < 0)
		goto fail;
	ret = set_format(c);
	if (ret < 0)
		goto fail;
	set_rate(c);
	probe_exposure(c);
	ret = map_buffers(c);
	if (ret < 0)
		goto fail;
	c->state = BB_V4L2_READY;
	return 0;
fail:
	teardown(c, 1);
	return ret;
}

int bb_v4l2_capture_start(struct bb_v4l2_capture *c)
{
	int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
	int ret;

	if (!c || c->state != BB_V4L2_READY)
		return -EINVAL;
	for (uint32_t i = 0; i < c->n_buf; i++) {
		struct v4l2_buffer b = {.index = i, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP};

		ret = xioctl(c, VIDIOC_QBUF, &b);
		if (ret < 0) {
			set_err(c, "VIDIOC_QBUF %u: %s", i, strerror(-ret));
			return ret;
		}
		c->buf[i].held = 0;
	}
	ret = xioctl(c, VIDIOC_STREAMON, &type);
	if (ret < 0) {
		set_err(c, "VIDIOC_STREAMON: %s", strerror(-ret));
		return ret;
	}
	c->n_held = 0;
	c->have_seq = 0;
	c->seq_base = c->next_hdr_seq;
	c->state = BB_V4L2_STREAMING;
	return 0;
}

static int go_lost(struct bb_v4l2_capture *c, int err, const char *what)
{
	set_err(c, "%s: %s: device lost", what, strerror(-err));
	teardown(c, 0);
	c->state = BB_V4L2_LOST;
	c->counters.lost++;
	c->retry_interval_ns = BB_V4L2_RETRY_MIN_NS;
	c->retry_ns = c->io.clock_ns(c->io.ctx, CLOCK_MONOTONIC) + c->retry_interval_ns;
	return -ENODEV;
}

/* Errors that mean the device (USB camera, CSI bridge) has gone. */
static int is_gone(int err)
{
	return err == -ENODEV || err == -EIO || err == -ENXIO;
}

static uint64_t frame_interval_ns(const struct bb_v4l2_capture *c)
{
	if (c->neg.interval.num && c->neg.interval.den)
		return (uint64_t)c->neg.interval.num * 1000000000ull / c->neg.interval.den;
	if (c->cfg.fps_hz > 0)
		return (uint64_t)llround(1e9 / c->cfg.fps_hz);
	return 0;
}

static void fill_frame(struct bb_v4l2_capture *c, const struct v4l2_buffer *b, struct bb_camera_frame *out)
{
	struct bb_v4l2_clock_sample now;
	struct bb_v4l2_frame_time ft;
	struct buffer *buf = &c->buf[b->index];
	const uint64_t ts_ns = (uint64_t)b->timestamp.tv_sec * 1000000000ull + (uint64_t)b->timestamp.tv_usec * 1000ull;

	now.mono_ns = c->io.clock_ns(c->io.ctx, CLOCK_MONOTONIC);
	now.real_ns = c->io.clock_ns(c->io.ctx, CLOCK_REALTIME);
	if (c->exposure_ctrl) {
		struct v4l2_control ctl = {.id = V4L2_CID_EXPOSURE_ABSOLUTE};

		/* Auto exposure moves it; a failure stops further reads. */
		if (xioctl(c, VIDIOC_G_CTRL, &ctl) == 0 && ctl.value > 0)
			c->exposure_us = (uint32_t)ctl.value * 100;
		else
			c->exposure_ctrl = 0;
	}
	bb_v4l2_buffer_time(b->flags, ts_ns, &now, frame_interval_ns(c), (uint64_t)c->exposure_us * 1000ull, &ft);

	memset(out, 0, sizeof(*out));
	out->frame.hdr.t_meas_ns = ft.t_meas_ns;
	out->frame.hdr.t_rx_ns = now.mono_ns;
	out->frame.hdr.seq = c->seq_base + b->sequence;
	out->frame.hdr.source = c->cfg.source;
	out->frame.hdr.flags = (uint16_t)(BB_SAMPLE_VALID | ft.flags);
	out->frame.width = c->neg.width_px;
	out->frame.height = c->neg.height_px;
	out->frame.stride = c->neg.bytesperline;
	out->frame.fourcc = c->neg.fourcc;
	out->frame.sequence = b->sequence;
	out->frame.exposure_us = c->exposure_us;
	out->frame.bytes = b->bytesused;
	out->frame.dmabuf_fd = buf->dmabuf_fd;
	out->frame.cpu = buf->cpu;
	out->t_exposure_start_ns = ft.t_exposure_start_ns;
	out->buffer_index = b->index;
	if (c->neg.fourcc == BB_CAMERA_FOURCC_NV12) {
		out->uv_offset = c->neg.bytesperline * c->neg.height_px;
		out->uv_stride = c->neg.bytesperline;
	}
	if (ft.flags & BB_SAMPLE_TIME_EST)
		c->counters.time_estimated++;
}

/* Count the frames a gap in the driver's sequence says were lost. */
static void account_sequence(struct bb_v4l2_capture *c, uint32_t seq)
{
	if (c->have_seq && seq != c->last_seq + 1) {
		/* Sequence restarts (seq <= last) are not drops. */
		if ((int32_t)(seq - c->last_seq) > 1)
			c->counters.drops += seq - c->last_seq - 1;
	}
	c->have_seq = 1;
	c->last_seq = seq;
	if (c->seq_base + seq + 1 > c->next_hdr_seq)
		c->next_hdr_seq = c->seq_base + seq + 1;
}

int bb_v4l2_capture_dequeue(struct bb_v4l2_capture *c, int timeout_ms, struct bb_camera_frame *out)
{
	struct pollfd pfd;
	int ret, poll_err = 0;

	if (!c || !out)
		return -EINVAL;
	if (c->state == BB_V4L2_LOST)
		return -ENODEV;
	if (c->state != BB_V4L2_STREAMING)
		return -EINVAL;
	/* With no buffer queued vb2 reports POLLERR: that is the caller's doing. */
	if (c->n_held >= c->n_buf)
		return -EAGAIN;
	for (;;) {
		struct v4l2_buffer b = {.type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP};

		pfd = (struct pollfd){.fd = c->fd, .events = POLLIN};
		ret = c->io.poll(c->io.ctx, &pfd, 1, timeout_ms);
		if (ret < 0) {
			if (is_gone(ret))
				return go_lost(c, ret, "poll");
			set_err(c, "poll: %s", strerror(-ret));
			return ret;
		}
		if (ret == 0)
			return -EAGAIN;
		if (pfd.revents & POLLNVAL)
			return go_lost(c, -EBADF, "poll");
		poll_err = !!(pfd.revents & (POLLERR | POLLHUP));
		ret = xioctl(c, VIDIOC_DQBUF, &b);
		if (is_gone(ret) || (ret == -EAGAIN && poll_err))
			return go_lost(c, ret, "VIDIOC_DQBUF");
		if (ret == -EAGAIN)
			return -EAGAIN;
		if (ret < 0) {
			set_err(c, "VIDIOC_DQBUF: %s", strerror(-ret));
			return ret;
		}
		if (b.index >= c->n_buf) {
			set_err(c, "VIDIOC_DQBUF returned buffer %u of %u", b.index, c->n_buf);
			return -EPROTO;
		}
		account_sequence(c, b.sequence);
		if (b.flags & V4L2_BUF_FLAG_ERROR) {
			/* Corrupt data (USB packet loss): give it straight back. */
			c->counters.errors++;
			ret = xioctl(c, VIDIOC_QBUF, &b);
			if (is_gone(ret))
				return go_lost(c, ret, "VIDIOC_QBUF");
			timeout_ms = 0;
			continue;
		}
		c->buf[b.index].held = 1;
		c->n_held++;
		fill_frame(c, &b, out);
		c->counters.frames++;
		return (int)b.index;
	}
}

int bb_v4l2_capture_fd(const struct bb_v4l2_capture *c)
{
	return c ? c->fd : -1;
}

int bb_v4l2_capture_release(struct bb_v4l2_capture *c, uint32_t index)
{
	struct buffer *buf;
	int ret;

	if (!c || index >= c->n_buf || !c->buf[index].held)
		return -EINVAL;
	buf = &c->buf[index];
	buf->held = 0;
	c->n_held--;
	if (c->state != BB_V4L2_STREAMING) {
		/* Stopped or lost under the caller: the mapping was left for it. */
		if (buf->cpu && c->fd < 0) {
			c->io.munmap(c->io.ctx, buf->cpu, buf->length);
			buf->cpu = NULL;
		}
		if (!c->n_held && c->fd < 0)
			c->n_buf = 0;
		return 0;
	}
	struct v4l2_buffer b = {.index = index, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE, .memory = V4L2_MEMORY_MMAP};

	ret = xioctl(c, VIDIOC_QBUF, &b);
	if (is_gone(ret))
		return go_lost(c, ret, "VIDIOC_QBUF");
	if (ret < 0) {
		set_err(c, "VIDIOC_QBUF %u: %s", index, strerror(-ret));
		return ret;
	}
	return 0;
}

void bb_v4l2_capture_stop(struct bb_v4l2_capture *c)
{
	if (!c)
		return;
	teardown(c, c->state != BB_V4L2_LOST);
	c->state = BB_V4L2_CLOSED;
}

int bb_v4l2_capture_recover(struct bb_v4l2_capture *c, uint64_t now_ns)
{
	int ret;

	if (!c || c->state != BB_V4L2_LOST)
		return -EINVAL;
	if (now_ns < c->retry_ns)
		return -EAGAIN;
	if (c->n_held)
		return -EBUSY;
	ret = bb_v4l2_capture_open(c);
	if (ret == 0) {
		ret = bb_v4l2_capture_start(c);
		if (ret < 0) {
			teardown(c, 1);
			c->state = BB_V4L2_LOST;
		}
	}
	if (ret < 0) {
		c->state = BB_V4L2_LOST;
		c->retry_ns = now_ns + c->retry_interval_ns;
		c->retry_interval_ns *= 2;
		if (c->retry_interval_ns > BB_V4L2_RETRY_MAX_NS)
			c->retry_interval_ns = BB_V4L2_RETRY_MAX_NS;
		return ret;
	}
	c->counters.reopened++;
	c->retry_interval_ns = BB_V4L2_RETRY_MIN_NS;
	return 0;
}

uint64_t bb_v4l2_capture_next_retry_ns(const struct bb_v4l2_capture *c)
{
	return c && c->state == BB_V4L2_LOST ? c->retry_ns : 0;
}

enum bb_v4l2_state bb_v4l2_capture_state(const struct bb_v4l2_capture *c)
{
	return c ? c->state : BB_V4L2_CLOSED;
}

const struct bb_v4l2_negotiated *bb_v4l2_capture_negotiated(const struct bb_v4l2_capture *c)
{
	return &c->neg;
}

const struct bb_v4l2_counters *bb_v4l2_capture_counters(const struct bb_v4l2_capture *c)
{
	return &c->counters;
}

const char *bb_v4l2_capture_error(const struct bb_v4l2_capture *c)
{
	return c ? c->err : "";
}

void bb_v4l2_capture_free(struct bb_v4l2_capture *c)
{
	if (!c)
		return;
	bb_v4l2_capture_stop(c);
	/* Frames still held at free: unmap them too, nobody can release now. */
	for (uint32_t i = 0; i < c->n_buf; i++)
		if (c->buf[i].cpu)
			c->io.munmap(c->io.ctx, c->buf[i].cpu, c->buf[i].length);
	free(c);
}
