// SPDX-License-Identifier: MIT
// The sea horizon as an attitude measurement (docs/VISION.md, "The
// horizon"): finds the sea-sky line in one RGB frame and returns the local
// down vector in camera axes, roll and pitch with an honest 1-sigma.
//
// How: the frame is cut into vertical strips (column_step_px wide); each
// strip's mean luminance profile, at half the vertical resolution, gives one
// edge per strip: the first sharp step from the top of the search band (so
// that every object standing on the sea, a shore, a ship or a buoy, puts its
// edge ABOVE the horizon, never below). Edge points are undistorted into
// unit rays r with the camera model; the horizon is the cone of rays at the
// dip angle delta below the local horizontal, d . r = sin(delta) for the
// unit down vector d, so the fit is in ray space (with distortion the line
// is not straight in pixels): RANSAC from pairs of rays, then Gauss-Newton
// on the inliers' vertical pixel residuals. A second consistent line found
// below the first replaces it (the first was then a shore or hull top).
//
// Pure: no I/O, no clock, no allocation beyond the call's own vectors; the
// RANSAC draws come from a fixed seed (same frame, same result).
#pragma once

#include <bb/core/camera_model.h>

#include <Eigen/Core>

#include <cstdint>

namespace bb::vision {

// The fused attitude's prediction: narrows the search to a band around the
// horizon it implies.
struct HorizonPrior {
	Eigen::Vector3d down_c{0, 1, 0}; // predicted local down, camera axes (unit)
	double sigma_rad = 0.02;         // 1-sigma of its direction (tilt about any axis)
};

struct HorizonParams {
	// The mean-sea sphere: the dip is acos(R' / (R' + h)) with the
	// effective radius R' = R / (1 - k). 6371000 m is the radius the
	// simulator's Environment draws by default (WGS-84's mean radius is
	// 6371008.8 m; the Gaussian radius at any latitude is within 0.5 % of
	// it, 0.25 % of the dip). k = 0: the simulator draws the geometric
	// horizon. At sea k is about 0.13 on average (docs/VISION.md).
	double earth_radius_m = 6371000;
	double refraction_k = 0;
	// Sampling: strip width (full-resolution columns per edge point).
	int column_step_px = 8;
	// Search band around a prior: +- (band_sigmas * sigma + margin).
	double band_sigmas = 4;
	double band_margin_px = 10;
	// Rows left out at the top and bottom of the frame (vignetting, text).
	int border_px = 4;
	// An edge: a step of at least this many grey levels (0-255, luminance
	// (R + 2G + B) / 4) over 3 half-resolution rows either side ...
	double min_contrast = 6;
	// ... at least this share of the strip's strongest step (so that weak
	// sky texture above the horizon does not count as the first edge) ...
	double min_relative_contrast = 0.35;
	// ... and sharp: most of the step within two half-resolution rows
	// (a haze ramp is not a horizon).
	double min_sharpness = 0.6;
	// Fit: inlier gate on the vertical residual, full-resolution pixels.
	double gate_px = 1.5;
	// Residuals of neighbouring inliers that differ by more than this
	// split the line (a shore top beside the horizon: a step).
	double jump_px = 1.0;
	int ransac_iterations = 150;
	uint32_t ransac_seed = 1;
	// Acceptance: inliers over the sampled strips, their span across the
	// image width, their count, and the RMS residual.
	double min_inlier_frac = 0.25;
	double min_span_frac = 0.3;
	int min_inliers = 12;
	double max_residual_px = 1.2;
	// Noise model of the sigma: the residual scatter inflated for strips
	// that are not independent (wave texture correlates neighbours) and a
	// floor per edge point for pixel quantisation and the sea's texture at
	// the line; plus an absolute floor on the angles (bias of the edge
	// locator against the geometric line, the dip's own uncertainty).
	double correlated_strips = 4;
	double point_floor_px = 0.25;
	double angle_floor_px = 0.8; // pitch; roll gets it over the span
};

struct HorizonResult {
	bool found = false;
	const char *reason = "not run"; // "ok", or why not (a static string)
	Eigen::Vector3d down_c{0, 1, 0}; // unit local down in camera axes
	// Depression of the optical axis below the local horizontal (positive
	// looking down): asin(down_c.z()); roll: atan2(-down_c.x(), down_c.y()).
	double pitch_rad = 0, roll_rad = 0;
	double sigma_pitch_rad = 0, sigma_roll_rad = 0;
	int inliers = 0;        // edge points on the fitted line
	int strips = 0;         // strips searched
	double span_frac = 0;   // horizontal extent of the inliers / image width
	double residual_px = 0; // RMS vertical residual of the inliers
	double dip_rad = 0;     // the dip used
	// The fitted horizon where it crosses the image (for an overlay line;
	// with distortion the line is curved between them).
	Eigen::Vector2d a_px{0, 0}, b_px{0, 0};
};

// The dip of the sea horizon below the local horizontal for an eye
// camera_height_m above the mean-sea sphere (0 for heights <= 0).
double horizonDip_rad(double camera_height_m, double earth_radius_m, double refraction_k);

// Finds the horizon in an 8-bit RGB frame (row-major, no padding) taken with
// `cam` (its size must be width_px x height_px) at camera_height_m above
// the sea. prior: nullptr searches the whole frame.
// Returns 0 with *out filled ("not found" is out->found = false with its
// reason), or -EINVAL: null rgb or out, a size that does not match the
// camera or is outside 64 x 32 .. 16384 x 16384, a camera whose focal
// lengths are not positive or whose intrinsics are not finite, a height
// outside (0, 2000] m, a bad prior
// (not unit within 1e-3, sigma not in (0, 0.5] rad) or params out of range.
int detectHorizon(const uint8_t *rgb, int width_px, int height_px, const CameraModel &cam, double camera_height_m,
		  const HorizonPrior *prior, const HorizonParams &p, HorizonResult *out);

} // namespace bb::vision
