// SPDX-License-Identifier: MIT
// AIS aids to navigation on the picture (docs/OVERLAY.md, "AIS aids to
// navigation"): a virtual aid is a diamond and never a box, an aid off
// position is drawn and flagged in the caution colour, an AIS aid the
// chart does not have and a charted aid whose AIS position is elsewhere
// say so in their labels.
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


// An aid 400 m ahead, from SOURCES.
OverlayTarget aidAhead(uint32_t sources)
{
	OverlayTarget t;
	t.id = 7;
	t.sources = sources;
	t.role = TargetRole::kIsolatedDanger;
	t.name = "WRECK";
	const Eigen::Vector3d p = geodeticToEcef({kLat, kLon, 0}) + rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(400, 0, 0);
	const Geodetic g = ecefToGeodetic(p);
	t.lat_deg = g.lat_deg;
	t.lon_deg = g.lon_deg;
	t.height_m = 0;
	t.size_m = 3;
	t.range_m = 400;
	t.bearing_deg = 0;
	return t;
}

const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

struct Drawn {
	DrawList dl;
	std::string label;
	Composer::Stats st;
};

Drawn compose(const OverlayTarget &t)
{
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose();
	in.targets = {t};
	Drawn d;
	c.compose(in, &d.dl, &d.st);
	EXPECT_EQ(d.st.targets_drawn, 1);
	for (const Text &x : d.dl.texts)
		if (x.utf8.find("WRECK") != std::string::npos)
			d.label = x.utf8;
	return d;
}

// Segments of the symbol (lines that are not the label's leader) that are
// horizontal or vertical: the sides of a box, its brackets or its dashes.
int axisAlignedSegments(const DrawList &dl)
{
	int n = 0;
	for (const Polyline &l : dl.lines) {
		const size_t m = l.points.size();
		for (size_t i = 0; i + 1 < m + (l.closed ? 1 : 0); i++) {
			const Vec2 a = l.points[i], b = l.points[(i + 1) % m];
			if (std::hypot(b.x - a.x, b.y - a.y) > 1 && (std::fabs(a.x - b.x) < 0.01f || std::fabs(a.y - b.y) < 0.01f))
				n++;
		}
	}
	return n;
}

bool sameColour(Rgba a, Rgba b)
{
	return std::fabs(a.r - b.r) < 1e-4f && std::fabs(a.g - b.g) < 1e-4f && std::fabs(a.b - b.b) < 1e-4f;
}

} // namespace

TEST(AtonOverlay, VirtualAidIsADiamondWithoutBoxLines)
{
	// GIVEN a physical AIS aid: its dashed box is axis-aligned
	OverlayTarget t = aidAhead(kFromAis);
	EXPECT_GT(axisAlignedSegments(compose(t).dl), 4);
	// WHEN the same aid is virtual, charted or not
	for (uint32_t src : {unsigned(kFromAis), unsigned(kFromAis | kFromChart)}) {
		t = aidAhead(src);
		t.virtual_aid = true;
		const Drawn d = compose(t);
		// THEN one closed four-cornered outline, its corners on the box's
		// middles (a diamond), and no box, bracket or dash
		int diamonds = 0;
		for (const Polyline &l : d.dl.lines)
			if (l.closed && l.points.size() == 4 && std::fabs(l.points[0].x - l.points[2].x) < 0.01f &&
			    std::fabs(l.points[1].y - l.points[3].y) < 0.01f && l.points[1].x > l.points[3].x + 10 &&
			    l.points[2].y > l.points[0].y + 10)
				diamonds++;
		EXPECT_EQ(diamonds, 1);
		EXPECT_EQ(axisAlignedSegments(d.dl), 0);
		EXPECT_NE(d.label.find("virtual AIS AtoN"), std::string::npos) << d.label;
		EXPECT_EQ(d.label.find("not charted") != std::string::npos, src == kFromAis) << d.label;
	}
}

