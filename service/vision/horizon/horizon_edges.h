// SPDX-License-Identifier: MIT
// Internal to bb_vision_horizon: the edge points of the horizon search, one
// per strip of columns, and the camera geometry that the band and the fit
// share (horizon_edges.cpp).
#pragma once

#include <bb/core/camera_model.h>
#include <bb/vision/horizon.h>

#include <Eigen/Geometry>

#include <vector>

namespace bb::vision::detail {

// Rows [y_lo, y_hi] (full resolution, inclusive) searched in one strip.
struct StripBand {
	int y_lo = 0, y_hi = -1;
};

struct EdgePoint {
	double u_px, v_px;  // full-resolution pixel, subpixel in v
	double contrast;    // |step| in grey levels
};

struct EdgeStats {
	int strips = 0;         // strips with a band of at least 16 rows
	int with_contrast = 0;  // strips with any step >= min_contrast
	int with_edge = 0;      // strips with a sharp edge that passed every test
};

// The first sharp edge from the top of each strip's band. bands has one
// entry per strip (strip k: columns [k * step, (k + 1) * step)).
void findEdges(const uint8_t *rgb, int width_px, int height_px, const std::vector<StripBand> &bands,
	       const HorizonParams &p, std::vector<EdgePoint> *edges, EdgeStats *stats);

// Points of the horizon cone {r : down . r = sin_dip} as pixels, in order
// from the left of the view to the right (those that project).
std::vector<Eigen::Vector2d> horizonPixels(const CameraModel &cam, const Eigen::Vector3d &down_c, double sin_dip,
					   int samples = 361);

} // namespace bb::vision::detail
