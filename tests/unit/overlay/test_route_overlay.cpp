// SPDX-License-Identifier: MIT
// The planned route in the composer's draw list: the track where the
// camera model puts that point of the sea (an independent pinhole
// projection), dashed limit lines either side, waypoint names, the
// wheel-over bar, the XTE text with its side and the alert colour beyond
// the limit; nothing of it without a valid pose.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/composer.h>
#include <bb/overlay/palette.h>

#include "overlay_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bb;
using namespace bb::overlay;

using namespace overlay_scene;

namespace {


// The sea point north/east of the camera's nadir (height dropped: on the
// ellipsoid, where the sea is at sea_height_m 0).
OverlayGeoPoint at(double north_m, double east_m)
{
	const Eigen::Vector3d p = geodeticToEcef({kLat, kLon, 0}) + rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(north_m, east_m, 0);
	const Geodetic g = ecefToGeodetic(p);
	return {g.lat_deg, g.lon_deg};
}

std::vector<OverlayGeoPoint> line(double n0, double n1, double east_m)
{
	std::vector<OverlayGeoPoint> l;
	for (double n = n0; n <= n1 + 1e-9; n += 500) // vertices every 500 m, as a sampled leg
		l.push_back(at(n, east_m));
	return l;
}

const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

// A leg due north 50 m to starboard of own ship, limits 40 m either side,
// a waypoint at 2 km where the route turns (wheel-over 150 m before it).
FrameInput routeInput(double xte_m, bool outside)
{
	FrameInput in;
	in.pose = levelPose();
	in.own.valid = true;
	OverlayRoute &r = in.route;
	r.valid = true;
	r.name = "Test";
	r.track = {line(-500, 2000, 50)};
	r.limits = {line(-500, 2000, 10), line(-500, 2000, 90)};
	r.next_wps = {{"BEND", at(2000, 50).lat_deg, at(2000, 50).lon_deg}, {"END", at(2500, 600).lat_deg, at(2500, 600).lon_deg}};
	r.has_wheel_over = true;
	r.wheel_over = at(1850, 50);
	r.wheel_over_course_deg = 0;
	r.to_wheel_over_m = 1850;
	r.xte_m = xte_m;
	r.xtd_limit_m = 40;
	r.outside_corridor = outside;
	r.distance_to_wp_m = 2000;
	r.bearing_to_wp_deg = 1.4;
	return in;
}

OverlaySettings routeOnly()
{
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	return s;
}

bool same(const Rgba &a, const Rgba &b)
{
	return std::fabs(a.r - b.r) < 1e-4f && std::fabs(a.g - b.g) < 1e-4f && std::fabs(a.b - b.b) < 1e-4f;
}

const Text *findText(const DrawList &dl, const std::string &needle)
{
	for (const Text &t : dl.texts)
		if (t.utf8.find(needle) != std::string::npos)
			return &t;
	return nullptr;
}

} // namespace

TEST(RouteOverlay, TrackLiesWhereTheSeaPointProjects)
{
	Composer c(kCam, routeOnly(), measure);
	DrawList dl;
	c.compose(routeInput(-50, false), &dl);
	const Rgba route = palette(0).route;
	// The independent projection of the track's point 1000 m ahead, 50 m to
	// starboard: pinhole, no distortion; the sea has dropped d^2 / 2R there.
	const double d = 1000;
	const double u_expect = 961.72 + 796.32 * 50 / d;
	const double v_expect = 438.60 + 748.41 * (kCamH + (d * d + 50 * 50) / (2 * 6371000.0)) / d;
	int thick = 0, crossings = 0;
	for (const Polyline &l : dl.lines) {
		if (!same(l.colour, route) || l.width_px < 2.5f || l.closed)
			continue;
		thick++;
		for (size_t i = 0; i + 1 < l.points.size(); i++) {
			const Vec2 a = l.points[i], b = l.points[i + 1];
			if ((a.y - v_expect) * (b.y - v_expect) > 0 || a.y == b.y)
				continue;
			const double u = a.x + (b.x - a.x) * (v_expect - a.y) / (b.y - a.y);
			if (std::fabs(u - u_expect) > 30)
				continue; // the wheel-over bar
			EXPECT_NEAR(u, u_expect, 0.3);
			crossings++;
		}
	}
	EXPECT_GE(thick, 1);
	EXPECT_EQ(crossings, 1);
}

TEST(RouteOverlay, LimitLinesAreThinDashesEitherSide)
{
	Composer c(kCam, routeOnly(), measure);
	DrawList dl;
	c.compose(routeInput(-50, false), &dl);
	const Rgba route = palette(0).route;
	// The limits at 10 m and 90 m east, 1000 m ahead: left and right of the track.
	const double u_port = 961.72 + 796.32 * 10 / 1000.0, u_stbd = 961.72 + 796.32 * 90 / 1000.0;
	const double v = 438.60 + 748.41 * (kCamH + 1000.0 * 1000.0 / (2 * 6371000.0)) / 1000.0;
	int dashes = 0, left = 0, right = 0;
	for (const Polyline &l : dl.lines) {
		if (!same(l.colour, route) || l.width_px > 2.0f)
			continue;
		dashes++;
		float len = 0;
		for (size_t i = 0; i + 1 < l.points.size(); i++)
			len += std::hypot(l.points[i + 1].x - l.points[i].x, l.points[i + 1].y - l.points[i].y);
		EXPECT_LE(len, 12.5f); // a dash, not the whole line
		for (const Vec2 &p : l.points) {
			left += std::fabs(p.x - u_port) < 2 && std::fabs(p.y - v) < 20;
			right += std::fabs(p.x - u_stbd) < 2 && std::fabs(p.y - v) < 20;
		}
	}
	EXPECT_GT(dashes, 20);
	EXPECT_GT(left, 0);
	EXPECT_GT(right, 0);
}

