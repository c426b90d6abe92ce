// SPDX-License-Identifier: MIT
// bb_vision_marks on the simulator's frames: a red can and a green cone at
// 200 m are found within 1.5 px of the centroid of their body pixels (the
// simulator's truth), with their colours; sea and sky alone give nothing;
// at night a light is found.
#include "demo_scenes.h"

#include <bb/sim/frame_renderer.h>
#include <bb/vision/marks.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>

using namespace bb::sim;
using namespace bb::vision;

namespace {

struct Rendered {
	Image rgb;
	IdImage ids;
};

// Renders the scene, or skips the test without a GL context.
bool render(const Scene &s, Rendered *out)
{
	static FrameRenderer r;
	static int init = r.init(s.camera);
	if (init == -ENODEV)
		return false;
	EXPECT_EQ(init, 0);
	EXPECT_EQ(r.render(s, &out->rgb, &out->ids), 0);
	return true;
}

Scene sea(Visibility condition)
{
	Scene s;
	s.camera = demo::camera(1280, 720, 60);
	s.env.condition = condition;
	s.env.wave_height_m = 0.8f;
	s.env.seed = 3;
	s.env.sun_dir_w = Eigen::Vector3d(-0.5, -0.3, 0.8).normalized();
	s.pose = demo::cameraPose(s.env, 12, 0, 0.03);
	return s;
}

// Centroid of an aid's body pixels (ids without the topmark bit).
cv::Point2d bodyCentroid(const IdImage &ids, uint32_t id)
{
	double u = 0, v = 0;
	int n = 0;
	for (int y = 0; y < ids.height; y++)
		for (int x = 0; x < ids.width; x++)
			if (ids.id[size_t(y) * ids.width + x] == id)
				u += x, v += y, n++;
	return n ? cv::Point2d(u / n, v / n) : cv::Point2d(NAN, NAN);
}

const MarkDetection *nearest(const std::vector<MarkDetection> &d, cv::Point2d p)
{
	const MarkDetection *best = nullptr;
	for (const MarkDetection &x : d)
		if (!best || std::hypot(x.u_px - p.x, x.v_px - p.y) < std::hypot(best->u_px - p.x, best->v_px - p.y))
			best = &x;
	return best;
}

} // namespace

TEST(MarksRender, RedCanAndGreenConeAt200m)
{
	Scene s = sea(Visibility::kClear);
	s.aids.push_back(demo::lateral(1, true, demo::seaPoint(s.env, -25, 200)));
	s.aids.push_back(demo::lateral(2, false, demo::seaPoint(s.env, 30, 205)));
	Rendered r;
	if (!render(s, &r))
		GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
	std::vector<MarkDetection> d;
	ASSERT_EQ(detectMarks(r.rgb.rgb.data(), r.rgb.width, r.rgb.height, {}, {}, &d), 2);
	const struct {
		uint32_t id;
		MarkColour colour;
	} want[] = {{1, MarkColour::kRed}, {2, MarkColour::kGreen}};
	for (const auto &w : want) {
		const cv::Point2d truth = bodyCentroid(r.ids, w.id);
		const MarkDetection *m = nearest(d, truth);
		ASSERT_TRUE(m);
		EXPECT_LT(std::hypot(m->u_px - truth.x, m->v_px - truth.y), 1.5)
			<< "aid " << w.id << " at " << m->u_px << "," << m->v_px << " truth " << truth.x << "," << truth.y;
		EXPECT_EQ(m->colour, w.colour) << markColourName(m->colour);
		EXPECT_FALSE(m->light);
		EXPECT_GT(m->sigma_px, 0.1f);
	}
}

TEST(MarksRender, SeaAndSkyAloneGiveNothing)
{
	for (Visibility c : {Visibility::kClear, Visibility::kHaze, Visibility::kNight}) {
		Rendered r;
		if (!render(sea(c), &r))
			GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
		std::vector<MarkDetection> d;
		EXPECT_EQ(detectMarks(r.rgb.rgb.data(), r.rgb.width, r.rgb.height, {}, {}, &d), 0) << demo::name(c);
	}
}

TEST(MarksRender, NightLight)
{
	Scene s = sea(Visibility::kNight);
	Aid a = demo::lateral(1, false, demo::seaPoint(s.env, 15, 600));
	a.light.on_off_s = {1, 0}; // fixed: on in this frame
	s.aids.push_back(a);
	Rendered r;
	if (!render(s, &r))
		GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine";
	std::vector<MarkDetection> d;
	ASSERT_EQ(detectMarks(r.rgb.rgb.data(), r.rgb.width, r.rgb.height, {}, {}, &d), 1);
	EXPECT_TRUE(d[0].light);
	EXPECT_EQ(d[0].colour, MarkColour::kGreen) << markColourName(d[0].colour);
	// Where the light is: above the body on its axis.
	const cv::Point2d body = bodyCentroid(r.ids, 1);
	EXPECT_NEAR(d[0].u_px, body.x, 2.0);
	EXPECT_LT(d[0].v_px, body.y);
}
