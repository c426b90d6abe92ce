// SPDX-License-Identifier: MIT
// The overlay composer without a GPU: where symbols land (against the camera
// model and the geometry of the sea), what is not drawn (behind the camera,
// beyond the horizon, without a pose), labels that never overlap and stay
// put, the integrity fade and banner, the night palette.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/composer.h>

#include "overlay_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bb;
using namespace bb::overlay;

using namespace overlay_scene;

namespace {


OverlayTarget aidAt(uint32_t id, double north_m, double east_m, const char *name)
{
	OverlayTarget t;
	t.id = id;
	t.sources = kFromChart;
	t.role = TargetRole::kRed;
	t.name = name;
	const Eigen::Vector3d p = geodeticToEcef({kLat, kLon, 0}) + rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(north_m, east_m, 0);
	const Geodetic g = ecefToGeodetic(p);
	t.lat_deg = g.lat_deg;
	t.lon_deg = g.lon_deg;
	t.height_m = 0;
	t.size_m = 2.5;
	t.range_m = std::hypot(north_m, east_m);
	t.bearing_deg = rad2deg(wrapTwoPi(std::atan2(east_m, north_m)));
	return t;
}

const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

} // namespace

TEST(Composer, TargetBoxIsCentredOnItsProjection)
{
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	in.targets = {aidAt(1, 1000, 0, "P1")};
	DrawList dl;
	Composer::Stats st;
	c.compose(in, &dl, &st);
	EXPECT_EQ(st.targets_drawn, 1);
	ASSERT_FALSE(dl.lines.empty());
	// The box's corners average to the projection of the aid: straight
	// ahead, below the principal point by atan(44.2 m / 1000 m) plus the
	// sea's curvature (8 cm) seen from above.
	float u = 0, v = 0;
	int n = 0;
	for (const Polyline &l : dl.lines)
		for (const Vec2 &p : l.points) {
			u += p.x, v += p.y;
			n++;
		}
	const double v_expect = 438.60 + 748.41 * (kCamH + 1000.0 * 1000.0 / (2 * 6371000.0)) / 1000.0;
	EXPECT_NEAR(u / n, 961.72, 0.5);
	EXPECT_NEAR(v / n, v_expect, 0.5);
	EXPECT_EQ(st.labels, 1);
}

TEST(Composer, NothingBehindTheCameraOrBeyondTheHorizon)
{
	OverlaySettings s;
	s.state_panel = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	// Astern, and 40 km ahead (horizon of a 44 m camera: 23.7 km).
	in.targets = {aidAt(1, -800, 0, "astern"), aidAt(2, 40000, 0, "far")};
	DrawList dl;
	Composer::Stats st;
	c.compose(in, &dl, &st);
	EXPECT_EQ(st.targets_drawn, 0);
	for (const Text &t : dl.texts)
		EXPECT_EQ(t.utf8.find("astern"), std::string::npos);
}

TEST(Composer, LabelsNeverOverlapAndStayPut)
{
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.zoom = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	for (int i = 0; i < 30; i++) // a crowded row of buoys
		in.targets.push_back(aidAt(10 + i, 1500 + 7 * i, -300 + 20 * i, ("B" + std::to_string(i)).c_str()));
	DrawList a, b;
	Composer::Stats st;
	c.compose(in, &a, &st);
	std::vector<Box> boxes;
	for (const Text &t : a.texts) {
		if (t.anchor != Anchor::kTopLeft)
			continue; // the panel and the tape's numbers
		const Vec2 sz = measure(t.utf8, t.size_px, t.bold);
		boxes.push_back({t.pos.x - t.padding_px, t.pos.y - t.padding_px, t.pos.x + sz.x + t.padding_px,
				 t.pos.y + sz.y + t.padding_px});
	}
	ASSERT_GT(boxes.size(), 5u);
	for (size_t i = 0; i < boxes.size(); i++)
		for (size_t j = i + 1; j < boxes.size(); j++)
			EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << i << " " << j;
	EXPECT_EQ(st.labels + st.labels_hidden, 30);
	// The next frame, the ship a little further on: every label keeps its
	// side of its target (hysteresis).
	in.pose.p_e_ec_m += rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(2, 0, 0);
	c.compose(in, &b, &st);
	size_t same = 0, n = 0;
	for (size_t i = 0; i < a.texts.size() && i < b.texts.size(); i++) {
		if (a.texts[i].anchor != Anchor::kTopLeft || a.texts[i].utf8.substr(0, 3) != b.texts[i].utf8.substr(0, 3))
			continue;
		n++;
		same += std::fabs(a.texts[i].pos.x - b.texts[i].pos.x) < 5 && std::fabs(a.texts[i].pos.y - b.texts[i].pos.y) < 5;
	}
	EXPECT_GT(n, 5u);
	EXPECT_EQ(same, n);
}

