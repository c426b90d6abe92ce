// SPDX-License-Identifier: MIT
// The AR overlay for one frame: projects the scene with the camera model
// and the fused pose and turns it into a DrawList (docs/OVERLAY.md). Pure:
// no GL, no clock; state is only what keeps labels steady between frames.
//
// The three classes of the dissertation (Laera et al.): 3-D world-relative
// symbols (target boxes, the sea grid, range rings, the track), 2-D
// world-relative (the horizon, the heading tape's bearings) and screen-
// relative ones (the panel, the banner). World-relative symbols fade when
// the attitude 1-sigma passes the configured limit, and are not drawn at all
// without a pose; a banner says why.
#pragma once

#include <bb/overlay/draw_list.h>
#include <bb/overlay/label_placer.h>
#include <bb/overlay/overlay_input.h>

#include <functional>

namespace bb::overlay {

// Size of a text as drawn (the renderer's font metrics).
using MeasureText = std::function<Vec2(const std::string &utf8, float size_px, bool bold)>;

class Composer
{
public:
	Composer(const CameraModel &camera, const OverlaySettings &s, MeasureText measure);

	// The draw list of one frame. `stats` (optional) counts what was drawn.
	struct Stats {
		int targets_drawn = 0, labels = 0, labels_hidden = 0, insets = 0;
		bool faded = false, world_symbols = false;
		std::string banner;
		// Where each drawn target's box is centred (its projection).
		std::vector<std::pair<uint32_t, Vec2>> centres;
	};
	void compose(const FrameInput &in, DrawList *out, Stats *stats = nullptr);

	void setPalette(int palette) { s_.palette = palette; }
	const OverlaySettings &settings() const { return s_; }

private:
	CameraModel cam_;
	OverlaySettings s_;
	MeasureText measure_;
	LabelPlacer labels_;
};

} // namespace bb::overlay
