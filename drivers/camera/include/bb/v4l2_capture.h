/* SPDX-License-Identifier: MIT */
/*
 * bb/v4l2_capture.h - V4L2 video capture (single-planar, mmap buffers,
 * optional DMABUF export) and device enumeration for `bridgebox probe`.
 *
 * All device access goes through struct bb_v4l2_io, so a test double can
 * play a whole device at the ioctl level (tests/unit/camera). Pass NULL for
 * the libc calls.
 *
 * The driver never sleeps and never retries on its own: the caller polls
 * with its own timeout and, after the device is lost, calls
 * bb_v4l2_capture_recover() with its own clock; the backoff schedule is
 * kept here but driven by the caller's time.
 *
 * Not thread-safe: one capture thread owns a struct bb_v4l2_capture.
 * Timestamps: CLOCK_MONOTONIC ns (see bb/camera.h and docs/CAMERA.md).
 */
#ifndef BB_V4L2_CAPTURE_H
#define BB_V4L2_CAPTURE_H

#include <bb/camera.h>

#include <poll.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>
#include <time.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The system-call boundary. Every op returns >= 0 or a negative errno (the
 * default ops translate -1/errno); ioctl retries EINTR itself. clock_ns reads
 * a clock (CLOCK_MONOTONIC or CLOCK_REALTIME) so tests can inject time into
 * the timestamp checks. ctx is passed back unchanged.
 */
struct bb_v4l2_io {
	int (*open)(void *ctx, const char *path, int flags);
	int (*close)(void *ctx, int fd);
	int (*ioctl)(void *ctx, int fd, unsigned long request, void *arg);
	int (*mmap)(void *ctx, int fd, size_t length, off_t offset, void **out);
	int (*munmap)(void *ctx, void *addr, size_t length);
	int (*poll)(void *ctx, struct pollfd *fds, nfds_t nfds, int timeout_ms);
	uint64_t (*clock_ns)(void *ctx, clockid_t clock);
	void *ctx;
};

/* The libc calls (open(2), ioctl(2), mmap(2), poll(2), clock_gettime(2)). */
const struct bb_v4l2_io *bb_v4l2_io_default(void);

/* ---- Enumeration ---------------------------------------------------- */

#define BB_V4L2_MAX_FORMATS 16
#define BB_V4L2_MAX_SIZES 24
#define BB_V4L2_MAX_INTERVALS 8

/* How the sizes or intervals of a format are given (V4L2_FRMSIZE_TYPE_*). */
enum bb_v4l2_range_type {
	BB_V4L2_DISCRETE = 1,   /* a list */
	BB_V4L2_CONTINUOUS = 2, /* [0] = min, [1] = max, any value between */
	BB_V4L2_STEPWISE = 3,   /* [0] = min, [1] = max, [2] = step */
};

struct bb_v4l2_interval {
	uint32_t num, den; /* frame time in s = num / den */
};

struct bb_v4l2_frame_size {
	uint32_t width_px, height_px;
	uint32_t interval_type;  /* enum bb_v4l2_range_type; 0: not enumerated */
	uint32_t n_intervals;
	struct bb_v4l2_interval intervals[BB_V4L2_MAX_INTERVALS];
};

struct bb_v4l2_format_info {
	uint32_t fourcc;
	uint32_t flags;          /* V4L2_FMT_FLAG_* (compressed, emulated) */
	char description[32];
	uint32_t size_type;      /* enum bb_v4l2_range_type; 0: not enumerated */
	uint32_t n_sizes;
	struct bb_v4l2_frame_size sizes[BB_V4L2_MAX_SIZES];
};

struct bb_v4l2_device_info {
	char path[64];
	char driver[16];
	char card[32];
	char bus_info[32];
	uint32_t device_caps;    /* V4L2_CAP_* of this node */
	uint32_t n_formats;
	uint32_t truncated;      /* non-zero: a list was longer than the arrays */
	struct bb_v4l2_format_info formats[BB_V4L2_MAX_FORMATS];
};

/*
 * Query one node: QUERYCAP, then ENUM_FMT, ENUM_FRAMESIZES and
 * ENUM_FRAMEINTERVALS for video capture.
 * Returns 0, or -ENOMSG (not a single-planar video capture device with
 * streaming I/O: metadata nodes, M2M, output), or the -errno of open/ioctl.
 */