TEST(Composer, UncertainAttitudeFadesAndSaysSo)
{
	OverlaySettings s;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0, 2.5);
	in.pose.mode = pose::FusionMode::kDegraded;
	in.pose.reasons = pose::kReasonNoImu;
	in.targets = {aidAt(1, 1000, 0, "P1")};
	DrawList dl;
	Composer::Stats st;
	c.compose(in, &dl, &st);
	EXPECT_TRUE(st.faded);
	EXPECT_NE(st.banner.find("ATTITUDE UNCERTAIN"), std::string::npos);
	EXPECT_NE(st.banner.find("NO IMU"), std::string::npos);
	for (const Polyline &l : dl.lines)
		if (l.colour.a > 0.5f)
			ADD_FAILURE() << "a world-relative line is drawn at full strength";
	// Without a pose: no world-relative symbol at all.
	in.pose = pose::PoseEstimate{};
	c.compose(in, &dl, &st);
	EXPECT_FALSE(st.world_symbols);
	EXPECT_EQ(st.targets_drawn, 0);
	EXPECT_NE(st.banner.find("NO POSE"), std::string::npos);
}

TEST(Composer, HorizonAndGridLieOnTheSea)
{
	OverlaySettings s;
	s.highlight = s.range_rings = s.trajectory = s.heading_tape = s.state_panel = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(90);
	DrawList dl;
	c.compose(in, &dl);
	// The horizon of a level camera 44.2 m up dips by sqrt(2h/R) = 0.213 deg
	// (plus nothing else: no refraction): at the image centre column it is
	// fy * tan(dip) below the principal point.
	const double dip = std::acos(6371000.0 / (6371000.0 + kCamH));
	const double v_h = 438.60 + 748.41 * std::tan(dip);
	bool found = false;
	for (const Polyline &l : dl.lines)
		for (const Vec2 &p : l.points)
			if (std::fabs(p.x - 961.72) < 3 && std::fabs(p.y - v_h) < 1.0)
				found = true;
	EXPECT_TRUE(found) << "no horizon point near v = " << v_h;
	// The grid's centre line (across) 500 m ahead: at the image centre it
	// is where the sea 500 m ahead projects.
	const double v_g = 438.60 + 748.41 * (kCamH + 500.0 * 500.0 / (2 * 6371000.0)) / 500.0;
	found = false;
	for (const Polyline &l : dl.lines)
		for (const Vec2 &p : l.points)
			if (std::fabs(p.x - 961.72) < 2 && std::fabs(p.y - v_g) < 1.0)
				found = true;
	EXPECT_TRUE(found) << "no grid line through v = " << v_g;
}

TEST(Composer, NightPaletteHasNoWhite)
{
	OverlaySettings s;
	s.palette = 2;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	in.own.valid = true;
	in.own.sog_m_s = 6;
	in.own.cog_deg = 0;
	in.targets = {aidAt(1, 1000, 0, "P1"), aidAt(2, 900, 200, "P2")};
	DrawList dl;
	c.compose(in, &dl);
	auto white = [](const Rgba &c) { return c.r > 0.8f && c.g > 0.8f && c.b > 0.8f; };
	for (const Polyline &l : dl.lines)
		EXPECT_FALSE(white(l.colour));
	for (const Text &t : dl.texts)
		EXPECT_FALSE(white(t.colour));
	for (const Polygon &p : dl.fills)
		EXPECT_FALSE(white(p.colour));
}

