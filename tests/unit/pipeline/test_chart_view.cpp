// SPDX-License-Identifier: MIT
// The chart near own ship, from a hand-made cell to the draw list
// (bb::pipeline::chartView and the composer's chart features): a camera
// 44 m up looking north; dangers ahead within range are drawn where an
// independent pinhole projection puts them, in the alert colour with a
// dotted circle and a label when shallower than the safety depth, grey and
// unlabelled when deeper; those behind, outside the field of view or
// beyond range are not passed at all; a coastline across the view is cut
// at the range circle; nothing of it without a valid pose. The sector
// turns with the camera, a bridge keeps its VERCLR, an absurd position
// gives nothing and a camera looking straight down the whole circle.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/composer.h>
#include <bb/overlay/palette.h>
#include <bb/pipeline/chart_view.h>

#include "../overlay/overlay_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

using namespace bb;

namespace {

using overlay_scene::kCamH;
using overlay_scene::kLat;
using overlay_scene::kLon;
constexpr double kRange_m = 3000;
const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

overlay::Vec2 measure(const std::string &s, float size, bool)
{
	return {0.55f * size * (float)s.size(), 1.25f * size};
}

chart::LatLon at(double north_m, double east_m)
{
	const Eigen::Vector3d p = geodeticToEcef({kLat, kLon, 0}) +
				  rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(north_m, east_m, 0);
	const Geodetic g = ecefToGeodetic(p);
	return {g.lat_deg, g.lon_deg};
}

// The independent reference: a pinhole camera kCamH above a flat sea.
Eigen::Vector2d pinhole(double north_m, double east_m)
{
	return {kCam.fx() * east_m / north_m + kCam.cx(), kCam.fy() * kCamH / north_m + kCam.cy()};
}

chart::Danger danger(const char *cls, double north_m, double east_m, double valsou_m, int watlev)
{
	chart::Danger d;
	d.id.object_class = cls;
	d.geometry.kind = chart::GeometryKind::kPoint;
	d.geometry.parts.push_back({{at(north_m, east_m)}, false});
	d.valsou_m = valsou_m;
	d.watlev = watlev;
	return d;
}

chart::ChartSet testSet()
{
	chart::ChartSet set;
	set.cells.resize(1);
	chart::Cell &c = set.cells[0];
	c.dangers.push_back(danger("WRECKS", 800, 20, 3.2, 3));     // 0 ahead, shallow: alert
	c.dangers.push_back(danger("OBSTRN", -800, 0, 1.0, 3));     // 1 behind
	c.dangers.push_back(danger("OBSTRN", 0, 1000, 1.0, 3));     // 2 abeam, outside the field
	c.dangers.push_back(danger("UWTROC", 5000, 0, 1.0, 3));     // 3 beyond range
	c.dangers.push_back(danger("WRECKS", 1200, -200, 25.0, 3)); // 4 ahead, deep: subdued
	c.dangers.push_back(danger("OBSTRN", 600, -100, NAN, 2));   // 5 ahead, dries: alert
	chart::Shape coast;
	coast.id.object_class = "COALNE";
	coast.geometry.kind = chart::GeometryKind::kLine;
	chart::GeometryPart part;
	for (double e = -5000; e <= 5000; e += 1000)
		part.points.push_back(at(2800, e));
	coast.geometry.parts.push_back(part);
	c.shapes.push_back(coast);
	chart::Shape land = coast; // LNDARE: its outline is the coastline again
	land.id.object_class = "LNDARE";
	land.geometry.kind = chart::GeometryKind::kArea;
	c.shapes.push_back(land);
	return set;
}

struct View {
	chart::ChartSet set = testSet();
	chart::ChartIndex index;
	std::vector<chart::Hit> hits;
	overlay::FrameInput in;
	View()
	{
		EXPECT_EQ(index.build(set), 0);
		in.pose = overlay_scene::levelPose();
		in.own.valid = true;
		in.own.lat_deg = kLat;
		in.own.lon_deg = kLon;
		const chart::Sector s = pipeline::cameraSector(in.pose, kCam);
		EXPECT_NEAR(s.centre_deg, 0.0, 1e-6);
		EXPECT_GE(chartViewOk(false), 0);
	}
	int chartViewOk(bool brute)
	{
		return pipeline::chartView(set, index, {kLat, kLon}, kRange_m, pipeline::cameraSector(in.pose, kCam),
					   brute, &hits, &in.dangers, &in.chart_lines);
	}
};

overlay::OverlaySettings quietSettings()
{
	overlay::OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	s.safety_depth_m = 5.0; // draft 4 m + 1 m
	return s;
}

bool sameColour(const overlay::Rgba &a, const overlay::Rgba &b)
{
	return std::fabs(a.r - b.r) < 1e-4f && std::fabs(a.g - b.g) < 1e-4f && std::fabs(a.b - b.b) < 1e-4f &&
	       std::fabs(a.a - b.a) < 1e-4f;
}

// Lines of COLOUR whose every point lies within R_PX of UV.
int linesNear(const overlay::DrawList &dl, const overlay::Rgba &colour, const Eigen::Vector2d &uv, double r_px)
{
	int n = 0;
	for (const overlay::Polyline &l : dl.lines) {
		if (!sameColour(l.colour, colour))
			continue;
		bool near = !l.points.empty();
		for (const overlay::Vec2 &p : l.points)
			near = near && std::hypot(p.x - uv.x(), p.y - uv.y()) <= r_px;
		n += near;
	}
	return n;
}

bool hasText(const overlay::DrawList &dl, const std::string &s)
{
	for (const overlay::Text &t : dl.texts)
		if (t.utf8.find(s) != std::string::npos)
			return true;
	return false;
}

} // namespace

