// SPDX-License-Identifier: MIT
// Charted lights and the chart panel in the overlay (docs/OVERLAY.md,
// "Lights", "Chart panel"): the flare in a flash and in an eclipse at two
// frame times, the character and the sector own ship is in on the label,
// the sector arcs on the sea, and the panel's chart line.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/composer.h>
#include <bb/overlay/light_symbols.h>
#include <bb/overlay/palette.h>

#include "overlay_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bb;
using namespace bb::overlay;

using overlay_scene::measure;

namespace {

constexpr double kLat = 47.29, kLon = -122.45, kCamH = 20.0; // Commencement Bay, a 20 m high camera

bb::pose::PoseEstimate levelPose(double heading_deg)
{
	return overlay_scene::levelPose(heading_deg, 0.05, kLat, kLon, kCamH);
}

OverlayTarget litAid(double north_m, double east_m, const std::string &character)
{
	OverlayTarget t;
	t.id = 0x40000001u;
	t.sources = kFromChart;
	t.role = TargetRole::kGreen;
	t.name = "Hylebos 1";
	const Eigen::Vector3d p =
		geodeticToEcef({kLat, kLon, 0}) + rotationEcefFromNed(kLat, kLon) * Eigen::Vector3d(north_m, east_m, 0);
	const Geodetic g = ecefToGeodetic(p);
	t.lat_deg = g.lat_deg;
	t.lon_deg = g.lon_deg;
	t.height_m = 1.5;
	t.size_m = 3;
	t.range_m = std::hypot(north_m, east_m);
	t.bearing_deg = rad2deg(wrapTwoPi(std::atan2(east_m, north_m)));
	t.light.character = character;
	return t;
}

const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

OverlaySettings quiet()
{
	OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	return s;
}

// The flare's fills (halo and disc) and its ring, told from the box's
// lines by being round and above the box.
struct Flare {
	int discs = 0, rings = 0;
	Rgba colour;
};
Flare flareOf(const DrawList &dl)
{
	Flare f;
	for (const Polygon &p : dl.fills)
		if (p.points.size() == 16) {
			f.discs++;
			f.colour = p.colour;
		}
	for (const Polyline &l : dl.lines)
		if (l.closed && l.points.size() == 16) {
			f.rings++;
			f.colour = l.colour;
		}
	return f;
}

} // namespace

TEST(LightOverlay, FlareFlashesByTheCharacterAtTheFrameTime)
{
	// GIVEN a green light "Fl G 4s" (0.5 s flash, 3.5 s dark) 800 m ahead,
	// and the frame's UTC known
	Composer c(kCam, quiet(), measure);
	FrameInput in;
	in.pose = levelPose(0);
	in.targets = {litAid(800, 0, "Fl G 4s")};
	DrawList dl;
	// WHEN the frame is 0.2 s into a period counted from 1970-01-01 UTC
	in.t_utc_ns = 1766342400LL * 1000000000LL + 200000000LL; // 2025-12-21T18:40:00.2Z; 1766342400 = 4 * 441585600
	c.compose(in, &dl);
	// THEN the flare is a lit disc in S-52's green above the box
	Flare on = flareOf(dl);
	EXPECT_EQ(on.discs, 1);
	EXPECT_EQ(on.rings, 0);
	const Palette pal = palette(0);
	EXPECT_FLOAT_EQ(on.colour.g, pal.starboard.g);
	EXPECT_FLOAT_EQ(on.colour.r, pal.starboard.r);
	// AND 2 s later, in the eclipse, only its ring
	in.t_utc_ns += 2000000000LL;
	c.compose(in, &dl);
	Flare off = flareOf(dl);
	EXPECT_EQ(off.discs, 0);
	EXPECT_EQ(off.rings, 1);
	// AND the label carries the character
	ASSERT_EQ(dl.texts.size(), 1u);
	EXPECT_NE(dl.texts[0].utf8.find("\nFl G 4s"), std::string::npos) << dl.texts[0].utf8;
	// AND without a UTC the frame's monotonic time gives the phase
	in.t_utc_ns = INT64_MIN;
	in.t_ns = 4000000000ull + 100000000ull;
	c.compose(in, &dl);
	EXPECT_EQ(flareOf(dl).discs, 1);
	in.t_ns = 4000000000ull + 1000000000ull;
	c.compose(in, &dl);
	EXPECT_EQ(flareOf(dl).discs, 0);
}

TEST(LightOverlay, ColoursAndSteadyLights)
{
	const Palette pal = palette(0);
	// S-52 flares: white and yellow lights yellow; others magenta.
	Composer c(kCam, quiet(), measure);
	FrameInput in;
	in.pose = levelPose(0);
	DrawList dl;
	in.targets = {litAid(800, 0, "F W")};
	c.compose(in, &dl);
	Flare f = flareOf(dl);
	EXPECT_EQ(f.discs, 1); // fixed: always lit
	EXPECT_FLOAT_EQ(f.colour.b, pal.cardinal.b);
	in.targets = {litAid(800, 0, "Mo(U) Bu 15s")}; // not a rhythm the parser knows: steady
	c.compose(in, &dl);
	f = flareOf(dl);
	EXPECT_EQ(f.discs, 1);
	EXPECT_GT(f.colour.b, 0.5f);
	EXPECT_GT(f.colour.r, 0.5f);
	in.targets = {litAid(800, 0, "")}; // unlit: no flare
	c.compose(in, &dl);
	f = flareOf(dl);
	EXPECT_EQ(f.discs + f.rings, 0);
	EXPECT_TRUE(lightFlashing("Q R 1s", 0.1));
	EXPECT_FALSE(lightFlashing("Q R 1s", 0.7));
	EXPECT_DOUBLE_EQ(lightPhaseTime_s(12500000000LL, 99), 12.5);
	EXPECT_DOUBLE_EQ(lightPhaseTime_s(INT64_MIN, 2500000000ull), 2.5);
}

