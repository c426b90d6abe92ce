// SPDX-License-Identifier: MIT
// Vision's results into the pipeline (docs/VISION.md, "Into the filter and
// the overlay"): the horizon to the filter; detections associated with the
// charted aids the pose predicts in view; each associated mark to the
// filter as a ray and to the overlay as where its symbol goes.
#include <bb/pipeline/pipeline.h>

#include "pipeline_internal.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/nav/target_table.h>

#include <algorithm>
#include <cmath>

namespace bb::pipeline {

namespace {

// Whether a detection's colour may be the mark a charted aid's role says
// (an unknown colour or role matches anything; a light at night is a
// light of any colour the detector could not tell).
bool colourFits(MarkColour c, overlay::TargetRole r)
{
	using overlay::TargetRole;
	if (c == MarkColour::kUnknown || c == MarkColour::kWhite || r == TargetRole::kOther)
		return true;
	switch (r) {
	case TargetRole::kRed:
		return c == MarkColour::kRed;
	case TargetRole::kGreen:
		return c == MarkColour::kGreen;
	case TargetRole::kCardinal:
		return c == MarkColour::kBlackYellow || c == MarkColour::kYellow;
	case TargetRole::kIsolatedDanger:
		return c == MarkColour::kBlackRed || c == MarkColour::kRed;
	case TargetRole::kSafeWater:
		return c == MarkColour::kRedWhite || c == MarkColour::kRed;
	case TargetRole::kSpecial:
		return c == MarkColour::kYellow;
	default:
		return false;
	}
}

struct Predicted {
	uint32_t overlay_id;
	Eigen::Vector3d p_e;
	Eigen::Vector2d uv;
	double range_m, sigma_px;
	overlay::TargetRole role;
};

} // namespace

void Pipeline::setVision(std::unique_ptr<VisionStage> stage)
{
	vision_ = std::move(stage);
}

void Pipeline::runVision(const uint8_t *rgb, int w, int h, uint64_t t_ns)
{
	if (!vision_ || !rgb)
		return;
	if (vision_frame_n_++ % (uint64_t)std::max(1, cfg_.vision.every_n_frames) != 0) {
		vision_st_.frames_dropped++;
		return;
	}
	VisionResult v;
	v.t_ns = t_ns;
	// One prediction for both: the stage's search bands and the
	// association (nothing is fused between them).
	const pose::PoseEstimate p = fusion_->poseAt(t_ns);
	if (vision_->process(rgb, w, h, t_ns, p, &v) < 0)
		return;
	v.t_ns = t_ns;
	visionInputAt(v, p);
}

int Pipeline::visionInput(const VisionResult &v)
{
	visionInputAt(v, fusion_->poseAt(v.t_ns));
	return 0;
}

void Pipeline::visionInputAt(const VisionResult &v, const pose::PoseEstimate &p)
{
	vision_st_.frames++;
	if (!p.valid)
		return;
	if (v.horizon_found) {
		vision_st_.horizons++;
		fusion::CameraHorizon hz;
		hz.t_ns = v.t_ns;
		hz.roll_rad = v.horizon_roll_rad;
		hz.pitch_rad = v.horizon_pitch_rad;
		hz.sigma_roll_rad = v.horizon_sigma_roll_rad;
		hz.sigma_pitch_rad = v.horizon_sigma_pitch_rad;
		fusion_->addHorizon(hz);
	}
	vision_st_.detections += v.detections.size();
	if (v.detections.empty())
		return;

	// The charted aids in view as the pose predicts them, drawn where the
	// overlay draws them (frameInput: the sea surface plus half the
	// charted height), with the pose's own uncertainty in pixels.
	const CameraModel &cam = cam_;
	const ShipConfig &ship = cfg_.installation.ship;
	const double sea_h = pose::seaSurfacePoint(p, Eigen::Vector3d(ship.length_m / 2, 0, ship.draft_m)).h_m;
	const Eigen::Vector3d sig_mount = fusion_->mountSigma_rad();
	const double att2 = p.P_att_e.trace() / 2 + sig_mount.squaredNorm() / 2; // about the two image axes
	const double pos2 = p.P_pos_e.trace() / 2;
	std::vector<Predicted> pred;
	for (const nav::Target &t : nav_->targets()) {
		if (t.stale || t.kind != nav::TargetKind::kAid || t.virtual_aid || !(t.sources & nav::kSourceCharted))
			continue;
		const double h = std::isfinite(t.height_m) ? t.height_m * 0.5 : 1.5;
		const Eigen::Vector3d p_e = geodeticToEcef({t.lat_deg, t.lon_deg, sea_h + h});
		const Eigen::Vector3d p_c = p.R_e_c.transpose() * (p_e - p.p_e_ec_m);
		Eigen::Vector2d uv;
		if (!cam.project(p_c, &uv, 1.0) || !cam.inImage(uv, 20))
			continue;
		const double r = p_c.norm();
		const double pos_m2 = pos2 + cfg_.vision.mark_position_sigma_m * cfg_.vision.mark_position_sigma_m;
		const double sigma_px = cam.fx() * std::sqrt(att2 + pos_m2 / (r * r));
		pred.push_back({0x40000000u | t.id, p_e, uv, r, sigma_px, roleOf(t)});
	}

	// Global nearest neighbour, greedy by normalised distance: a detection
	// with two aids in its gate at similar distances is left alone (a
	// wrong association would pull the filter and put a symbol on the
	// wrong mark), as is an aid with two detections near alike.
	struct Pair {
		size_t det, aid;
		double d2;
	};
	std::vector<Pair> pairs;
	const double gate2 = cfg_.vision.gate_sigma * cfg_.vision.gate_sigma;
	std::vector<int> in_gate_det(v.detections.size(), 0), in_gate_aid(pred.size(), 0);
	for (size_t i = 0; i < v.detections.size(); i++) {
		const VisionDetection &dt = v.detections[i];
		for (size_t j = 0; j < pred.size(); j++) {
			if (!colourFits(dt.colour, pred[j].role))
				continue;
			const double s2 = pred[j].sigma_px * pred[j].sigma_px + dt.sigma_px * dt.sigma_px;
			const double d2 = (Eigen::Vector2d(dt.u_px, dt.v_px) - pred[j].uv).squaredNorm() / s2;
			if (d2 < gate2) {
				pairs.push_back({i, j, d2});
				in_gate_det[i]++;
				in_gate_aid[j]++;
			}
		}
	}
	std::sort(pairs.begin(), pairs.end(), [](const Pair &a, const Pair &b) { return a.d2 < b.d2; });
	std::vector<bool> det_used(v.detections.size(), false), aid_used(pred.size(), false);
	snaps_.clear();
	snap_t_ns_ = v.t_ns;
	for (const Pair &pr : pairs) {
		if (det_used[pr.det] || aid_used[pr.aid])
			continue;
		// The runner-up of either side within 4 (chi-square units) of this
		// pair: ambiguous.
		bool ambiguous = false;
		for (const Pair &o : pairs)
			if (&o != &pr && (o.det == pr.det || o.aid == pr.aid) && !det_used[o.det] && !aid_used[o.aid] &&
			    o.d2 < pr.d2 + 4.0)
				ambiguous = true;
		det_used[pr.det] = true;
		aid_used[pr.aid] = true;
		if (ambiguous) {
			vision_st_.ambiguous++;
			continue;
		}
		vision_st_.associated++;
		const VisionDetection &dt = v.detections[pr.det];
		const Predicted &a = pred[pr.aid];
		if (cfg_.vision.snap_symbols)
			snaps_[a.overlay_id] = {dt.u_px, dt.v_px};
		Eigen::Vector2d xy;
		if (!cam.undistort(Eigen::Vector2d(dt.u_px, dt.v_px), &xy))
			continue;
		fusion::CameraMark m;
		m.t_ns = v.t_ns;
		m.id = a.overlay_id;
		m.p_e_mark_m = a.p_e;
		m.x_n = xy.x();
		m.y_n = xy.y();
		const double sp = cfg_.vision.mark_position_sigma_m / a.range_m;
		const double sh = cfg_.vision.mark_height_sigma_m / a.range_m;
		m.sigma_x_rad = std::hypot(dt.sigma_px / cam.fx(), sp);
		m.sigma_y_rad = std::sqrt(std::pow(dt.sigma_px / cam.fy(), 2) + sh * sh);
		fusion_->addCameraMark(m);
		vision_st_.marks_fused++;
	}
	for (size_t i = 0; i < v.detections.size(); i++)
		if (!in_gate_det[i])
			vision_st_.unassociated++;
}

} // namespace bb::pipeline
