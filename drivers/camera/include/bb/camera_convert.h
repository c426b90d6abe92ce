/* SPDX-License-Identifier: MIT */
/*
 * bb/camera_convert.h - YUV camera formats to packed RGB24, in scalar C.
 *
 * BT.601 "limited range" (Y 16..235, Cb/Cr 16..240), exactly the integer
 * arithmetic of OpenCV's cvtColor COLOR_YUV2RGB_YUYV and COLOR_YUV2RGB_NV12
 * (20-bit fixed-point coefficients, Y clamped at 16 from below, chroma taken
 * from the 2x1 / 2x2 block without interpolation), so results match OpenCV
 * to the bit on the scalar path (tests/unit/camera/test_convert.cpp).
 *
 * Output is R, G, B bytes, rgb_stride bytes per line. Widths must be even
 * (NV12 also needs an even height). No allocation; thread-safe.
 *
 * Returns 0, or -EINVAL: a NULL pointer, an odd or zero size, or a stride
 * shorter than a line.
 */
#ifndef BB_CAMERA_CONVERT_H
#define BB_CAMERA_CONVERT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

int bb_camera_yuyv_to_rgb24(const uint8_t *yuyv, uint32_t yuyv_stride, uint32_t width_px,
			    uint32_t height_px, uint8_t *rgb, uint32_t rgb_stride);

/* y: the Y plane; uv: the interleaved Cb Cr plane at half size in both axes. */
int bb_camera_nv12_to_rgb24(const uint8_t *y, uint32_t y_stride, const uint8_t *uv, uint32_t uv_stride,
			    uint32_t width_px, uint32_t height_px, uint8_t *rgb, uint32_t rgb_stride);

#ifdef __cplusplus
}
#endif

#endif /* BB_CAMERA_CONVERT_H */