TEST(AtonOverlay, OffPositionIsFlaggedInTheCautionColour)
{
	const Palette pal = palette(0);
	OverlayTarget t = aidAhead(kFromAis | kFromChart);
	Drawn d = compose(t);
	EXPECT_EQ(d.label.find("OFF POSITION"), std::string::npos);
	ASSERT_FALSE(d.dl.lines.empty());
	EXPECT_TRUE(sameColour(d.dl.lines[0].colour, pal.danger));
	t.off_position = true;
	d = compose(t);
	ASSERT_FALSE(d.dl.lines.empty());
	for (const Polyline &l : d.dl.lines)
		EXPECT_TRUE(sameColour(l.colour, pal.caution));
	// The label's third line is OFF POSITION in the caution colour, drawn
	// over the label (after it) where the label has left it blank.
	ASSERT_FALSE(d.label.empty());
	EXPECT_EQ(d.label.find("OFF POSITION"), std::string::npos) << d.label;
	EXPECT_NE(d.label.find("\n     "), std::string::npos) << d.label;
	const Text *label = nullptr, *flag = nullptr;
	for (const Text &x : d.dl.texts) {
		if (x.utf8.find("WRECK") != std::string::npos)
			label = &x;
		if (x.utf8 == "OFF POSITION")
			flag = &x;
	}
	ASSERT_NE(label, nullptr);
	ASSERT_NE(flag, nullptr);
	EXPECT_GT(flag, label);
	EXPECT_TRUE(sameColour(flag->colour, pal.caution));
	EXPECT_TRUE(flag->bold);
	EXPECT_FLOAT_EQ(flag->pos.x, label->pos.x);
	// Two lines (name, range) above it: 15 px font, 1.25 em a line.
	EXPECT_FLOAT_EQ(flag->pos.y, label->pos.y + 2 * 1.25f * 15);
}

TEST(AtonOverlay, UnchartedAisAidSaysItIsNotOnTheChart)
{
	Drawn d = compose(aidAhead(kFromAis));
	EXPECT_NE(d.label.find("\nAIS AtoN, not charted"), std::string::npos) << d.label;
	EXPECT_EQ(d.label.find("AIS only"), std::string::npos) << d.label;
	// A charted aid, with or without its AIS part, is not flagged.
	for (uint32_t src : {unsigned(kFromChart), unsigned(kFromChart | kFromAis)}) {
		d = compose(aidAhead(src));
		EXPECT_EQ(d.label.find("not charted"), std::string::npos) << d.label;
	}
}

TEST(AtonOverlay, ChartedAidWithAFarAisPositionSaysByHowMuch)
{
	OverlayTarget t = aidAhead(kFromChart | kFromAis);
	EXPECT_EQ(compose(t).label.find("AIS pos."), std::string::npos);
	t.ais_offset_m = 84.6;
	EXPECT_NE(compose(t).label.find("\nAIS pos. differs 85 m"), std::string::npos) << compose(t).label;
}

TEST(SeenMarks, SymbolGoesWhereTheCameraSawItWithTicks)
{
	// Vision associated a detection with the aid (docs/VISION.md): its box
	// is centred on the detection, not on the projection, and carries four
	// ticks toward its centre that an unseen aid does not have.
	OverlayTarget t = aidAhead(kFromChart);
	const Drawn plain = compose(t);
	ASSERT_EQ(plain.st.centres.size(), 1u);
	const Vec2 projected = plain.st.centres[0].second;
	t.seen = true;
	t.seen_u_px = projected.x + 7;
	t.seen_v_px = projected.y - 3;
	const Drawn seen = compose(t);
	ASSERT_EQ(seen.st.centres.size(), 1u);
	EXPECT_NEAR(seen.st.centres[0].second.x, projected.x + 7, 1e-3);
	EXPECT_NEAR(seen.st.centres[0].second.y, projected.y - 3, 1e-3);
	EXPECT_EQ(axisAlignedSegments(seen.dl), axisAlignedSegments(plain.dl) + 4);
}
