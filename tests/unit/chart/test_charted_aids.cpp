// SPDX-License-Identifier: MIT
// Chart buoys and beacons into the nav target table's ChartedAid entries,
// merged with the configuration's aids.
#include "chart_test_util.h"

#include <bb/chart/chart_loader.h>
#include <bb/chart/charted_aids.h>
#include <bb/core/light_character.h>
#include <bb/nav/target_table.h>

#include <gtest/gtest.h>

#include <map>

namespace bb::chart {
namespace {

ChartSet loadTheCell()
{
	ChartSet set;
	std::vector<ChartError> errors;
	EXPECT_EQ(loadCharts({test::kCell}, {}, set, errors), 0);
	return set;
}

const ChartedAidEntry *byName(const std::vector<ChartedAidEntry> &v, const std::string &name)
{
	for (const ChartedAidEntry &e : v)
		if (e.aid.name == name)
			return &e;
	return nullptr;
}

TEST(ChartedAids, BuoysAndBeaconsOfTheCellWithTheirCategories)
{
	const ChartSet set = loadTheCell();
	// The cell says IALA B (M_NSYS MARSYS 2): the caller's A is not used.
	EXPECT_EQ(set.cells.at(0).meta.marsys, 2);
	const std::vector<ChartedAidEntry> m = mergeChartedAids({}, set, IalaRegion::kA);
	// 3 BOYLAT + 10 BOYSPP + 5 BCNLAT + 25 BCNSPP, and the one lit landmark
	// (Browns Point Light, a light); lights on those, daymarks and unlit
	// landmarks are not targets of their own.
	EXPECT_EQ(m.size(), 44u);
	const ChartedAidEntry *b1 = byName(m, "Hylebos Waterway Lighted Buoy 1");
	ASSERT_TRUE(b1);
	EXPECT_EQ(b1->aid.type, AidType::kLateralPort); // CATLAM 1; green (COLOUR 4) in region B
	EXPECT_EQ(b1->aid.region, IalaRegion::kB);
	EXPECT_EQ(b1->source, "chart US5WA22M.000 BOYLAT LNAM 02260001A0250001");
	EXPECT_NEAR(b1->aid.lat_deg, 47.2872345, 1e-7);
	EXPECT_NEAR(b1->aid.lon_deg, -122.4127682, 1e-7);
	EXPECT_DOUBLE_EQ(b1->aid.height_m, 2.0); // no HEIGHT charted: the buoy default
	const ChartedAidEntry *b6 = byName(m, "Blair Waterway Light 6");
	ASSERT_TRUE(b6);
	EXPECT_EQ(b6->aid.type, AidType::kLateralStarboard);
	const ChartedAidEntry *t8 = byName(m, "Port of Tacoma Terminal #8 Light A");
	ASSERT_TRUE(t8);
	EXPECT_EQ(t8->aid.type, AidType::kSpecial);
	EXPECT_DOUBLE_EQ(t8->aid.height_m, 4.8); // its light's HEIGHT
	// "Tacoma Harbor Regulatory Buoy" is charted three times: made unique.
	EXPECT_EQ(byName(m, "Tacoma Harbor Regulatory Buoy"), nullptr);
	EXPECT_TRUE(byName(m, "Tacoma Harbor Regulatory Buoy (02261C07D4B33039)"));
	// Unnamed: class and LNAM.
	EXPECT_TRUE(byName(m, "BCNSPP 022600019FE30001"));
	std::map<std::string, int> names;
	for (const ChartedAidEntry &e : m)
		EXPECT_EQ(++names[e.aid.name], 1) << e.aid.name;

	// The target table takes them.
	nav::TargetTable table;
	EXPECT_EQ(table.init(aidsOf(m)), 0);
	EXPECT_EQ(table.targets().size(), 44u);
}

TEST(ChartedAids, TheConfigurationWins)
{
	const ChartSet set = loadTheCell();
	ChartedAid by_name; // same name, moved: the operator's correction
	by_name.name = "hylebos waterway lighted buoy 1";
	by_name.lat_deg = 47.2873;
	by_name.lon_deg = -122.4128;
	by_name.type = AidType::kLateralPort;
	ChartedAid by_place; // another name, 3 m from Blair Waterway Light 5
	by_place.name = "B5";
	by_place.lat_deg = 47.2718169 + 3.0 / 111200;
	by_place.lon_deg = -122.4014847;
	by_place.type = AidType::kLateralPort;
	ChartedAid elsewhere;
	elsewhere.name = "Galheta";
	elsewhere.lat_deg = -25.6;
	elsewhere.lon_deg = -48.3;
	elsewhere.type = AidType::kSafeWater;
	const std::vector<ChartedAidEntry> m = mergeChartedAids({by_name, by_place, elsewhere}, set, IalaRegion::kB);
	ASSERT_EQ(m.size(), 44u - 2 + 3);
	EXPECT_EQ(m[0].source, "config");
	EXPECT_EQ(m[1].source, "config");
	EXPECT_EQ(m[2].aid.name, "Galheta");
	EXPECT_EQ(byName(m, "Hylebos Waterway Lighted Buoy 1"), nullptr);
	EXPECT_EQ(byName(m, "Blair Waterway Light 5"), nullptr);
	EXPECT_NE(m[3].source, "config");
}

// The lights on the cell's buoys and beacons (reference CSV: the LIGHTS
// row at the structure's position), and a hand-made sectored light.
TEST(ChartedAids, LightsOnTheirStructures)
{
	const ChartSet set = loadTheCell();
	const std::vector<ChartedAidEntry> m = mergeChartedAids({}, set, IalaRegion::kA);
	const ChartedAidEntry *b1 = byName(m, "Hylebos Waterway Lighted Buoy 1");
	ASSERT_TRUE(b1);
	EXPECT_EQ(b1->aid.light, "Fl G 4s"); // LIGHTS 02260EE6D4F53039: COLOUR 4, LITCHR 2, SIGPER 4
	const ChartedAidEntry *b2 = byName(m, "Blair Waterway Lighted Buoy 2");
	ASSERT_TRUE(b2);
	EXPECT_EQ(b2->aid.light, "Fl R 4s"); // LIGHTS 022600019FEB0001
	const ChartedAidEntry *t8 = byName(m, "Port of Tacoma Terminal #8 Light A");
	ASSERT_TRUE(t8);
	EXPECT_EQ(t8->aid.light, "Q Y 1s");
	// The lighthouse: LNDMRK 0226A7CF04C53039 with LIGHTS 022600019FFA0001
	// (Fl W 5s, SECTR1 2, SECTR2 217, VALNMR 14) on it.
	const ChartedAidEntry *bp = byName(m, "Browns Point Light");
	ASSERT_TRUE(bp);
	EXPECT_EQ(bp->aid.type, AidType::kLight);
	EXPECT_EQ(bp->source, "chart US5WA22M.000 LNDMRK LNAM 0226A7CF04C53039");
	EXPECT_EQ(bp->aid.light, "Fl W 5s"); // its only light is sectored: the sector's character
	ASSERT_EQ(bp->aid.light_sectors.size(), 1u);
	EXPECT_DOUBLE_EQ(bp->aid.light_sectors[0].sectr1_deg, 2);
	EXPECT_DOUBLE_EQ(bp->aid.light_sectors[0].sectr2_deg, 217);
	EXPECT_EQ(bp->aid.light_sectors[0].colour, "W");
	EXPECT_DOUBLE_EQ(bp->aid.light_sectors[0].range_nmi, 14);
	int lit = 0;
	for (const ChartedAidEntry &e : m) {
		if (e.aid.name != "Browns Point Light") {
			EXPECT_TRUE(e.aid.light_sectors.empty()) << e.aid.name; // the cell's one sectored light
		}
		if (e.aid.light.empty())
			continue;
		lit++;
		bb::core::LightSignal s;
		std::string why;
		EXPECT_EQ(bb::core::parseLightCharacter(e.aid.light, &s, &why), 0) << e.aid.light << ": " << why;
	}
	EXPECT_EQ(lit, 29); // every LIGHTS of the cell stands on one of them

	// A beacon with a white sector between a red and a green one, and an
	// all-round light above them.
	ChartSet hand;
	hand.cells.resize(1);
	Cell &c = hand.cells[0];
	c.meta.dsnm = "XX5TEST.000";
	Aid bcn;
	bcn.id = {"BCNSPP", "0000000000000001", 1, "Leading Beacon"};
	bcn.position = {47.0, -122.0};
	bcn.height_m = 8;
	auto light = [](uint32_t rcid, const char *colour, double s1, double s2) {
		Aid l;
		l.id = {"LIGHTS", "00000000000000" + std::to_string(10 + rcid), rcid, ""};
		l.position = {47.0, -122.0};
		l.light.colour = colour;
		l.light.litchr = 8;
		l.light.sigper_s = 4;
		l.light.sectr1_deg = s1;
		l.light.sectr2_deg = s2;
		l.light.valnmr_nmi = 6;
		l.structure = 0;
		return l;
	};
	c.aids = {bcn, light(2, "3", 350, 358), light(3, "1", 358, 2), light(4, "4", 2, 10), light(5, "6", NAN, NAN),
		  light(6, "1", 0, 360)};
	c.aids[0].attached = {1, 2, 3, 4, 5, 9}; // 9: out of range, skipped
	// A light on no structure is a target of its own (AidType::kLight).
	c.aids.push_back(light(7, "3", NAN, NAN));
	c.aids.back().structure = -1;
	c.aids.back().id.objnam = "Pier Light";
	c.aids.back().position = {47.01, -122.0};
	const std::vector<ChartedAidEntry> h = mergeChartedAids({}, hand, IalaRegion::kA);
	ASSERT_EQ(h.size(), 2u);
	EXPECT_EQ(h[1].aid.name, "Pier Light");
	EXPECT_EQ(h[1].aid.type, AidType::kLight);
	EXPECT_EQ(h[1].aid.light, "Oc R 4s");
	EXPECT_TRUE(h[1].aid.light_sectors.empty());
	EXPECT_EQ(h[0].aid.light, "Oc Y 4s"); // the first all-round light (0..360 is all round too)
	ASSERT_EQ(h[0].aid.light_sectors.size(), 3u);
	EXPECT_EQ(h[0].aid.light_sectors[0].colour, "R");
	EXPECT_DOUBLE_EQ(h[0].aid.light_sectors[0].sectr1_deg, 350);
	EXPECT_EQ(h[0].aid.light_sectors[1].character, "Oc W 4s");
	EXPECT_DOUBLE_EQ(h[0].aid.light_sectors[1].sectr2_deg, 2);
	EXPECT_EQ(h[0].aid.light_sectors[2].colour, "G");
	EXPECT_DOUBLE_EQ(h[0].aid.light_sectors[2].range_nmi, 6);
}

TEST(ChartedAids, Categories)
{
	Aid a;
	a.id.object_class = "BOYLAT";
	for (int cat : {1, 2, 3, 4, 0}) {
		a.category = cat;
		const std::optional<AidType> t = aidTypeOf(a);
		if (cat == 0) {
			EXPECT_FALSE(t);
			continue;
		}
		const AidType want[] = {AidType::kLateralPort, AidType::kLateralStarboard, AidType::kPreferredChannelPort,
					AidType::kPreferredChannelStarboard};
		ASSERT_TRUE(t);
		EXPECT_EQ(*t, want[cat - 1]);
	}
	a.id.object_class = "BCNCAR";
	a.category = 3;
	EXPECT_EQ(aidTypeOf(a), AidType::kCardinalS);
	a.id.object_class = "BOYISD";
	EXPECT_EQ(aidTypeOf(a), AidType::kIsolatedDanger);
	a.id.object_class = "BOYSAW";
	EXPECT_EQ(aidTypeOf(a), AidType::kSafeWater);
	a.id.object_class = "LIGHTS";
	EXPECT_FALSE(aidTypeOf(a));
	a.id.object_class = "LNDMRK";
	EXPECT_FALSE(aidTypeOf(a));
}

} // namespace
} // namespace bb::chart
