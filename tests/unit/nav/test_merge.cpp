// SPDX-License-Identifier: MIT
// Merge rules of the target table (docs/NAV.md, "Merge rules").
#include "nav_test_util.h"

#include <gtest/gtest.h>

#include <cerrno>

namespace bb::nav {
namespace {

using namespace test;

constexpr uint32_t kAidMmsi = 992351001;
constexpr uint32_t kShipMmsi = 235012345;

std::vector<ChartedAid> twoBuoys()
{
	return {charted("Nab Tower", offset(0, 1000), AidType::kCardinalE, 27.0),
		charted("P1", offset(300, 1000), AidType::kLateralPort)};
}

TEST(NavMerge, ChartedAidsGetStableIdsInConfigOrder)
{
	TargetTable table;
	ASSERT_EQ(table.init(twoBuoys()), 0);
	const auto t = table.targets();
	ASSERT_EQ(t.size(), 2u);
	EXPECT_EQ(t[0].id, 0u);
	EXPECT_EQ(t[0].name, "Nab Tower");
	EXPECT_EQ(t[0].kind, TargetKind::kAid);
	EXPECT_EQ(t[0].sources, kSourceCharted);
	EXPECT_EQ(t[0].aid_type, AidType::kCardinalE);
	EXPECT_DOUBLE_EQ(t[0].height_m, 27.0);
	EXPECT_EQ(t[1].id, 1u);
	EXPECT_EQ(t[1].mmsi, 0u);
}

TEST(NavMerge, AisAidMatchesChartedAidByNameIgnoringCaseAndSpaces)
{
	// GIVEN two charted aids
	TargetTable table;
	ASSERT_EQ(table.init(twoBuoys()), 0);
	// WHEN an AIS aid named like the first reports 20 m from it
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(20, 1000), "NAB  TOWER", 10)), 0);
	// THEN it is the charted aid, from both sources, chart name and position kept
	const Target *a = table.findAid(0);
	ASSERT_NE(a, nullptr);
	EXPECT_EQ(table.targets().size(), 2u);
	EXPECT_EQ(a->sources, kSourceCharted | kSourceAis);
	EXPECT_EQ(a->mmsi, kAidMmsi);
	EXPECT_EQ(a->name, "Nab Tower");
	EXPECT_EQ(a->aid_type, AidType::kCardinalE);
	EXPECT_EQ(a->ais_aid_type, 10);
	EXPECT_NEAR(a->lat_deg, offset(0, 1000).lat_deg, 1e-12);
	EXPECT_NEAR(a->ais_lon_deg, offset(20, 1000).lon_deg, 1e-12);
	EXPECT_FALSE(a->ais_position_disagrees);
	EXPECT_EQ(table.counters().aids_matched, 1u);
}

TEST(NavMerge, AisAidMatchesNearestChartedAidByPositionWithinRadius)
{
	TargetTable table;
	std::vector<ChartedAid> aids = twoBuoys();
	aids.push_back(charted("P3", offset(340, 1000)));
	ASSERT_EQ(table.init(aids), 0);
	// 30 m from P1, 10 m from P3, a name the chart does not have
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(330, 1000), "WIND FARM 7")), 0);
	EXPECT_EQ(table.findAid(1)->sources, kSourceCharted);
	const Target *p3 = table.findAid(2);
	EXPECT_EQ(p3->sources, kSourceCharted | kSourceAis);
	EXPECT_EQ(p3->name, "P3");
	EXPECT_FALSE(p3->ais_position_disagrees);
}

TEST(NavMerge, AisAidBeyondRadiusWithOtherNameIsAisOnly)
{
	TargetTable table;
	ASSERT_EQ(table.init(twoBuoys()), 0);
	// 70 m from P1: outside the default 50 m
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(370, 1000), "NEW WRECK", 4)), 0);
	ASSERT_EQ(table.targets().size(), 3u);
	const Target *a = table.findAid(2); // the next id after the charted aids
	ASSERT_NE(a, nullptr);
	EXPECT_EQ(a->sources, kSourceAis);
	EXPECT_EQ(a->name, "NEW WRECK");
	EXPECT_EQ(a->aid_type, AidType::kEmergencyWreck);
	EXPECT_NEAR(a->lat_deg, offset(370, 1000).lat_deg, 1e-12);
	EXPECT_TRUE(std::isnan(a->ais_lat_deg));
	EXPECT_EQ(table.findAid(1)->sources, kSourceCharted);

	// A larger configured radius takes it in.
	NavDisplayParams p;
	p.match_radius_m = 100;
	ASSERT_EQ(table.init(twoBuoys(), p), 0);
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(370, 1000), "NEW WRECK", 4)), 0);
	EXPECT_EQ(table.targets().size(), 2u);
	EXPECT_EQ(table.findAid(1)->sources, kSourceCharted | kSourceAis);
}

