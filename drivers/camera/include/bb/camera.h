/* SPDX-License-Identifier: MIT */
/*
 * bb/camera.h - what every camera back end hands out: a struct bb_frame plus
 * the few facts the recorder and the timing code need beside it.
 *
 * Timestamps are CLOCK_MONOTONIC ns (docs/CAMERA.md, "Timestamps"):
 *   t_exposure_start_ns  start of exposure of the first row
 *   frame.hdr.t_meas_ns  exposure midpoint of the first row
 *                        (t_exposure_start_ns + exposure / 2), the time of
 *                        validity used by fusion and written to recordings
 *   frame.hdr.t_rx_ns    when the driver dequeued the buffer
 * Rolling-shutter row skew is not folded in: row r was exposed about
 * r / height * frame time later than row 0.
 */
#ifndef BB_CAMERA_H
#define BB_CAMERA_H

#include <bb/sample.h>

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BB_CAMERA_FOURCC(a, b, c, d) \
	((uint32_t)(uint8_t)(a) | ((uint32_t)(uint8_t)(b) << 8) | \
	 ((uint32_t)(uint8_t)(c) << 16) | ((uint32_t)(uint8_t)(d) << 24))

/* The V4L2 fourcc values (also DRM's for YUYV and NV12). */
#define BB_CAMERA_FOURCC_YUYV BB_CAMERA_FOURCC('Y', 'U', 'Y', 'V') /* packed 4:2:2, Y0 U Y1 V */
#define BB_CAMERA_FOURCC_NV12 BB_CAMERA_FOURCC('N', 'V', '1', '2') /* Y plane, then interleaved U V at 2x2 */
#define BB_CAMERA_FOURCC_MJPG BB_CAMERA_FOURCC('M', 'J', 'P', 'G') /* one JPEG image per buffer */
#define BB_CAMERA_FOURCC_RGB3 BB_CAMERA_FOURCC('R', 'G', 'B', '3') /* packed R G B, 8 bits each */

struct bb_camera_frame {
	struct bb_frame frame;
	uint64_t t_exposure_start_ns; /* CLOCK_MONOTONIC, first row */
	uint32_t buffer_index;        /* give it back with the back end's release call */
	uint32_t uv_offset;           /* NV12: bytes from frame.cpu to the UV plane; 0 otherwise */
	uint32_t uv_stride;           /* NV12: bytes per line of the UV plane; 0 otherwise */
};

/* "YUYV" for a fourcc, into buf (at least 5 bytes); returns buf. */
const char *bb_camera_fourcc_str(uint32_t fourcc, char *buf);

#ifdef __cplusplus
}
#endif

#endif /* BB_CAMERA_H */