TEST(ChartView, PassesOnlyTheDangersAheadWithinRangeNearestFirst)
{
	View v;
	ASSERT_EQ(v.in.dangers.size(), 3u);
	EXPECT_EQ(v.in.dangers[0].id & 0xfffffu, 5u);
	EXPECT_EQ(v.in.dangers[1].id & 0xfffffu, 0u);
	EXPECT_EQ(v.in.dangers[2].id & 0xfffffu, 4u);
	EXPECT_EQ(v.in.dangers[1].kind, overlay::DangerKind::kWreck);
	EXPECT_NEAR(v.in.dangers[1].range_m, std::hypot(800.0, 20.0), 2.0);
	EXPECT_DOUBLE_EQ(v.in.dangers[1].depth_m, 3.2);
	EXPECT_EQ(v.in.dangers[0].watlev, 2);
	// The brute-force peer finds the same.
	std::vector<overlay::OverlayDanger> grid = v.in.dangers;
	ASSERT_GE(v.chartViewOk(true), 0);
	ASSERT_EQ(v.in.dangers.size(), grid.size());
	for (size_t i = 0; i < grid.size(); i++)
		EXPECT_EQ(v.in.dangers[i].id, grid[i].id);
}

TEST(ChartView, CutsTheCoastlineAtTheRangeCircleAndLeavesLandAreasOut)
{
	View v;
	ASSERT_EQ(v.in.chart_lines.size(), 1u); // the COALNE; not the LNDARE outline
	const overlay::OverlayChartLine &l = v.in.chart_lines[0];
	EXPECT_EQ(l.kind, overlay::ChartLineKind::kShoreline);
	EXPECT_EQ(l.height_m, 0.0);
	// Vertices at -1000, 0, 1000 m east and the two cuts at +-1077 m.
	ASSERT_EQ(l.points.size(), 5u);
	const double half = std::sqrt(kRange_m * kRange_m - 2800.0 * 2800.0);
	const chart::LatLon w = at(2800, -half), e = at(2800, half);
	EXPECT_NEAR(l.points.front().lon_deg, w.lon_deg, 1e-5); // about 1 m
	EXPECT_NEAR(l.points.back().lon_deg, e.lon_deg, 1e-5);
	EXPECT_NEAR(l.points.front().lat_deg, w.lat_deg, 1e-5);
}

TEST(ChartView, DrawsShallowDangersInTheAlertColourWithALabelAndDeepOnesSubdued)
{
	View v;
	overlay::Composer comp(kCam, quietSettings(), measure);
	overlay::DrawList dl;
	comp.compose(v.in, &dl);
	const overlay::Palette pal = overlay::palette(0);
	// The wreck ahead: 12 dots of its circle and its 4 strokes.
	EXPECT_EQ(linesNear(dl, pal.alert, pinhole(800, 20), 13), 16);
	EXPECT_TRUE(hasText(dl, "wreck 3.2 m"));
	// The drying obstruction: circle and dot, named.
	EXPECT_EQ(linesNear(dl, pal.alert, pinhole(600, -100), 13), 13);
	EXPECT_TRUE(hasText(dl, "obstruction, dries"));
	// The deep wreck: grey, small, no circle, no label.
	EXPECT_EQ(linesNear(dl, pal.alert, pinhole(1200, -200), 10), 0);
	EXPECT_EQ(linesNear(dl, overlay::withAlpha(pal.other, 0.6f), pinhole(1200, -200), 6), 4);
	EXPECT_FALSE(hasText(dl, "25.0"));
	// Nothing else in the alert colour (those behind, abeam, beyond range).
	int alert = 0;
	for (const overlay::Polyline &l : dl.lines)
		alert += sameColour(l.colour, pal.alert);
	EXPECT_EQ(alert, 16 + 13);
}

