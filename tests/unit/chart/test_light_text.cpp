// SPDX-License-Identifier: MIT
// Light characters as chart text (bb/chart/light_text.h): hand-made records
// for the abbreviations, groups and malformed input, and the real LIGHTS of
// the NOAA cell US5WA22M against their attributes in GDAL's reference
// navaids_summary.csv (COLOUR, LITCHR, SIGPER columns).
#include "chart_test_util.h"

#include <bb/chart/chart_loader.h>
#include <bb/chart/light_text.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace bb::chart {
namespace {

LightCharacter light(int litchr, const std::string &colour, const std::string &siggrp, double sigper_s)
{
	LightCharacter l;
	l.litchr = litchr;
	l.colour = colour;
	l.siggrp = siggrp;
	l.sigper_s = sigper_s;
	return l;
}

TEST(LightText, Abbreviations)
{
	EXPECT_EQ(lightCharacterText(light(2, "3", "(2)", 6.0)), "Fl(2) R 6s");
	EXPECT_EQ(lightCharacterText(light(2, "4", "(1)", 4.0)), "Fl G 4s");
	EXPECT_EQ(lightCharacterText(light(2, "4", "()", 2.5)), "Fl G 2.5s");
	EXPECT_EQ(lightCharacterText(light(1, "6", "", NAN)), "F Y");
	EXPECT_EQ(lightCharacterText(light(1, "6", "", 4.0)), "F Y"); // a fixed light has no period
	EXPECT_EQ(lightCharacterText(light(4, "1", "(6)", 15.0)), "Q(6) W 15s");
	EXPECT_EQ(lightCharacterText(light(25, "1", "(6)(1)", 15.0)), "Q(6)+LFl W 15s");
	EXPECT_EQ(lightCharacterText(light(7, "3", "", 6.0)), "Iso R 6s");
	EXPECT_EQ(lightCharacterText(light(8, "4", "(2+1)", 12.0)), "Oc(2+1) G 12s");
	EXPECT_EQ(lightCharacterText(light(12, "6", "(U)", 15.0)), "Mo(U) Y 15s");
	EXPECT_EQ(lightCharacterText(light(5, "5", "", NAN)), "VQ Bu");
	EXPECT_EQ(lightCharacterText(light(19, "1,3", "", 10.0)), "Al.Fl WR 10s");
	EXPECT_EQ(lightCharacterText(light(3, "", "", 10.0)), "LFl 10s"); // colour not charted
}

TEST(LightText, UnknownOrMalformedIsEmpty)
{
	EXPECT_EQ(lightCharacterText(light(0, "1", "", 4.0)), "");   // LITCHR not charted
	EXPECT_EQ(lightCharacterText(light(21, "1", "", 4.0)), "");  // not an S-57 value
	EXPECT_EQ(lightCharacterText(light(-3, "1", "", 4.0)), "");
	EXPECT_EQ(lightCharacterText(light(2, "1", "(2", 4.0)), ""); // unclosed group
	EXPECT_EQ(lightCharacterText(light(2, "1", "2", 4.0)), "");
	EXPECT_EQ(lightCharacterText(light(2, "1", "(2)(3)", 4.0)), ""); // two groups, one rhythm
	EXPECT_EQ(lightCharacterText(light(25, "1", "(6)(1)(2)", 4.0)), "");
	EXPECT_EQ(lightCharacterText(light(2, "1", "(2;x)", 4.0)), "");
	EXPECT_EQ(lightCharacterText(light(2, "1", std::string(40, '('), 4.0)), "");
	// An absurd period or colour is left out, the rest stands.
	EXPECT_EQ(lightCharacterText(light(2, "1", "", -4.0)), "Fl W");
	EXPECT_EQ(lightCharacterText(light(2, "1", "", 1e9)), "Fl W");
	EXPECT_EQ(lightCharacterText(light(2, "2,x,,99,3", "", 4.0)), "Fl R 4s");
	EXPECT_EQ(lightColourText("1,3,4"), "WRG");
	EXPECT_EQ(lightColourText(""), "");
}

// The cell's LIGHTS: a few by LNAM with the text their attributes give
// (reference CSV: LITCHR 2, COLOUR 1, SIGPER 5.0 is "Fl W 5s"), and every
// one of the 29 has a text.
TEST(LightText, NoaaCell)
{
	Cell cell;
	std::vector<ChartError> errors;
	ASSERT_EQ(loadCell(test::kCell, LoadOptions(), cell, errors), 0);
	std::map<std::string, std::string> by_lnam;
	int lights = 0;
	for (const Aid &a : cell.aids) {
		if (a.id.object_class != "LIGHTS")
			continue;
		lights++;
		by_lnam[a.id.lnam] = lightCharacterText(a.light);
		EXPECT_FALSE(by_lnam[a.id.lnam].empty()) << a.id.lnam;
	}
	EXPECT_EQ(lights, 29);
	EXPECT_EQ(by_lnam["022600019FFA0001"], "Fl W 5s");  // RCID 68, HEIGHT 11.5, VALNMR 14
	EXPECT_EQ(by_lnam["022600019FD20001"], "Iso R 6s"); // RCID 59
	EXPECT_EQ(by_lnam["02260001A0020001"], "Q Y 1s");   // RCID 61
	EXPECT_EQ(by_lnam["022622AC04503039"], "Oc G 4s");  // RCID 70
	EXPECT_EQ(by_lnam["02263C1469013039"], "F Y");      // RCID 56
	EXPECT_EQ(by_lnam["022600019FEB0001"], "Fl R 4s");  // RCID 67, on Blair Waterway buoy 2
}

} // namespace
} // namespace bb::chart
