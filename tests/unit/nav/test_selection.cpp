// SPDX-License-Identifier: MIT
// What is drawn (docs/NAV.md, "Selection for display"): AIS ships beyond
// ais_max_range_m only when selected or inside the CPA/TCPA caution zone;
// charted aids always; stale targets listed as stale; "not available"
// fields never crash anything.
#include "nav_test_util.h"

#include <gtest/gtest.h>

#include <cerrno>

namespace bb::nav {
namespace {

using namespace test;

constexpr double kNm_m = 1852.0;

const DisplayItem *findItem(const std::vector<DisplayItem> &list, TargetKind kind, uint32_t id)
{
	for (const DisplayItem &d : list)
		if (d.target.kind == kind && d.target.id == id)
			return &d;
	return nullptr;
}

TEST(NavSelection, ShipInRangeShownFarShipHidden)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// 1 NM away, stopped; 5 NM away, going away
	ASSERT_EQ(table.addAis(position(1, kT0_ns, offset(0, 1 * kNm_m), 0, 0)), 0);
	ASSERT_EQ(table.addAis(position(2, kT0_ns, offset(0, 5 * kNm_m), 10, 0)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	const auto list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_EQ(list[0].target.mmsi, 1u);
	EXPECT_EQ(list[0].reasons, kShowInRange);
}

TEST(NavSelection, FarShipInsideCautionZoneShown)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// GIVEN own ship north at 5 kn and a ship 4 NM ahead coming south at
	// 15 kn: closing at 20 kn, CPA 0 in 4/20 h = 720 s < 20 min
	ASSERT_EQ(table.addAis(position(3, kT0_ns, offset(0, 4 * kNm_m), 15, 180)), 0);
	table.update(ownAtOrigin(5 * kKnot_m_s), kT0_ns);
	const auto list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_EQ(list[0].reasons, kShowCaution);
	EXPECT_NEAR(list[0].target.tcpa_s, 720.0, 0.1);
	EXPECT_LT(list[0].target.cpa_m, 1.0);
	EXPECT_GT(list[0].target.range_m, table.params().ais_max_range_m);
}

TEST(NavSelection, FarShipOnCollisionCourseButTooFarInTimeHidden)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// 10 NM ahead closing at 10 kn: TCPA 1 h > 20 min
	ASSERT_EQ(table.addAis(position(4, kT0_ns, offset(0, 10 * kNm_m), 10, 180)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	EXPECT_NEAR(table.findShip(4)->tcpa_s, 3600.0, 0.5);
	EXPECT_TRUE(table.displayList().empty());
	// nor a far ship passing wide: CPA 1 NM > 0.5 NM
	ASSERT_EQ(table.addAis(position(5, kT0_ns, offset(kNm_m, 3 * kNm_m), 10, 180)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	EXPECT_TRUE(table.displayList().empty());
}

TEST(NavSelection, SelectedFarShipShown)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(position(6, kT0_ns, offset(0, 6 * kNm_m), 0, 0)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	EXPECT_TRUE(table.displayList().empty());
	ASSERT_EQ(table.select(6), 0);
	auto list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_EQ(list[0].reasons, kShowSelected);
	table.deselect(6);
	EXPECT_TRUE(table.displayList().empty());
	EXPECT_EQ(table.select(777), -ENOENT);
	// selected and in range: both reasons
	ASSERT_EQ(table.addAis(position(7, kT0_ns, offset(0, 1000), 0, 0)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	ASSERT_EQ(table.select(7), 0);
	list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_EQ(list[0].reasons, kShowInRange | kShowSelected);
	table.clearSelection();
	EXPECT_FALSE(table.isSelected(7));
}

TEST(NavSelection, ConfiguredRangeApplies)
{
	NavDisplayParams p;
	p.ais_max_range_m = 10 * kNm_m;
	TargetTable table;
	ASSERT_EQ(table.init({}, p), 0);
	ASSERT_EQ(table.addAis(position(8, kT0_ns, offset(0, 6 * kNm_m), 0, 0)), 0);
	table.update(ownAtOrigin(), kT0_ns);
	ASSERT_EQ(table.displayList().size(), 1u);
}

TEST(NavSelection, ChartedAidsAlwaysShownAisOnlyAidsByRange)
{
	TargetTable table;
	ASSERT_EQ(table.init({charted("FAR", offset(0, 20 * kNm_m))}), 0);
	ASSERT_EQ(table.addAis(aid(992350010, kT0_ns, offset(0, 1000), "NEAR VIRTUAL")), 0);
	ASSERT_EQ(table.addAis(aid(992350011, kT0_ns, offset(0, 8 * kNm_m), "FAR VIRTUAL")), 0);
	table.update(ownAtOrigin(), kT0_ns);
	const auto list = table.displayList();
	ASSERT_EQ(list.size(), 2u);
	EXPECT_EQ(findItem(list, TargetKind::kAid, 0)->reasons, kShowCharted);
	EXPECT_EQ(findItem(list, TargetKind::kAid, 1)->reasons, kShowInRange);
	EXPECT_EQ(findItem(list, TargetKind::kAid, 2), nullptr);
}

TEST(NavSelection, StaleShipIsListedAsStale)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(position(9, kT0_ns, offset(0, 1000), 10, 90)), 0);
	table.update(ownAtOrigin(), kT0_ns + 60 * kSec_ns);
	const auto list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_TRUE(list[0].target.stale);
}

TEST(NavSelection, OwnPositionUnknownDrawsChartOnly)
{
	TargetTable table;
	ASSERT_EQ(table.init({charted("C", offset(0, 500))}), 0);
	ASSERT_EQ(table.addAis(position(10, kT0_ns, offset(0, 600), 10, 90)), 0);
	table.update(OwnShip{}, kT0_ns + kSec_ns);
	const Target *s = table.findShip(10);
	EXPECT_TRUE(std::isnan(s->range_m));
	EXPECT_TRUE(std::isnan(s->cpa_m));
	EXPECT_TRUE(std::isfinite(s->dr_lat_deg)); // still dead-reckoned
	EXPECT_GT(s->dr_lon_deg, s->lon_deg);     // eastwards
	const auto list = table.displayList();
	ASSERT_EQ(list.size(), 1u);
	EXPECT_EQ(list[0].target.kind, TargetKind::kAid);
}

TEST(NavSelection, NotAvailableFieldsDoNotCrash)
{
	TargetTable table;
	ASSERT_EQ(table.init({charted("C", offset(0, 500))}), 0);
	// a position with SOG, COG and heading "not available"
	bb_ais_report r = blankReport(BB_AIS_POSITION, 1, 11, kT0_ns);
	r.lat_deg = offset(0, 800).lat_deg;
	r.lon_deg = offset(0, 800).lon_deg;
	ASSERT_EQ(table.addAis(r), 0);
	// a position report without a position, for a new and a known ship
	ASSERT_EQ(table.addAis(blankReport(BB_AIS_POSITION, 18, 12, kT0_ns)), 0);
	ASSERT_EQ(table.addAis(blankReport(BB_AIS_POSITION, 1, 11, kT0_ns + kSec_ns)), 0);
	// an aid with nothing but its MMSI, and static data with nothing at all
	ASSERT_EQ(table.addAis(blankReport(BB_AIS_AID_TO_NAV, 21, 992350020, kT0_ns)), 0);
	ASSERT_EQ(table.addAis(blankReport(BB_AIS_STATIC, 5, 13, kT0_ns)), 0);
	// own ship velocity unknown
	table.update(ownAtOrigin(NAN, NAN), kT0_ns + 2 * kSec_ns);

	const Target *s = table.findShip(11);
	ASSERT_NE(s, nullptr);
	EXPECT_TRUE(std::isnan(s->sog_m_s));
	EXPECT_TRUE(std::isnan(s->cog_deg));
	EXPECT_TRUE(std::isnan(s->heading_deg));
	EXPECT_NEAR(s->range_m, 800.0, 0.01);
	EXPECT_TRUE(std::isnan(s->cpa_m));
	EXPECT_TRUE(std::isnan(s->tcpa_s));
	EXPECT_DOUBLE_EQ(s->report_interval_s, 10.0);
	EXPECT_EQ(table.findShip(12), nullptr); // never placed, nothing known
	EXPECT_EQ(table.counters().no_position, 2u);
	const Target *a = table.findAid(1);
	ASSERT_NE(a, nullptr);
	EXPECT_FALSE(a->hasPosition());
	EXPECT_FALSE(a->aid_type.has_value());
	EXPECT_TRUE(std::isnan(a->range_m));
	ASSERT_NE(table.findShip(13), nullptr);

	const auto list = table.displayList(); // the charted aid and ship 11 (in range)
	ASSERT_EQ(list.size(), 2u);
	EXPECT_NE(findItem(list, TargetKind::kShip, 11), nullptr);
	// own ship fully unknown, and time going backwards
	table.update(OwnShip{}, kT0_ns);
	EXPECT_EQ(table.targets().size(), 4u);
}

} // namespace
} // namespace bb::nav