int bb_v4l2_enumerate(const char *path, struct bb_v4l2_device_info *out, const struct bb_v4l2_io *io);

/*
 * Enumerate every capture node named video<N> in dev_dir (NULL: "/dev"),
 * in ascending N, into out[0..max). Nodes that are not capture devices or
 * that cannot be opened are skipped.
 * Returns the number of devices found (0 with no cameras; may exceed max,
 * only max are filled), or -EINVAL, or the -errno of opendir (other than
 * -ENOENT, which means no devices).
 */
int bb_v4l2_list_devices(struct bb_v4l2_device_info *out, size_t max, const char *dev_dir,
			 const struct bb_v4l2_io *io);

/* ---- Capture -------------------------------------------------------- */

#define BB_V4L2_DEFAULT_BUFFERS 4

struct bb_v4l2_config {
	uint32_t width_px, height_px;
	uint32_t fourcc;          /* BB_CAMERA_FOURCC_YUYV, _NV12 or _MJPG */
	double fps_hz;            /* 0: leave the driver's rate */
	uint32_t buffer_count;    /* 0: BB_V4L2_DEFAULT_BUFFERS */
	uint32_t exposure_us;     /* known fixed exposure; 0: read the exposure control */
	uint16_t source;          /* copied into frame.hdr.source */
	uint8_t no_dmabuf;        /* non-zero: do not try VIDIOC_EXPBUF */
};

/* What the driver actually agreed to. */
struct bb_v4l2_negotiated {
	uint32_t width_px, height_px;
	uint32_t fourcc;
	uint32_t bytesperline;
	uint32_t sizeimage;
	struct bb_v4l2_interval interval; /* {0, 0}: the driver does not report it */
	uint32_t buffer_count;
	uint8_t dmabuf;           /* the buffers were exported as DMABUF fds */
	uint8_t size_changed;     /* the driver picked another size than asked */
	uint8_t rate_changed;     /* ... or another frame rate */
};

enum bb_v4l2_state {
	BB_V4L2_CLOSED = 0,    /* created, or stopped */
	BB_V4L2_READY = 1,     /* opened, negotiated, buffers mapped */
	BB_V4L2_STREAMING = 2,
	BB_V4L2_LOST = 3,      /* the device went away; see bb_v4l2_capture_recover() */
};

struct bb_v4l2_counters {
	uint64_t frames;           /* frames handed out */
	uint64_t drops;            /* frames missing from the buffer sequence */
	uint64_t errors;           /* buffers the driver flagged V4L2_BUF_FLAG_ERROR (requeued) */
	uint64_t lost;             /* times the device went away */
	uint64_t reopened;         /* successful recoveries */
	uint64_t time_estimated;   /* frames with BB_SAMPLE_TIME_EST */
};

struct bb_v4l2_capture;

/*
 * Create a capture object for path (no device access yet). cfg and io are
 * copied (io NULL: the libc calls).
 * Returns 0, or -EINVAL (bad config), -ENOMEM.
 */
int bb_v4l2_capture_new(struct bb_v4l2_capture **out, const char *path, const struct bb_v4l2_config *cfg,
			const struct bb_v4l2_io *io);

/*
 * Open the node, check it can capture, negotiate the format (S_FMT, S_PARM),
 * request and map the buffers (REQBUFS, QUERYBUF, mmap) and export them
 * (EXPBUF; a failure there only disables DMABUF). State becomes READY.
 * On failure everything is undone and bb_v4l2_capture_error() says why.
 * Returns 0, or:
 *   -ENOMSG  not a streaming capture device, or the pixel format is not offered
 *   -ENOMEM  the driver granted fewer than 2 buffers
 *   -EBUSY   not CLOSED (or another process streams from the device)
 *   -errno   of open/ioctl/mmap (-ENOENT, -EACCES, -ENODEV, ...)
 */
int bb_v4l2_capture_open(struct bb_v4l2_capture *cap);

/* Queue every buffer and STREAMON. READY -> STREAMING. 0 or -errno. */
int bb_v4l2_capture_start(struct bb_v4l2_capture *cap);

/*
 * Wait up to timeout_ms (0: do not wait) for a frame and dequeue it. The
 * frame stays valid until bb_v4l2_capture_release(cap, out->buffer_index).
 * Returns the buffer index (>= 0), or:
 *   -EAGAIN  no frame within the timeout, or every buffer is held by the caller
 *   -ENODEV  the device went away: state is LOST (counted); recover later
 *   -EINVAL  not STREAMING
 *   -errno   another DQBUF/poll error
 */