TEST(NavMerge, FarAisPositionOfNamedAidIsFlaggedAndBothPositionsKept)
{
	TargetTable table;
	ASSERT_EQ(table.init(twoBuoys()), 0);
	// GIVEN the Nab Tower's AIS reports 200 m south-west of the chart
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(-141, 859), "Nab Tower")), 0);
	const Target *a = table.findAid(0);
	EXPECT_EQ(a->sources, kSourceCharted | kSourceAis);
	EXPECT_TRUE(a->ais_position_disagrees);
	EXPECT_NEAR(a->lat_deg, offset(0, 1000).lat_deg, 1e-12);
	EXPECT_NEAR(a->ais_lat_deg, offset(-141, 859).lat_deg, 1e-12);
	EXPECT_NEAR(a->ais_lon_deg, offset(-141, 859).lon_deg, 1e-12);
	// WHEN it reports at the charted position again THEN the flag clears
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns + 180 * kSec_ns, offset(5, 1000), "Nab Tower")), 0);
	EXPECT_FALSE(table.findAid(0)->ais_position_disagrees);
}

TEST(NavMerge, MatchIsDecidedAtTheFirstReport)
{
	TargetTable table;
	ASSERT_EQ(table.init(twoBuoys()), 0);
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns, offset(0, 1010), "")), 0); // by position: Nab Tower
	// It drifts next to P1: it stays the Nab Tower's AIS, now disagreeing.
	ASSERT_EQ(table.addAis(aid(kAidMmsi, kT0_ns + kSec_ns, offset(300, 1010), "")), 0);
	EXPECT_EQ(table.findAid(0)->mmsi, kAidMmsi);
	EXPECT_TRUE(table.findAid(0)->ais_position_disagrees);
	EXPECT_EQ(table.findAid(1)->sources, kSourceCharted);
	// A second AIS aid claiming the taken name falls back to position.
	ASSERT_EQ(table.addAis(aid(kAidMmsi + 1, kT0_ns, offset(0, 1000), "NAB TOWER")), 0);
	EXPECT_EQ(table.targets().size(), 3u);
	EXPECT_EQ(table.findAid(2)->sources, kSourceAis);
}

TEST(NavMerge, StaticDataMergesIntoPositionOnlyShip)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// GIVEN a ship known from its position report only
	ASSERT_EQ(table.addAis(position(kShipMmsi, kT0_ns, offset(0, 500), 12, 45)), 0);
	const Target *s = table.findShip(kShipMmsi);
	ASSERT_NE(s, nullptr);
	EXPECT_EQ(s->name, "");
	EXPECT_TRUE(std::isnan(s->length_m));
	// WHEN its type 5 arrives
	bb_ais_report st = blankReport(BB_AIS_STATIC, 5, kShipMmsi, kT0_ns + 2 * kSec_ns);
	std::strcpy(st.name, "SOLENT TRADER");
	std::strcpy(st.callsign, "MABC7");
	st.ship_type = 70;
	st.to_bow_m = 80;
	st.to_stern_m = 20;
	st.to_port_m = 8;
	st.to_starboard_m = 7;
	ASSERT_EQ(table.addAis(st), 0);
	// THEN the same target has the identity and size, position untouched
	ASSERT_EQ(table.targets().size(), 1u);
	s = table.findShip(kShipMmsi);
	EXPECT_EQ(s->id, kShipMmsi);
	EXPECT_EQ(s->kind, TargetKind::kShip);
	EXPECT_EQ(s->sources, kSourceAis);
	EXPECT_EQ(s->name, "SOLENT TRADER");
	EXPECT_EQ(s->callsign, "MABC7");
	EXPECT_EQ(s->ship_type, 70);
	EXPECT_DOUBLE_EQ(s->length_m, 100.0);
	EXPECT_DOUBLE_EQ(s->beam_m, 15.0);
	EXPECT_EQ(s->last_report_ns, kT0_ns); // a static report does not refresh the position's age
	EXPECT_NEAR(s->lat_deg, offset(0, 500).lat_deg, 1e-12);
	EXPECT_NEAR(s->cog_deg, 45.0, 1e-4);
	EXPECT_EQ(s->ais_class, AisClass::kA);

	// Type 24 in two parts: each overwrites only what it carries.
	bb_ais_report a = blankReport(BB_AIS_STATIC, 24, kShipMmsi, kT0_ns + 3 * kSec_ns);
	std::strcpy(a.name, "RENAMED");
	ASSERT_EQ(table.addAis(a), 0);
	bb_ais_report b = blankReport(BB_AIS_STATIC, 24, kShipMmsi, kT0_ns + 4 * kSec_ns);
	std::strcpy(b.callsign, "NEWCS");
	ASSERT_EQ(table.addAis(b), 0);
	s = table.findShip(kShipMmsi);
	EXPECT_EQ(s->name, "RENAMED");
	EXPECT_EQ(s->callsign, "NEWCS");
	EXPECT_EQ(s->ship_type, 70);
	EXPECT_DOUBLE_EQ(s->length_m, 100.0);
}