TEST(ChartView, DrawsTheCoastlineOnTheSeaWhereThePinholePutsIt)
{
	View v;
	overlay::Composer comp(kCam, quietSettings(), measure);
	overlay::DrawList dl;
	comp.compose(v.in, &dl);
	const overlay::Rgba shore = overlay::withAlpha(overlay::palette(0).other, 0.75f);
	double u_min = 1e9, u_max = -1e9, dv_max = 0;
	const double v_ref = pinhole(2800, 0).y();
	int lines = 0;
	for (const overlay::Polyline &l : dl.lines) {
		if (!sameColour(l.colour, shore))
			continue;
		lines++;
		for (const overlay::Vec2 &p : l.points) {
			u_min = std::min(u_min, (double)p.x);
			u_max = std::max(u_max, (double)p.x);
			dv_max = std::max(dv_max, std::fabs(p.y - v_ref));
		}
	}
	EXPECT_EQ(lines, 1);
	const double half = std::sqrt(kRange_m * kRange_m - 2800.0 * 2800.0);
	EXPECT_NEAR(u_min, pinhole(2800, -half).x(), 3.0);
	EXPECT_NEAR(u_max, pinhole(2800, half).x(), 3.0);
	EXPECT_LT(dv_max, 1.5);
}

TEST(ChartView, NothingOfTheChartWithoutAValidPoseAndFadedWhenUncertain)
{
	View v;
	overlay::Composer comp(kCam, quietSettings(), measure);
	overlay::DrawList dl;
	v.in.pose.valid = false;
	comp.compose(v.in, &dl);
	EXPECT_FALSE(hasText(dl, "wreck"));
	for (const overlay::Polyline &l : dl.lines)
		EXPECT_FALSE(sameColour(l.colour, overlay::palette(0).alert));
	v.in.pose.valid = true;
	v.in.pose.sigma_att_ned_deg = Eigen::Vector3d::Constant(3.0);
	comp.compose(v.in, &dl);
	EXPECT_EQ(linesNear(dl, overlay::withAlpha(overlay::palette(0).alert, 0.3f), pinhole(800, 20), 13), 16);
}

TEST(ChartView, TheSectorFollowsTheCameraAndABridgeKeepsItsClearance)
{
	View v;
	// Turned to starboard 90 deg: the sector looks east, the danger abeam
	// (index 2) is found and those ahead are not.
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(kLat, kLon);
	const Eigen::Matrix3d R_n_s = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
	const Eigen::Matrix3d R_s_c = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
	v.in.pose.R_e_s = R_e_n * R_n_s * rotationShipFromBody().transpose();
	v.in.pose.R_e_c = v.in.pose.R_e_s * R_s_c;
	const chart::Sector s = pipeline::cameraSector(v.in.pose, kCam);
	EXPECT_NEAR(s.centre_deg, 90.0, 1e-6);
	EXPECT_NEAR(s.half_width_deg, std::atan(kCam.cx() / kCam.fx()) * 180 / M_PI + pipeline::kChartSectorMargin_deg, 1e-9);
	ASSERT_GE(v.chartViewOk(false), 0);
	ASSERT_EQ(v.in.dangers.size(), 1u);
	EXPECT_EQ(v.in.dangers[0].id & 0xfffffu, 2u);

	chart::Shape bridge;
	bridge.id.object_class = "BRIDGE";
	bridge.geometry.kind = chart::GeometryKind::kLine;
	bridge.geometry.parts.push_back({{at(1000, -100), at(1000, 100)}, false});
	bridge.height_m = 41.5;
	bridge.height_source = chart::HeightSource::kVerclr;
	v.set.cells[0].shapes = {bridge};
	ASSERT_EQ(v.index.build(v.set), 0);
	v.in.pose = overlay_scene::levelPose();
	ASSERT_GE(v.chartViewOk(false), 0);
	ASSERT_EQ(v.in.chart_lines.size(), 1u);
	EXPECT_EQ(v.in.chart_lines[0].kind, overlay::ChartLineKind::kBridge);
	EXPECT_DOUBLE_EQ(v.in.chart_lines[0].height_m, 41.5);
	EXPECT_EQ(v.in.chart_lines[0].points.size(), 2u);
}

TEST(ChartView, AnAbsurdPositionGivesNothing)
{
	View v;
	for (const chart::LatLon &from : {chart::LatLon{NAN, kLon}, chart::LatLon{95.0, kLon}, chart::LatLon{kLat, INFINITY}}) {
		EXPECT_EQ(pipeline::chartView(v.set, v.index, from, kRange_m, {0, 60}, false, &v.hits, &v.in.dangers,
					      &v.in.chart_lines),
			  -EINVAL);
		EXPECT_TRUE(v.in.dangers.empty());
		EXPECT_TRUE(v.in.chart_lines.empty());
	}
	// A camera looking straight down: the whole circle.
	pose::PoseEstimate down = overlay_scene::levelPose();
	const Eigen::Matrix3d R_n_c = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished(); // z down
	down.R_e_c = rotationEcefFromNed(kLat, kLon) * R_n_c;
	EXPECT_EQ(pipeline::cameraSector(down, kCam).half_width_deg, 180.0);
}