TEST(RouteOverlay, WaypointsAndWheelOverAreMarkedAndNamed)
{
	Composer c(kCam, routeOnly(), measure);
	DrawList dl;
	c.compose(routeInput(-50, false), &dl);
	// The ring is centred on the waypoint's projection (2 km ahead, 50 m
	// to starboard), its name placed beside it.
	const double d = 2000;
	const double u = 961.72 + 796.32 * 50 / d, v = 438.60 + 748.41 * (kCamH + (d * d + 50 * 50) / (2 * 6371000.0)) / d;
	int rings = 0, near_bend = 0;
	for (const Polyline &l : dl.lines) {
		if (!l.closed || !same(l.colour, palette(0).route))
			continue;
		rings++;
		float cu = 0, cv = 0;
		for (const Vec2 &p : l.points)
			cu += p.x / l.points.size(), cv += p.y / l.points.size();
		near_bend += std::hypot(cu - u, cv - v) < 0.3;
	}
	EXPECT_EQ(rings, 2); // BEND and END
	EXPECT_EQ(near_bend, 1);
	const Text *bend = nullptr;
	for (const Text &t : dl.texts)
		if (t.utf8 == "BEND")
			bend = &t;
	ASSERT_NE(bend, nullptr);
	EXPECT_LT(std::fabs(bend->pos.x - u), 80);
	EXPECT_LT(std::fabs(bend->pos.y - v), 40);
	EXPECT_NE(findText(dl, "WOP"), nullptr);
	// The panel: the waypoint steered for, its range and bearing, the WOP.
	const Text *to = findText(dl, "\xe2\x86\x92 BEND");
	ASSERT_NE(to, nullptr);
	EXPECT_NE(to->utf8.find("1.08 NM  001\xc2\xb0"), std::string::npos) << to->utf8;
	EXPECT_NE(to->utf8.find("WOP in 1.00 NM"), std::string::npos) << to->utf8;
}

TEST(RouteOverlay, XteSaysTheSideAndTurnsToTheAlertColourBeyondTheLimit)
{
	Composer c(kCam, routeOnly(), measure);
	const Palette pal = palette(0);
	DrawList dl;
	c.compose(routeInput(23.4, false), &dl);
	const Text *x = findText(dl, "XTE");
	ASSERT_NE(x, nullptr);
	EXPECT_EQ(x->utf8, "XTE 23 m S (limit 40 m)");
	EXPECT_TRUE(same(x->colour, pal.text));
	EXPECT_TRUE(same(x->background, pal.text_bg));
	EXPECT_FALSE(x->bold);

	c.compose(routeInput(-50, true), &dl);
	x = findText(dl, "XTE");
	ASSERT_NE(x, nullptr);
	EXPECT_EQ(x->utf8, "XTE 50 m P (limit 40 m)");
	EXPECT_TRUE(same(x->background, pal.alert));
	EXPECT_TRUE(x->bold);
}

TEST(RouteOverlay, NothingOfItWithoutAValidPose)
{
	Composer c(kCam, OverlaySettings{}, measure);
	FrameInput in = routeInput(-50, true);
	in.pose.valid = false;
	DrawList dl;
	c.compose(in, &dl);
	const Rgba route = palette(0).route;
	for (const Polyline &l : dl.lines)
		EXPECT_FALSE(same(l.colour, route));
	EXPECT_EQ(findText(dl, "XTE"), nullptr);
	EXPECT_EQ(findText(dl, "BEND"), nullptr);
	EXPECT_EQ(findText(dl, "ROUTE"), nullptr);
	// And with the pose but no route status (the tracker had none):
	in = routeInput(-50, true);
	in.route.valid = false;
	c.compose(in, &dl);
	for (const Polyline &l : dl.lines)
		EXPECT_FALSE(same(l.colour, route));
	EXPECT_EQ(findText(dl, "XTE"), nullptr);
}

TEST(RouteOverlay, FadesWithTheOtherWorldSymbols)
{
	Composer c(kCam, routeOnly(), measure);
	FrameInput in = routeInput(-50, false);
	in.pose.sigma_att_ned_deg = Eigen::Vector3d::Constant(2.0);
	DrawList dl;
	c.compose(in, &dl);
	int n = 0;
	for (const Polyline &l : dl.lines)
		if (same(l.colour, palette(0).route)) {
			EXPECT_LT(l.colour.a, 0.31f);
			n++;
		}
	EXPECT_GT(n, 0);
}
