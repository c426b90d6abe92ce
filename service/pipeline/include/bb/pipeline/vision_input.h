// SPDX-License-Identifier: MIT
// What vision found in one camera frame, in the pipeline's terms: the sea
// horizon and the marks detected (pixels of the distorted image, as the
// camera delivered it). Produced by a VisionStage on the frame's pixels
// (service/vision through bb_vision_stage) or, in the evaluation, by an
// oracle from the simulator's truth (the dissertation's §7.3.2 test);
// Pipeline::visionInput() associates the marks with the charted aids the
// pose predicts, feeds the filter (fusion.camera) and snaps the symbols.
#pragma once

#include <bb/pose/pose_estimate.h>

#include <cstdint>
#include <vector>

namespace bb::pipeline {

// The colour class of a detection, for association with a charted aid's
// role (0: not known, matches any).
enum class MarkColour : uint8_t { kUnknown, kRed, kGreen, kYellow, kBlackYellow, kBlackRed, kRedWhite, kWhite };

struct VisionDetection {
	double u_px = 0, v_px = 0; // the body's centre (the overlay's anchor)
	double sigma_px = 1;       // 1-sigma of that centre
	MarkColour colour = MarkColour::kUnknown;
	bool light = false;        // a light at night, not a body
};

struct VisionResult {
	uint64_t t_ns = 0; // the frame's exposure midpoint
	bool horizon_found = false;
	double horizon_roll_rad = 0, horizon_pitch_rad = 0; // bb/vision/horizon.h's definitions
	double horizon_sigma_roll_rad = 0, horizon_sigma_pitch_rad = 0;
	std::vector<VisionDetection> detections;
};

// Runs the detectors on a frame's pixels. Implementations live outside the
// pipeline (bb_vision_stage) so that the pipeline does not depend on
// OpenCV's image code.
class VisionStage
{
public:
	virtual ~VisionStage() = default;
	// rgb: RGB24 of width x height; pose: the filter's at the frame's time
	// (for the search bands; may be invalid). Returns 0 or -errno.
	virtual int process(const uint8_t *rgb, int width_px, int height_px, uint64_t t_ns, const pose::PoseEstimate &pose,
			    VisionResult *out) = 0;
};

// The counters of Pipeline::visionInput().
struct VisionStats {
	uint64_t frames = 0, frames_dropped = 0;     // given to vision; not taken (busy, or every_n_frames)
	uint64_t horizons = 0;                       // frames with a horizon found
	uint64_t detections = 0, associated = 0;     // marks detected; of them associated with a charted aid
	uint64_t ambiguous = 0, unassociated = 0;    // two aids in one gate; no aid near
	uint64_t marks_fused = 0;                    // given to the filter (it gates them again)
};

} // namespace bb::pipeline
