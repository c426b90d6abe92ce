// SPDX-License-Identifier: MIT
// The AIS safety text banner (docs/OVERLAY.md, "AIS safety text"): sender,
// name, addressee, text and age per line, the newest first, at most
// safety_lines of them and "+k more", on the alert colour, with or
// without a pose, never over the integrity banner.
#include <bb/overlay/composer.h>
#include <bb/overlay/palette.h>

#include "overlay_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bb;
using namespace bb::overlay;

using namespace overlay_scene;

namespace {

const CameraModel kCam(1920, 880, 796.32, 748.41, 961.72, 438.60, {0, 0, 0, 0, 0});

OverlaySafetyText text(uint32_t mmsi, const char *name, const char *t, double age_s)
{
	OverlaySafetyText m;
	m.mmsi = mmsi;
	m.name = name;
	m.text = t;
	m.age_s = age_s;
	return m;
}

const Text *find(const DrawList &dl, const char *what)
{
	for (const Text &t : dl.texts)
		if (t.utf8.find(what) != std::string::npos)
			return &t;
	return nullptr;
}

DrawList compose(const FrameInput &in, OverlaySettings s = {})
{
	s.state_panel = false;
	Composer c(kCam, s, measure);
	DrawList dl;
	c.compose(in, &dl, nullptr);
	return dl;
}

} // namespace

TEST(SafetyBanner, NewestTextsFirstWithSenderNameAndAge)
{
	FrameInput in; // no pose: the banner is screen-relative, shown anyway
	in.safety = {text(710001234, "NORDIC STAR", "BUOY ADRIFT NEAR CANAL 5", 12.4),
		     text(710009876, "", "DIVERS DOWN", 190)};
	const DrawList dl = compose(in);
	const Text *b = find(dl, "AIS SAFETY");
	ASSERT_NE(b, nullptr);
	EXPECT_EQ(b->utf8, "AIS SAFETY 710001234 NORDIC STAR: BUOY ADRIFT NEAR CANAL 5  (12 s ago)\n"
			   "AIS SAFETY 710009876: DIVERS DOWN  (3 min ago)");
	EXPECT_EQ(b->anchor, Anchor::kTopCentre);
	EXPECT_FLOAT_EQ(b->pos.x, 960.0f);
	const Palette pal = palette(0);
	EXPECT_FLOAT_EQ(b->background.r, pal.alert.r);
	EXPECT_FLOAT_EQ(b->background.g, pal.alert.g);
	// It goes below the integrity banner ("NO POSE"), not over it.
	const Text *integrity = find(dl, "NO POSE");
	ASSERT_NE(integrity, nullptr);
	EXPECT_GT(b->pos.y, integrity->pos.y + measure(integrity->utf8, integrity->size_px, true).y);
}

TEST(SafetyBanner, AtMostSafetyLinesThenHowManyMore)
{
	FrameInput in;
	for (int i = 0; i < 5; i++)
		in.safety.push_back(text(710000001 + i, "", ("TEXT " + std::to_string(i)).c_str(), i));
	OverlaySettings s;
	s.safety_lines = 2;
	const DrawList dl = compose(in, s);
	const Text *b = find(dl, "AIS SAFETY");
	ASSERT_NE(b, nullptr);
	EXPECT_EQ(b->utf8, "AIS SAFETY 710000001: TEXT 0  (0 s ago)\nAIS SAFETY 710000002: TEXT 1  (1 s ago)\n+3 more");
}

TEST(SafetyBanner, AddressedTextsSayToWhomAndLongTextsAreCut)
{
	FrameInput in;
	OverlaySafetyText a = text(710001234, "", "KEEP CLEAR", 1);
	a.addressed = true;
	a.dest_mmsi = 710005555;
	OverlaySafetyText own = text(710001234, "", "CALL CH 16", 2);
	own.addressed = true;
	own.dest_mmsi = 710007777;
	own.to_own = true;
	in.safety = {a, own, text(710009876, "", std::string(200, 'W').c_str(), 3)};
	OverlaySettings s;
	s.safety_chars = 20;
	const DrawList dl = compose(in, s);
	const Text *b = find(dl, "AIS SAFETY");
	ASSERT_NE(b, nullptr);
	EXPECT_EQ(b->utf8, "AIS SAFETY 710001234 to 710005555: KEEP CLEAR  (1 s ago)\n"
			   "AIS SAFETY 710001234 to own ship: CALL CH 16  (2 s ago)\n"
			   "AIS SAFETY 710009876: " + std::string(17, 'W') + "...  (3 s ago)");
}

TEST(SafetyBanner, NothingInForceNoBanner)
{
	FrameInput in;
	const DrawList dl = compose(in);
	EXPECT_EQ(find(dl, "AIS SAFETY"), nullptr);
}
