// SPDX-License-Identifier: MIT
// The render path alone: with the simulator's true camera pose, every buoy
// in view is highlighted within 0.5 px of the pixel where the simulator's
// truth (cv::projectPoints with the lens distortion) sees it. Any error in
// frames, geodesy, the camera model or the composer shows here; the pose
// error of the filter is measured separately (tests/unit/fusion).
#include <bb/config/config.h>
#include <bb/core/geodesy.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_reader.h>
#include <bb/overlay/composer.h>
#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>
#include <bb/sim/truth.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace bb;

TEST(Registration, TruePoseHighlightsEveryVisibleBuoyWithinHalfAPixel)
{
	std::ifstream in(std::string(BB_SOURCE_DIR) + "/config/scenarios/sample-voyage.yaml");
	std::stringstream ss;
	ss << in.rdbuf();
	sim::Scenario s;
	std::vector<ConfigError> errors;
	ASSERT_EQ(sim::loadScenarioString(ss.str(), "sample", s, errors), 0);
	const std::string out = "/tmp/bb-registration-" + std::to_string(getpid()) + ".mcap";
	sim::SimOptions o;
	o.out_path = out;
	o.scenario_text = ss.str();
	o.render = false;
	o.duration_s = 60;
	sim::SimStats st;
	std::ostringstream log;
	ASSERT_EQ(sim::runSimulation(s, o, &st, log), 0) << log.str();
	ASSERT_FALSE(s.cameras.empty());
	const sim::CameraSpec &cs = s.cameras[0];
	const CameraModel cam(cs.image_size_px[0], cs.image_size_px[1], cs.intrinsics_px[0], cs.intrinsics_px[1],
			      cs.intrinsics_px[2], cs.intrinsics_px[3], cs.distortion);
	const WorldFrame world({s.origin[0], s.origin[1], s.origin[2]});
	overlay::OverlaySettings set;
	set.grid = set.range_rings = set.trajectory = set.horizon = set.heading_tape = set.state_panel = set.zoom = false;
	overlay::Composer c(cam, set, [](const std::string &t, float px, bool) {
		return overlay::Vec2{0.55f * px * (float)t.size(), 1.3f * px};
	});

	mcap::Reader reader;
	ASSERT_EQ(reader.open(out), 0);
	uint16_t cam_ch = 0, obj_ch = 0;
	for (const auto &[id, ch] : reader.channels()) {
		if (ch.topic == "/truth/camera/" + cs.name)
			cam_ch = id;
		if (ch.topic == "/truth/objects/" + cs.name)
			obj_ch = id;
	}
	ASSERT_TRUE(cam_ch && obj_ch);
	pose::PoseEstimate pose;
	uint64_t pose_t = 0;
	size_t checked = 0;
	double worst = 0;
	mcap::Message m;
	while (reader.next(&m) > 0) {
		if (m.channel_id == cam_ch) {
			sim::TruthCamera tc;
			ASSERT_TRUE(sim::unpackTruth(m.data.data(), m.data.size(), 0, &tc));
			pose = pose::PoseEstimate{};
			pose.valid = pose.has_tilt = true;
			pose.mode = pose::FusionMode::kAligned;
			pose.p_e_ec_m = world.ecefFromWorld({tc.p_w_wc_m[0], tc.p_w_wc_m[1], tc.p_w_wc_m[2]});
			pose.R_e_c = world.R_e_w() *
				     Eigen::Quaterniond(tc.q_w_c[0], tc.q_w_c[1], tc.q_w_c[2], tc.q_w_c[3]).normalized().toRotationMatrix();
			pose.sigma_att_ned_deg = Eigen::Vector3d::Constant(0.01);
			pose_t = tc.t_mono_ns;
			continue;
		}
		if (m.channel_id != obj_ch)
			continue;
		sim::TruthObjectsHeader h;
		ASSERT_TRUE(sim::unpackTruth(m.data.data(), m.data.size(), 0, &h));
		if (h.t_mono_ns != pose_t)
			continue;
		// The targets: each aid in view, at its reference point (from the
		// truth: camera pose + its position in the camera frame).
		overlay::FrameInput fi;
		fi.pose = pose;
		fi.sea_height_m = 0;
		std::vector<sim::TruthObject> objs;
		for (uint32_t i = 0; i < h.count; i++) {
			sim::TruthObject ob;
			ASSERT_TRUE(sim::unpackTruth(m.data.data(), m.data.size(), sizeof h + i * sizeof ob, &ob));
			if (ob.kind != sim::kTruthAid || !ob.in_view || ob.range_m > 4000)
				continue;
			// Keep clear of the image edges, where a box may be cut.
			if (ob.u_px < 30 || ob.v_px < 30 || ob.u_px > cs.image_size_px[0] - 30 || ob.v_px > cs.image_size_px[1] - 30)
				continue;
			const Eigen::Vector3d p_e = pose.p_e_ec_m + pose.R_e_c * Eigen::Vector3d(ob.p_c_m[0], ob.p_c_m[1], ob.p_c_m[2]);
			const Geodetic g = ecefToGeodetic(p_e);
			overlay::OverlayTarget t;
			t.id = ob.id;
			t.sources = overlay::kFromChart;
			t.lat_deg = g.lat_deg;
			t.lon_deg = g.lon_deg;
			t.height_m = g.h_m;
			t.range_m = ob.range_m;
			fi.targets.push_back(t);
			objs.push_back(ob);
		}
		overlay::DrawList dl;
		overlay::Composer::Stats cst;
		c.compose(fi, &dl, &cst);
		for (const sim::TruthObject &ob : objs) {
			bool found = false;
			for (const auto &[id, uv] : cst.centres) {
				if (id != ob.id)
					continue;
				found = true;
				const double e = std::hypot(uv.x - ob.u_px, uv.y - ob.v_px);
				worst = std::max(worst, e);
				EXPECT_LT(e, 0.5) << "aid " << ob.id << " at " << ob.range_m << " m";
				checked++;
			}
			EXPECT_TRUE(found) << "aid " << ob.id << " in view but not drawn";
		}
	}
	unlink(out.c_str());
	std::printf("%zu buoy highlights checked against the truth pixel: worst %.4f px\n", checked, worst);
	EXPECT_GT(checked, 1000u);
}