TEST(Composer, SarAircraftIsDrawnAtItsAltitudeWithAnAircraftGlyph)
{
	// GIVEN a SAR aircraft 2 km ahead at 300 m, known from AIS only
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	OverlayTarget a = aidAt(7, 2000, 0, "RESCUE 21");
	a.sources = kFromAis;
	a.role = TargetRole::kAircraft;
	a.is_aircraft = true;
	a.altitude_m = 300;
	a.height_m = 300;
	a.size_m = 30;
	a.sog_m_s = 60;
	a.cog_deg = 180;
	in.targets = {a};
	DrawList dl;
	Composer::Stats st;
	c.compose(in, &dl, &st);
	ASSERT_EQ(st.targets_drawn, 1);
	// THEN its symbol is three strokes (fuselage, wings, tailplane), not a
	// dashed box, centred where 300 m up at 2 km projects: above the horizon
	ASSERT_EQ(dl.lines.size(), 3u);
	float u = 0, v = 0;
	for (const Vec2 &p : dl.lines[0].points)
		u += p.x / 2, v += p.y / 2;
	const double v_expected = kCam.cy() - kCam.fy() * (300.0 - kCamH) / 2000.0;
	EXPECT_NEAR(u, kCam.cx(), 1.0);
	EXPECT_NEAR(v, v_expected, 2.0);   // the sea's curvature: 0.3 m at 2 km
	EXPECT_LT(v, kCam.cy());
	// AND its label says what it is and how high, and gives no CPA
	ASSERT_EQ(dl.texts.size(), 1u);
	const std::string &label = dl.texts[0].utf8;
	EXPECT_NE(label.find("RESCUE 21"), std::string::npos) << label;
	EXPECT_NE(label.find("alt 300 m"), std::string::npos) << label;
	EXPECT_EQ(label.find("CPA"), std::string::npos) << label;
	EXPECT_EQ(label.find("AIS only"), std::string::npos) << label;
}

TEST(Composer, RadarTargetWithoutAisIsACircleWithItsAge)
{
	// GIVEN a radar target 1.5 km ahead, last reported 3 s ago
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	OverlayTarget r = aidAt(0x20000008u, 1500, 0, "R8");
	r.sources = kFromRadar;
	r.role = TargetRole::kShip;
	r.is_radar = true;
	r.age_s = 3;
	r.height_m = 5;
	r.size_m = 60;
	in.targets = {r};
	DrawList dl;
	Composer::Stats st;
	c.compose(in, &dl, &st);
	ASSERT_EQ(st.targets_drawn, 1);
	// THEN one closed polyline, a circle round the projection
	ASSERT_EQ(dl.lines.size(), 1u);
	const Polyline &l = dl.lines[0];
	EXPECT_TRUE(l.closed);
	ASSERT_EQ(l.points.size(), 24u);
	float u = 0, v = 0;
	for (const Vec2 &p : l.points)
		u += p.x / 24, v += p.y / 24;
	float rmin = 1e9, rmax = 0;
	for (const Vec2 &p : l.points) {
		const float d = std::hypot(p.x - u, p.y - v);
		rmin = std::min(rmin, d), rmax = std::max(rmax, d);
	}
	EXPECT_NEAR(rmin, rmax, 0.01f);
	EXPECT_NEAR(u, kCam.cx(), 1.0);
	// AND its label says radar and how old
	ASSERT_EQ(dl.texts.size(), 1u);
	EXPECT_NE(dl.texts[0].utf8.find("radar, 3 s ago"), std::string::npos) << dl.texts[0].utf8;
}
