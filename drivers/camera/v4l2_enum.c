// SPDX-License-Identifier: MIT
// What a V4L2 node offers, for `bridgebox probe`: QUERYCAP, then every
// format, size and frame interval of video capture.
#define _GNU_SOURCE
#include <bb/v4l2_capture.h>

#include "v4l2_internal.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void copy_str(char *dst, size_t n, const __u8 *src, size_t src_n)
{
	size_t len = strnlen((const char *)src, src_n);

	if (len >= n)
		len = n - 1;
	memcpy(dst, src, len);
	dst[len] = '\0';
}

static void enum_intervals(const struct bb_v4l2_io *io, int fd, uint32_t fourcc, struct bb_v4l2_frame_size *s,
			   uint32_t *truncated)
{
	for (uint32_t i = 0;; i++) {
		struct v4l2_frmivalenum iv = {
			.index = i, .pixel_format = fourcc, .width = s->width_px, .height = s->height_px,
		};

		if (io->ioctl(io->ctx, fd, VIDIOC_ENUM_FRAMEINTERVALS, &iv) < 0)
			break; /* -EINVAL ends the list; other errors: nothing more to say */
		if (iv.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
			s->interval_type = BB_V4L2_DISCRETE;
			if (s->n_intervals == BB_V4L2_MAX_INTERVALS) {
				*truncated = 1;
				break;
			}
			s->intervals[s->n_intervals].num = iv.discrete.numerator;
			s->intervals[s->n_intervals].den = iv.discrete.denominator;
			s->n_intervals++;
			continue;
		}
		/* Continuous or stepwise: one entry describes the whole range. */
		s->interval_type = iv.type == V4L2_FRMIVAL_TYPE_CONTINUOUS ? BB_V4L2_CONTINUOUS : BB_V4L2_STEPWISE;
		s->intervals[0] = (struct bb_v4l2_interval){iv.stepwise.min.numerator, iv.stepwise.min.denominator};
		s->intervals[1] = (struct bb_v4l2_interval){iv.stepwise.max.numerator, iv.stepwise.max.denominator};
		s->intervals[2] = (struct bb_v4l2_interval){iv.stepwise.step.numerator, iv.stepwise.step.denominator};
		s->n_intervals = 3;
		break;
	}
}

static void enum_sizes(const struct bb_v4l2_io *io, int fd, struct bb_v4l2_format_info *f, uint32_t *truncated)
{
	for (uint32_t i = 0;; i++) {
		struct v4l2_frmsizeenum fs = {.index = i, .pixel_format = f->fourcc};
		struct bb_v4l2_frame_size *s;

		if (io->ioctl(io->ctx, fd, VIDIOC_ENUM_FRAMESIZES, &fs) < 0)
			break;
		if (fs.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
			f->size_type = BB_V4L2_DISCRETE;
			if (f->n_sizes == BB_V4L2_MAX_SIZES) {
				*truncated = 1;
				break;
			}
			s = &f->sizes[f->n_sizes++];
			s->width_px = fs.discrete.width;
			s->height_px = fs.discrete.height;
			enum_intervals(io, fd, f->fourcc, s, truncated);
			continue;
		}
		/* Min, max and step; intervals are listed at the maximum size. */
		f->size_type = fs.type == V4L2_FRMSIZE_TYPE_CONTINUOUS ? BB_V4L2_CONTINUOUS : BB_V4L2_STEPWISE;
		f->sizes[0].width_px = fs.stepwise.min_width;
		f->sizes[0].height_px = fs.stepwise.min_height;
		f->sizes[1].width_px = fs.stepwise.max_width;
		f->sizes[1].height_px = fs.stepwise.max_height;
		f->sizes[2].width_px = fs.stepwise.step_width;
		f->sizes[2].height_px = fs.stepwise.step_height;
		f->n_sizes = 3;
		enum_intervals(io, fd, f->fourcc, &f->sizes[1], truncated);
		break;
	}
}

