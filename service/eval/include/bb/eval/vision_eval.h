// SPDX-License-Identifier: MIT
// The vision modules against the simulator's camera (docs/VISION.md):
// frames rendered by the FrameRenderer from scenes built here (no voyage),
// each compared with the camera attitude the scene was rendered with.
#pragma once

#include <bb/sim/scene.h>

#include <cstdint>

namespace bb::eval {

// One frame of the horizon evaluation.
struct HorizonShot {
	sim::Visibility condition = sim::Visibility::kClear;
	double visibility_m = 20000;
	double height_m = 20;       // optical centre above the mean sea
	double heading_rad = 0;     // clockwise from north
	double pitch_rad = 0;       // optical axis below the local horizontal
	double roll_rad = 0;        // starboard down
	double sun_elevation_rad = 0.7, sun_azimuth_rad = 2; // azimuth clockwise from north
	double wave_height_m = 0.6, wave_direction_rad = 0;
	bool distorted = false;     // barrel lens (k1 -0.25) instead of a pinhole
	bool clutter = false;       // a coast over a third of the view, two ships, buoys
	uint32_t seed = 1;
};

// The camera of the evaluation: 1280 x 720, 60 degrees across.
sim::CameraModel horizonEvalCamera(bool distorted);
// The scene of a shot; its pose is the truth (local down at the camera is
// R_w_c^T (0, 0, -1): the sea sphere's centre is straight below).
sim::Scene horizonEvalScene(const HorizonShot &shot);

// bridgebox vision-eval horizon [--seeds N] [--update FILE]; argv[0] is
// "horizon". Renders the sweep, prints the markdown table (or writes it
// between the markers in FILE). Returns 0, 1 when rendering failed (no
// EGL), 2 on bad arguments.
int visionEvalHorizon(int argc, char **argv);

// `vision-eval marks [--seeds N] [--update FILE]` (argv[0] is "marks"):
// the mark detector and the association (vision_eval_marks.cpp). Returns
// the exit code: 0, 1 (a render or write failed), 2 (bad arguments).
int visionEvalMarks(int argc, char **argv);

} // namespace bb::eval