int bb_v4l2_capture_dequeue(struct bb_v4l2_capture *cap, int timeout_ms, struct bb_camera_frame *out);

/* The fd to poll for POLLIN in the caller's own loop (-1 if not open). */
int bb_v4l2_capture_fd(const struct bb_v4l2_capture *cap);

/*
 * Give a dequeued buffer back (QBUF). In the LOST state the buffer is only
 * unmapped. Returns 0, -EINVAL (not a held buffer), -ENODEV (lost now).
 */
int bb_v4l2_capture_release(struct bb_v4l2_capture *cap, uint32_t index);

/* STREAMOFF, unmap, free the buffers and close. Any state -> CLOSED. */
void bb_v4l2_capture_stop(struct bb_v4l2_capture *cap);

/*
 * In the LOST state: if now_ns (the caller's CLOCK_MONOTONIC) has reached the
 * next retry time, try open + start once. The retry interval starts at
 * BB_V4L2_RETRY_MIN_NS and doubles after each failure up to
 * BB_V4L2_RETRY_MAX_NS. Returns 0 (STREAMING again; counted), -EAGAIN (not
 * yet due), -EBUSY (the caller still holds frames of the lost stream), -EINVAL
 * (not LOST), or the error of the failed attempt (still LOST).
 */
#define BB_V4L2_RETRY_MIN_NS 250000000ULL
#define BB_V4L2_RETRY_MAX_NS 8000000000ULL
int bb_v4l2_capture_recover(struct bb_v4l2_capture *cap, uint64_t now_ns);

/* CLOCK_MONOTONIC ns of the next recovery attempt (LOST only). */
uint64_t bb_v4l2_capture_next_retry_ns(const struct bb_v4l2_capture *cap);

enum bb_v4l2_state bb_v4l2_capture_state(const struct bb_v4l2_capture *cap);
const struct bb_v4l2_negotiated *bb_v4l2_capture_negotiated(const struct bb_v4l2_capture *cap);
const struct bb_v4l2_counters *bb_v4l2_capture_counters(const struct bb_v4l2_capture *cap);

/* Why the last call failed, or what negotiation changed; "" if nothing. */
const char *bb_v4l2_capture_error(const struct bb_v4l2_capture *cap);

/* Stops if needed and frees. NULL is fine. */
void bb_v4l2_capture_free(struct bb_v4l2_capture *cap);

/* ---- Timestamp rules (pure; exposed for tests) ---------------------- */

struct bb_v4l2_clock_sample {
	uint64_t mono_ns;  /* CLOCK_MONOTONIC */
	uint64_t real_ns;  /* CLOCK_REALTIME, read right after mono_ns */
};

struct bb_v4l2_frame_time {
	uint64_t t_exposure_start_ns;
	uint64_t t_meas_ns;
	uint16_t flags;     /* BB_SAMPLE_TIME_EST or 0 */
};

/*
 * Map one dequeued buffer's timestamp to CLOCK_MONOTONIC exposure times.
 * buf_flags: v4l2_buffer.flags; ts_ns: v4l2_buffer.timestamp in ns;
 * now: clocks read right after DQBUF (now.mono_ns is t_rx_ns);
 * frame_ns: the frame interval (0 unknown); exposure_ns (0 unknown).
 * Rules (docs/CAMERA.md): a MONOTONIC timestamp is used as is; an UNKNOWN
 * or COPY one is taken as whichever of MONOTONIC and REALTIME it is nearer
 * to now, converted, and flagged estimated; a zero timestamp or one later
 * than now or more than 1 s older falls back to t_rx and is flagged. An EOF
 * timestamp is moved back by frame_ns + exposure_ns to the exposure start;
 * SOE is the exposure start. t_meas = exposure start + exposure_ns / 2.
 */
void bb_v4l2_buffer_time(uint32_t buf_flags, uint64_t ts_ns, const struct bb_v4l2_clock_sample *now,
			uint64_t frame_ns, uint64_t exposure_ns, struct bb_v4l2_frame_time *out);

#ifdef __cplusplus
}
#endif

#endif /* BB_V4L2_CAPTURE_H */