TEST(LightOverlay, SectorOwnShipIsIn)
{
	// Browns Point Light's one sector (US5WA22M LIGHTS 022600019FFA0001:
	// Fl W 5s, SECTR1 2, SECTR2 217), and a red/white/green leading light.
	OverlayLight bp{"Fl W 5s", {{2, 217, "W", "Fl W 5s"}}};
	EXPECT_EQ(lightSectorAt(bp, 100), 0);
	EXPECT_EQ(lightSectorAt(bp, 2), 0);   // the limits belong to the sector
	EXPECT_EQ(lightSectorAt(bp, 217), 0);
	EXPECT_EQ(lightSectorAt(bp, 1.5), -1); // obscured
	EXPECT_EQ(lightSectorAt(bp, 300), -1);
	EXPECT_EQ(lightSectorAt(bp, NAN), -1);
	OverlayLight lead{"Oc W 4s", {{350, 358, "R", "Oc R 4s"}, {358, 2, "W", "Oc W 4s"}, {2, 10, "G", "Oc G 4s"}}};
	EXPECT_EQ(lightSectorAt(lead, 355), 0);
	EXPECT_EQ(lightSectorAt(lead, 359.5), 1); // across north
	EXPECT_EQ(lightSectorAt(lead, 0.5), 1);
	EXPECT_EQ(lightSectorAt(lead, 5), 2);
	EXPECT_EQ(lightSectorAt(lead, 180), -1);
	EXPECT_EQ(lightSectorAt(OverlayLight{"F R", {}}, 10), -1);
	EXPECT_TRUE(bearingInLightSector(358, 2, 360));
	EXPECT_FALSE(bearingInLightSector(358, 2, 3));

	// In the overlay: own ship sees the leading light on 355 (it is 1 km
	// off, bearing 355): the red sector's character and colour.
	Composer c(kCam, quiet(), measure);
	FrameInput in;
	in.pose = levelPose(355);
	OverlayTarget t = litAid(1000 * std::cos(deg2rad(355)), 1000 * std::sin(deg2rad(355)), "Oc W 4s");
	t.light = lead;
	in.targets = {t};
	in.t_utc_ns = 1000000000LL; // 1 s into the period: light (occulting)
	DrawList dl;
	c.compose(in, &dl);
	ASSERT_EQ(dl.texts.size(), 1u);
	EXPECT_NE(dl.texts[0].utf8.find("\nOc R 4s \xc2\xb7 in R sector"), std::string::npos) << dl.texts[0].utf8;
	const Flare f = flareOf(dl);
	EXPECT_EQ(f.discs, 1);
	EXPECT_FLOAT_EQ(f.colour.r, palette(0).port.r);
	EXPECT_FLOAT_EQ(f.colour.g, palette(0).port.g);
	// AND the sectors lie on the sea: thick coloured arcs and thin limits
	int arcs = 0;
	for (const Polyline &l : dl.lines)
		if (l.width_px == 4.0f)
			arcs++;
	EXPECT_GE(arcs, 1);
	// AND seen from astern of the light's sectors, it is obscured
	in.targets[0].bearing_deg = 180;
	c.compose(in, &dl);
	ASSERT_EQ(dl.texts.size(), 1u);
	EXPECT_NE(dl.texts[0].utf8.find("Oc W 4s \xc2\xb7 obscured here"), std::string::npos) << dl.texts[0].utf8;
	EXPECT_EQ(flareOf(dl).discs, 0);
	EXPECT_EQ(flareOf(dl).rings, 1);
}

TEST(LightOverlay, ChartPanelLine)
{
	OverlayChart ch;
	EXPECT_EQ(chartPanelText(ch), "no chart");
	ch.loaded = true;
	ch.cell = "US5WA22M";
	ch.edition = "40";
	ch.update = "4";
	ch.issue_date = "2020-06-26";
	EXPECT_EQ(chartPanelText(ch), "chart US5WA22M ed 40 upd 4 2020-06-26"); // position not known
	ch.located = true;
	EXPECT_EQ(chartPanelText(ch), "own ship outside chart coverage");
	ch.covered = true;
	ch.zoc = "B";
	EXPECT_EQ(chartPanelText(ch), "chart US5WA22M ed 40 upd 4 2020-06-26 \xc2\xb7 ZOC B");
	ch.zoc = "";
	EXPECT_EQ(chartPanelText(ch), "chart US5WA22M ed 40 upd 4 2020-06-26 \xc2\xb7 ZOC not charted");

	// In the state panel, its own line.
	OverlaySettings s = quiet();
	s.state_panel = true;
	Composer c(kCam, s, measure);
	FrameInput in;
	in.pose = levelPose(0);
	in.chart = ch;
	in.chart.zoc = "A1";
	DrawList dl;
	c.compose(in, &dl);
	bool found = false;
	for (const Text &t : dl.texts)
		found |= t.utf8.find("\nchart US5WA22M ed 40 upd 4 2020-06-26 \xc2\xb7 ZOC A1") != std::string::npos;
	EXPECT_TRUE(found);
}