int bb_v4l2_query_caps(const struct bb_v4l2_io *io, int fd, struct v4l2_capability *cap, uint32_t *device_caps)
{
	int ret;

	memset(cap, 0, sizeof(*cap));
	ret = io->ioctl(io->ctx, fd, VIDIOC_QUERYCAP, cap);
	if (ret < 0)
		return ret;
	/* capabilities covers every node of the device; device_caps this one. */
	*device_caps = (cap->capabilities & V4L2_CAP_DEVICE_CAPS) ? cap->device_caps : cap->capabilities;
	if (!(*device_caps & V4L2_CAP_VIDEO_CAPTURE) || !(*device_caps & V4L2_CAP_STREAMING))
		return -ENOMSG;
	return 0;
}

int bb_v4l2_enumerate(const char *path, struct bb_v4l2_device_info *out, const struct bb_v4l2_io *io)
{
	struct v4l2_capability cap;
	int fd, ret;

	if (!path || !out)
		return -EINVAL;
	if (!io)
		io = bb_v4l2_io_default();
	memset(out, 0, sizeof(*out));
	snprintf(out->path, sizeof(out->path), "%s", path);
	fd = io->open(io->ctx, path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0)
		return fd;
	ret = bb_v4l2_query_caps(io, fd, &cap, &out->device_caps);
	if (ret < 0 && ret != -ENOMSG)
		goto out;
	copy_str(out->driver, sizeof(out->driver), cap.driver, sizeof(cap.driver));
	copy_str(out->card, sizeof(out->card), cap.card, sizeof(cap.card));
	copy_str(out->bus_info, sizeof(out->bus_info), cap.bus_info, sizeof(cap.bus_info));
	if (ret < 0)
		goto out;
	for (uint32_t i = 0;; i++) {
		struct v4l2_fmtdesc fd_desc = {.index = i, .type = V4L2_BUF_TYPE_VIDEO_CAPTURE};
		struct bb_v4l2_format_info *f;

		if (io->ioctl(io->ctx, fd, VIDIOC_ENUM_FMT, &fd_desc) < 0)
			break;
		if (out->n_formats == BB_V4L2_MAX_FORMATS) {
			out->truncated = 1;
			break;
		}
		f = &out->formats[out->n_formats++];
		f->fourcc = fd_desc.pixelformat;
		f->flags = fd_desc.flags;
		copy_str(f->description, sizeof(f->description), fd_desc.description, sizeof(fd_desc.description));
		enum_sizes(io, fd, f, &out->truncated);
	}
out:
	io->close(io->ctx, fd);
	return ret;
}

static int video_index(const char *name)
{
	char *end;
	long n;

	if (strncmp(name, "video", 5) != 0 || !name[5])
		return -1;
	n = strtol(name + 5, &end, 10);
	return *end || n < 0 || n > 65535 ? -1 : (int)n;
}

static int cmp_int(const void *a, const void *b)
{
	return *(const int *)a - *(const int *)b;
}

int bb_v4l2_list_devices(struct bb_v4l2_device_info *out, size_t max, const char *dev_dir,
			 const struct bb_v4l2_io *io)
{
	int idx[256];
	size_t n_idx = 0;
	struct dirent *de;
	DIR *dir;
	int found = 0;

	if (!out && max)
		return -EINVAL;
	if (!dev_dir)
		dev_dir = "/dev";
	dir = opendir(dev_dir);
	if (!dir)
		return errno == ENOENT ? 0 : -errno;
	while ((de = readdir(dir)) && n_idx < sizeof(idx) / sizeof(idx[0])) {
		int n = video_index(de->d_name);

		if (n >= 0)
			idx[n_idx++] = n;
	}
	closedir(dir);
	qsort(idx, n_idx, sizeof(idx[0]), cmp_int);
	for (size_t i = 0; i < n_idx; i++) {
		struct bb_v4l2_device_info tmp;
		struct bb_v4l2_device_info *dst = (size_t)found < max ? &out[found] : &tmp;
		char path[64];

		snprintf(path, sizeof(path), "%s/video%d", dev_dir, idx[i]);
		if (bb_v4l2_enumerate(path, dst, io) == 0)
			found++;
	}
	return found;
}
