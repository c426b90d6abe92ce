/* SPDX-License-Identifier: MIT */
/* Shared between v4l2.c and v4l2_enum.c; not installed. */
#ifndef BB_V4L2_INTERNAL_H
#define BB_V4L2_INTERNAL_H

#include <bb/v4l2_capture.h>

#include <linux/videodev2.h>

/*
 * VIDIOC_QUERYCAP into *cap and the node's own capabilities into
 * *device_caps. Returns 0, -ENOMSG (not single-planar capture with
 * streaming I/O) or the ioctl's -errno.
 */
int bb_v4l2_query_caps(const struct bb_v4l2_io *io, int fd, struct v4l2_capability *cap, uint32_t *device_caps);

#endif /* BB_V4L2_INTERNAL_H */
