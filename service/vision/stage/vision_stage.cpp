// SPDX-License-Identifier: MIT
#include <bb/vision/vision_stage.h>

#include <bb/core/camera_model.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/pipeline/pipeline.h>
#include <bb/vision/horizon.h>
#include <bb/vision/marks.h>

#include <algorithm>
#include <cmath>

namespace bb::vision {

namespace {

pipeline::MarkColour colourOf(MarkColour c)
{
	switch (c) {
	case MarkColour::kRed:
		return pipeline::MarkColour::kRed;
	case MarkColour::kGreen:
		return pipeline::MarkColour::kGreen;
	case MarkColour::kYellow:
		return pipeline::MarkColour::kYellow;
	case MarkColour::kBlackYellow:
		return pipeline::MarkColour::kBlackYellow;
	case MarkColour::kBlackRed:
		return pipeline::MarkColour::kBlackRed;
	case MarkColour::kRedWhite:
		return pipeline::MarkColour::kRedWhite;
	case MarkColour::kWhite:
		return pipeline::MarkColour::kWhite;
	default:
		return pipeline::MarkColour::kUnknown;
	}
}

class DetectorStage : public pipeline::VisionStage
{
public:
	explicit DetectorStage(const Config &cfg)
		: cam_(pipeline::cameraModelFromConfig(cfg)),
		  // The camera above the waterline (midship draft): the dip's height.
		  height_m_(std::max(cfg.installation.camera.p_s_sc_m[2] - cfg.installation.ship.draft_m, 1.0)),
		  mount_sigma_rad_(deg2rad(cfg.fusion.camera.enabled ? cfg.fusion.camera.mount_sigma_deg : 0.5))
	{
	}

	int process(const uint8_t *rgb, int w, int h, uint64_t t_ns, const pose::PoseEstimate &pose,
		    pipeline::VisionResult *out) override
	{
		out->t_ns = t_ns;
		if (w != cam_.width() || h != cam_.height())
			return -EINVAL;
		// The horizon, around where the fused attitude puts it (the whole
		// frame before the filter has a tilt).
		HorizonPrior prior;
		const HorizonPrior *pp = nullptr;
		if (pose.valid && pose.has_tilt) {
			const Geodetic g = ecefToGeodetic(pose.p_e_ec_m);
			prior.down_c = (pose.R_e_c.transpose() * rotationEcefFromNed(g.lat_deg, g.lon_deg).col(2)).normalized();
			prior.sigma_rad = std::clamp(std::hypot(deg2rad(pose.sigma_att_max_deg()), mount_sigma_rad_), 0.002, 0.5);
			pp = &prior;
		}
		HorizonResult hz;
		if (detectHorizon(rgb, w, h, cam_, height_m_, pp, HorizonParams{}, &hz) == 0 && hz.found) {
			out->horizon_found = true;
			out->horizon_roll_rad = hz.roll_rad;
			out->horizon_pitch_rad = hz.pitch_rad;
			out->horizon_sigma_roll_rad = hz.sigma_roll_rad;
			out->horizon_sigma_pitch_rad = hz.sigma_pitch_rad;
		}
		// Marks stand on the sea: from a little above the horizon down.
		MarkSearch search;
		if (hz.found) {
			search.row_begin = std::clamp((int)std::floor(std::min(hz.a_px.y(), hz.b_px.y())) - 60, 0, h - 1);
			search.row_end = h;
		}
		if (detectMarks(rgb, w, h, search, MarkParams{}, &marks_) < 0)
			return 0;
		for (const MarkDetection &m : marks_) {
			pipeline::VisionDetection d;
			d.u_px = m.u_px;
			d.v_px = m.v_px;
			d.sigma_px = m.sigma_px;
			d.colour = colourOf(m.colour);
			d.light = m.light;
			out->detections.push_back(d);
		}
		return 0;
	}

private:
	CameraModel cam_;
	double height_m_;
	double mount_sigma_rad_;
	std::vector<MarkDetection> marks_;
};

} // namespace

std::unique_ptr<pipeline::VisionStage> makeVisionStage(const Config &cfg)
{
	return std::make_unique<DetectorStage>(cfg);
}

} // namespace bb::vision
