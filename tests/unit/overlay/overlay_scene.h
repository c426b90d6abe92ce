// SPDX-License-Identifier: MIT
// What the overlay tests share: a level camera above the sea at the
// dissertation's Paranaguá channel, looking along a heading, and a text
// measure that counts characters (0.55 em wide, 1.25 em a line), so that
// label boxes are known without a font.
#pragma once

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/draw_list.h>
#include <bb/pose/pose_estimate.h>

#include <Eigen/Dense>

#include <algorithm>
#include <string>

namespace overlay_scene {

constexpr double kLat = -25.49, kLon = -48.49, kCamH = 44.2;

// A level camera CAM_H_M above the sea at LAT_DEG, LON_DEG (by default
// kCamH at kLat, kLon), looking along HEADING_DEG, attitude 1-sigma SIGMA_DEG.
inline bb::pose::PoseEstimate levelPose(double heading_deg = 0, double sigma_deg = 0.05, double lat_deg = kLat,
					double lon_deg = kLon, double cam_h_m = kCamH)
{
	bb::pose::PoseEstimate p;
	p.valid = true;
	p.has_tilt = true;
	p.mode = bb::pose::FusionMode::kAligned;
	p.heading_deg = heading_deg;
	const Eigen::Matrix3d R_e_n = bb::rotationEcefFromNed(lat_deg, lon_deg);
	const Eigen::Matrix3d R_n_b = bb::rotationFromEulerZyx({0, 0, bb::deg2rad(heading_deg)});
	const Eigen::Matrix3d R_s_c = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
	p.R_e_s = R_e_n * R_n_b * bb::rotationShipFromBody().transpose();
	p.R_e_c = p.R_e_s * R_s_c;
	p.p_e_ec_m = bb::geodeticToEcef({lat_deg, lon_deg, cam_h_m});
	p.p_e_es_m = p.p_e_ec_m;
	p.sigma_att_ned_deg = Eigen::Vector3d::Constant(sigma_deg);
	return p;
}

// Characters (UTF-8 code points) and lines of S at SIZE px.
inline bb::overlay::Vec2 measure(const std::string &s, float size, bool)
{
	int lines = 1, cols = 0, c = 0;
	for (char ch : s) {
		if (ch == '\n') {
			lines++;
			c = 0;
		} else if ((ch & 0xc0) != 0x80) {
			cols = std::max(cols, ++c);
		}
	}
	return {0.55f * size * cols, 1.25f * size * lines};
}

} // namespace overlay_scene