TEST(NavMerge, StaticBeforePositionGivesUnplacedShipThenPlaced)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	bb_ais_report st = blankReport(BB_AIS_STATIC, 5, kShipMmsi, kT0_ns);
	std::strcpy(st.name, "EARLY BIRD");
	ASSERT_EQ(table.addAis(st), 0);
	const Target *s = table.findShip(kShipMmsi);
	ASSERT_NE(s, nullptr);
	EXPECT_FALSE(s->hasPosition());
	table.update(ownAtOrigin(), kT0_ns);
	EXPECT_TRUE(table.displayList().empty()); // nothing to place
	ASSERT_EQ(table.addAis(position(kShipMmsi, kT0_ns + kSec_ns, offset(0, 500), 5, 90)), 0);
	s = table.findShip(kShipMmsi);
	EXPECT_TRUE(s->hasPosition());
	EXPECT_EQ(s->name, "EARLY BIRD");
	EXPECT_EQ(s->last_report_ns, kT0_ns + kSec_ns);
}

TEST(NavMerge, Type19CarriesIdentityWithThePosition)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	bb_ais_report r = position(kShipMmsi, kT0_ns, offset(0, 500), 6, 10, 19);
	std::strcpy(r.name, "YACHT");
	r.ship_type = 37;
	r.to_bow_m = 10;
	r.to_stern_m = 2;
	ASSERT_EQ(table.addAis(r), 0);
	const Target *s = table.findShip(kShipMmsi);
	EXPECT_EQ(s->name, "YACHT");
	EXPECT_EQ(s->ship_type, 37);
	EXPECT_DOUBLE_EQ(s->length_m, 12.0);
	EXPECT_TRUE(std::isnan(s->beam_m));
	EXPECT_EQ(s->ais_class, AisClass::kB);
}

TEST(NavMerge, OlderPositionIsIgnored)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(position(kShipMmsi, kT0_ns + 10 * kSec_ns, offset(0, 500), 5, 0)), 0);
	ASSERT_EQ(table.addAis(position(kShipMmsi, kT0_ns, offset(0, 400), 5, 0)), 0);
	const Target *s = table.findShip(kShipMmsi);
	EXPECT_EQ(s->last_report_ns, kT0_ns + 10 * kSec_ns);
	EXPECT_NEAR(s->lat_deg, offset(0, 500).lat_deg, 1e-12);
	EXPECT_EQ(table.counters().out_of_order, 1u);
}

TEST(NavMerge, RejectsWhatIsNotATarget)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	bb_ais_report base = blankReport(BB_AIS_BASE_STATION, 4, 2320001, kT0_ns);
	base.lat_deg = 50.7;
	base.lon_deg = -1.1;
	EXPECT_EQ(table.addAis(base), -ENOMSG);
	EXPECT_EQ(table.addAis(blankReport(99, 1, kShipMmsi, kT0_ns)), -ENOMSG);
	EXPECT_EQ(table.addAis(position(0, kT0_ns, offset(0, 0), 5, 0)), -EINVAL);
	EXPECT_TRUE(table.targets().empty());
	EXPECT_EQ(table.counters().ignored_reports, 3u);
}

TEST(NavMerge, InitRejectsBadAidsAndParameters)
{
	TargetTable table;
	std::vector<ChartedAid> aids = twoBuoys();
	aids[1].lat_deg = 91.0;
	EXPECT_EQ(table.init(aids), -EINVAL);
	EXPECT_TRUE(table.targets().empty());
	aids[1].lat_deg = NAN;
	EXPECT_EQ(table.init(aids), -EINVAL);
	NavDisplayParams p;
	p.stale_factor = 0;
	EXPECT_EQ(table.init(twoBuoys(), p), -EINVAL);
	p = {};
	p.match_radius_m = -1;
	EXPECT_EQ(table.init(twoBuoys(), p), -EINVAL);
	p = {};
	p.lost_after_s = NAN;
	EXPECT_EQ(table.init(twoBuoys(), p), -EINVAL);
	EXPECT_EQ(table.init(twoBuoys()), 0);
}

} // namespace
} // namespace bb::nav
