/* SPDX-License-Identifier: MIT */
/*
 * bb/libcamera_capture.h - the libcamera back end (Raspberry Pi CSI cameras
 * and anything else with a libcamera pipeline handler), behind a C interface
 * shaped like bb/v4l2_capture.h. libcamera is a C++ API, so the
 * implementation (libcamera_source.cpp) is C++17; callers only see C.
 *
 * One libcamera CameraManager exists per process (libcamera allows no
 * more); it is started on first use and stopped when the last user is gone.
 *
 * Threads: libcamera completes requests on its own thread; they are queued
 * and an eventfd is signalled. Everything here is called from one capture
 * thread. Timestamps are CLOCK_MONOTONIC ns (see bb/camera.h).
 */
#ifndef BB_LIBCAMERA_CAPTURE_H
#define BB_LIBCAMERA_CAPTURE_H

#include <bb/camera.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct bb_libcamera_info {
	char id[160];    /* libcamera's camera id, e.g. "/base/soc/i2c0mux/i2c@1/imx708@1a" */
	char model[64];  /* properties::Model, "" if unknown */
};

/*
 * Start the camera manager and list its cameras into out[0..max).
 * Returns the number of cameras (0 on a machine without any; may exceed
 * max), or -EINVAL, or the -errno of CameraManager::start().
 */
int bb_libcamera_list(struct bb_libcamera_info *out, size_t max);

struct bb_libcamera_config {
	uint32_t width_px, height_px;
	uint32_t fourcc;        /* BB_CAMERA_FOURCC_YUYV or _NV12 */
	double fps_hz;          /* 0: the pipeline's default; else FrameDurationLimits */
	uint32_t buffer_count;  /* 0: 4 */
	uint16_t source;        /* copied into frame.hdr.source */
	uint8_t viewfinder;     /* non-zero: StreamRole::Viewfinder, else VideoRecording */
};

struct bb_libcamera_counters {
	uint64_t frames;    /* frames handed out */
	uint64_t drops;     /* gaps in FrameMetadata::sequence */
	uint64_t errors;    /* requests completed with an error or a failed buffer */
	uint64_t time_estimated; /* frames with BB_SAMPLE_TIME_EST */
};

struct bb_libcamera;

/*
 * Acquire camera id ("" or NULL: the first camera), configure one stream at
 * the size and format asked (the pipeline may adjust the size: see
 * bb_libcamera_format()), allocate the buffers and map them.
 * On failure *out is NULL and err (if not NULL) says why.
 * Returns 0, or:
 *   -ENODEV  no such camera (or no camera at all)
 *   -EBUSY   the camera is in use
 *   -ENOMSG  the pixel format cannot be produced
 *   -EINVAL  bad arguments, or the configuration is invalid
 *   -ENOMEM, or another -errno from libcamera
 */
int bb_libcamera_open(struct bb_libcamera **out, const char *id, const struct bb_libcamera_config *cfg,
		      char *err, size_t err_len);

/* What was configured. Any pointer may be NULL. */
void bb_libcamera_format(const struct bb_libcamera *cam, uint32_t *width_px, uint32_t *height_px,
			 uint32_t *stride, uint32_t *fourcc);

/* Queue every request and start streaming. 0 or -errno. */
int bb_libcamera_start(struct bb_libcamera *cam);

/* An eventfd that is readable (POLLIN) while completed frames wait. */
int bb_libcamera_fd(const struct bb_libcamera *cam);

/*
 * Wait up to timeout_ms (0: do not wait) for a completed frame.
 * Returns the buffer index (>= 0) to release, or -EAGAIN (none yet), -ENODEV
 * (the camera was disconnected: close, then open again later), -EINVAL.
 */
int bb_libcamera_dequeue(struct bb_libcamera *cam, int timeout_ms, struct bb_camera_frame *out);

/* Give a frame's buffer back (requeues its request). 0, -EINVAL or -errno. */
int bb_libcamera_release(struct bb_libcamera *cam, uint32_t index);

void bb_libcamera_stop(struct bb_libcamera *cam);
const struct bb_libcamera_counters *bb_libcamera_get_counters(const struct bb_libcamera *cam);
const char *bb_libcamera_error(const struct bb_libcamera *cam);

/* Stops, releases the camera and frees. NULL is fine. */
void bb_libcamera_close(struct bb_libcamera *cam);

#ifdef __cplusplus
}
#endif

#endif /* BB_LIBCAMERA_CAPTURE_H */
