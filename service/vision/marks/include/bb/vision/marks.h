// SPDX-License-Identifier: MIT
// Buoys and beacons in the camera image (docs/VISION.md, "Marks"): colour
// detection of IALA marks (and of lights at night) so that tracks start
// without a click, global-nearest-neighbour association of detections to the
// charted marks' predicted pixels, and the dissertation's template tracker
// (tracker.h).
//
// Pure: an 8-bit RGB image in, detections out; no I/O, no clock, no
// configuration (the defaults below are the measured ones; the pipeline
// wires config later).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace bb::vision {

// The IALA colour schemes a detection is sorted into.
enum class MarkColour : uint8_t {
	kUnknown,     // lights whose colour was not clear; never a body
	kRed,         // lateral (port in region A, starboard in B)
	kGreen,       // lateral
	kYellow,      // special mark
	kBlackYellow, // cardinals
	kBlackRed,    // isolated danger
	kRedWhite,    // safe water
	kWhite,       // lights only
};

const char *markColourName(MarkColour c);

// Where to look. rows: the sea band [row_begin, row_end) from the predicted
// horizon (row_end <= row_begin: the whole frame). rois: predicted pixels of
// charted marks, searched with looser thresholds within gate_px.
struct MarkRoi {
	float u_px = 0, v_px = 0, gate_px = 20;
};

struct MarkSearch {
	int row_begin = 0, row_end = 0;
	std::vector<MarkRoi> rois;
};

struct MarkParams {
	// Background: the image shrunk by this factor, median-filtered over
	// bg_median_cells cells (odd): the local sea/sky colour of each pixel.
	int bg_shrink = 8;
	int bg_median_cells = 7;
	// A pixel is a candidate when its contrast against the background
	// exceeds max(min_contrast, noise_factor x the noise_quantile quantile
	// of the contrast in its strip of 16 rows): fixed floors alone fail on a
	// rough or glittering sea. The median, not a high quantile: a big mark
	// must not raise its own strip's threshold.
	float min_contrast = 28;
	float noise_factor = 3.5f;
	float noise_quantile = 0.5f;
	float roi_factor = 0.6f; // thresholds inside a charted ROI
	int min_pixels = 3;
	// A component this tall or taller is grown again against the
	// background of a ring around it, at refine_factor x the threshold
	// (a big mark biases the shrunk background).
	int refine_min_px = 6;
	float refine_factor = 1.2f;
	int max_pixels = 40000;
	// width / height (+1 px) of a mark with its topmark: every IALA body is
	// about as tall as wide or taller; ships, shores and glints are wider.
	float max_aspect = 1.3f;
	float min_solidity = 0.3f; // pixels / box area
	float min_colour_share = 0.3f; // of the body's pixels in the winning colour
	// Lights: brighter than the background by light_contrast, on a dark
	// background (night), at most max_light_px pixels.
	float light_contrast = 60;
	float light_max_background = 70;
	int max_light_px = 400;
	// 1-sigma of the centre: sigma_floor_px + sigma_per_height x the body's
	// height in px (the topmark cut and the lit/shaded sides scale with it)
	// + sigma_blur_px / sqrt(pixels) (few pixels, sampling) +
	// sigma_low_contrast x height / score (at low contrast, in haze, a band
	// may be lost); measured by `bridgebox vision-eval marks`.
	float sigma_floor_px = 0.3f;
	float sigma_per_height = 0.02f;
	float sigma_blur_px = 0.8f;
	float sigma_low_contrast = 0.15f;
};

struct MarkDetection {
	float u_px = 0, v_px = 0; // centroid of the body (the lit blob for a light)
	float sigma_px = 1;       // 1-sigma of that centre, each axis
	cv::Rect box_px;          // the body's box (mast and topmark cut off where seen)
	MarkColour colour = MarkColour::kUnknown;
	bool light = false;
	float score = 0;          // mean contrast / threshold (>= 1)
	int pixels = 0;           // body pixels (light pixels for a light)
};

// Finds marks in one frame (rgb: width_px x height_px x 3, row-major, no
// padding). *out is replaced; detections are sorted by score, best first.
// Returns the number of detections, or -EINVAL (null pointers, size out of
// 16..8192, a band outside the image, gate_px <= 0, bad params).
int detectMarks(const uint8_t *rgb, int width_px, int height_px, const MarkSearch &search, const MarkParams &p,
		std::vector<MarkDetection> *out);

// Association ------------------------------------------------------------

struct MarkTarget {
	int id = 0;
	float u_px = 0, v_px = 0;
	float cov_px2[3] = {25, 0, 25}; // predicted covariance: uu, uv, vv (px^2)
	MarkColour colour = MarkColour::kUnknown; // expected; kUnknown: any
	float range_m = 0;
};

struct AssociationParams {
	float gate_chi2 = 9.21f;  // 2 dof, 99 %
	float ambiguity_ratio = 1.5f; // a second candidate within this cost ratio: ambiguous
};

struct MarkPair {
	int target_id;
	int detection; // index into the detections
	float chi2;
};

struct AssociationResult {
	std::vector<MarkPair> pairs;
	std::vector<int> unassociated; // detection indices in no gate: new, unidentified objects
	int ambiguous = 0;             // targets left out because two candidates were alike
};

// Whether a detected colour may be a target's expected one (a light may be
// any: its colour is the light's, not the body's).
bool coloursCompatible(MarkColour expected, const MarkDetection &d);

// Global nearest neighbour: the cost of a pair is the Mahalanobis distance
// squared of the detection from the prediction under the target's
// covariance plus the detection's sigma^2; pairs outside the gate or of
// incompatible colours are impossible. Pairs are taken cheapest first; a
// target whose best and second-best candidates (or a detection whose best
// and second-best targets) are within ambiguity_ratio is left unassociated
// and counted. Returns 0, or -EINVAL (null out, a covariance that is not
// positive definite).
int associate(const std::vector<MarkDetection> &detections, const std::vector<MarkTarget> &targets,
	      const AssociationParams &p, AssociationResult *out);

} // namespace bb::vision
