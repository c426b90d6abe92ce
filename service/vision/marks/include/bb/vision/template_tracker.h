// SPDX-License-Identifier: MIT
// The dissertation's object tracker (§7.1; spec §5.1): template matching in
// an enlarged window around the predicted position, GrabCut on the found
// region, and a template update guarded by a FIFO of recent results.
//
// Choices where the text is silent (docs/VISION.md):
// - matching: cv::TM_CCOEFF_NORMED on the RGB patch (mean-free, so a change
//   of the sea's brightness around the mark does not move the peak; its
//   score is in [-1, 1], so one threshold serves every mark);
// - the window: the template's box grown by search_margin x its size on
//   each side (min_margin_px .. max_margin_px), centred on the prediction
//   (or the last position);
// - GrabCut: on the found box grown by grabcut_margin (the box probable
//   foreground, the ring background, as the spec says), grabcut_iterations
//   iterations, only every grabcut_every frames (it costs ~20x the match),
//   on the region shrunk to at most grabcut_max_px pixels;
// - the FIFO holds (foreground pixels, foreground centroid offset from the
//   box centre) of the last fifo_len GrabCut runs; the template is replaced
//   by the current box's content when the FIFO is full, the std dev of the
//   count is below max_count_cv x its mean and that of the offset below
//   max_offset_std_px, the last count is above min_foreground x the box
//   area, and this frame's score is at least update_min_score. The last
//   condition is ours: on a small region GrabCut often keeps the whole box
//   as foreground, so count and offset alone let a mast passing in front
//   into the template (tests/unit/vision); the view that replaces the
//   template must still look like it;
// - lost after lost_after frames in a row with a score below min_score.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <deque>

namespace bb::vision {

struct TrackerParams {
	float search_margin = 1.0f;
	int min_margin_px = 8;
	int max_margin_px = 32; // a big, close mark: the window stays small (cost ~ window x template)
	float min_score = 0.6f;
	int lost_after = 5;
	int grabcut_every = 5;
	// GrabCut runs on the frames where (frame + grabcut_phase) % grabcut_every
	// == 0: give the trackers of one frame different phases (i % every), so
	// that their GrabCuts do not all fall on the same frame.
	int grabcut_phase = 0;
	int grabcut_max_px = 4096; // a bigger GrabCut region is shrunk to this many pixels first
	int grabcut_iterations = 2;
	float grabcut_margin = 0.5f;
	int fifo_len = 5;
	float max_count_cv = 0.15f;
	float max_offset_std_px = 1.0f;
	float min_foreground = 0.25f;
	float update_min_score = 0.9f;
};

struct TrackStep {
	bool found = false;       // score >= min_score this frame
	float u_px = 0, v_px = 0; // centre of the match box (spec §5.1 step 5)
	cv::Rect box_px;
	float score = 0;
	bool grabcut_ran = false;
	int foreground_px = 0;    // of the last GrabCut
	bool template_updated = false;
};

class TemplateTracker
{
public:
	explicit TemplateTracker(const TrackerParams &p = {}) : p_(p) {}

	// Takes the template from box (e.g. a detection's box_px) in this
	// frame. Returns 0, or -EINVAL (null image, size out of 16..8192, a box
	// under 3x3 px or not inside the image, bad params).
	int start(const uint8_t *rgb, int width_px, int height_px, const cv::Rect &box_px);

	// One frame. predicted_uv: where the mark should be (the pose and the
	// chart), or null for the last position. Returns 0 (*step filled),
	// -ENODATA when not started or lost, -EINVAL on bad arguments (a frame
	// of another size than at start).
	int update(const uint8_t *rgb, int width_px, int height_px, const float *predicted_uv, TrackStep *step);

	bool lost() const { return lost_; }
	bool started() const { return started_; }
	const cv::Mat &templ() const { return templ_; }
	int templateUpdates() const { return updates_; }

private:
	struct FifoEntry {
		float count, du, dv;
	};
	bool stable() const;

	TrackerParams p_;
	cv::Mat templ_; // CV_8UC3, owned
	int w_ = 0, h_ = 0;
	float u_ = 0, v_ = 0;
	int bad_ = 0, frame_ = 0, updates_ = 0;
	bool started_ = false, lost_ = false;
	std::deque<FifoEntry> fifo_;
};

} // namespace bb::vision
