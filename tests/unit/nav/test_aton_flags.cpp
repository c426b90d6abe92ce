// SPDX-License-Identifier: MIT
// What the target table keeps of an AIS aid's type 21 flags for the display
// (docs/NAV.md, "AIS aids to navigation"): virtual and off position, the
// distance of a charted aid's AIS position, and the count of AIS aids the
// chart does not have.
#include "nav_test_util.h"

#include <gtest/gtest.h>

namespace bb::nav {
namespace {

using namespace test;

TEST(NavAtonFlags, AisAidsWithoutAChartedMatchAreCountedOncePerAid)
{
	// GIVEN one charted buoy
	TargetTable table;
	ASSERT_EQ(table.init({charted("P1", offset(0, 1000))}), 0);
	// WHEN one AIS aid reports on it and two others far from any chart aid,
	// one of them twice
	ASSERT_EQ(table.addAis(aid(992351001, kT0_ns, offset(10, 1000), "P1")), 0);
	ASSERT_EQ(table.addAis(aid(992351002, kT0_ns, offset(2000, 1000), "NEW WRECK")), 0);
	ASSERT_EQ(table.addAis(aid(992351003, kT0_ns, offset(-2000, 1000), "WIND FARM")), 0);
	ASSERT_EQ(table.addAis(aid(992351003, kT0_ns + 180 * kSec_ns, offset(-2000, 1000), "WIND FARM")), 0);
	// THEN one is merged and two are not charted: aids, not reports
	EXPECT_EQ(table.counters().aids_matched, 1u);
	EXPECT_EQ(table.counters().aids_uncharted, 2u);
	EXPECT_EQ(table.targets().size(), 3u);
}

TEST(NavAtonFlags, ChartedAidKeepsTheDistanceToItsAisPosition)
{
	// GIVEN a charted buoy matched by name, its AIS position 20 m off
	TargetTable table;
	NavDisplayParams p;
	p.match_radius_m = 50;
	ASSERT_EQ(table.init({charted("P1", offset(0, 1000))}, p), 0);
	ASSERT_EQ(table.addAis(aid(992351001, kT0_ns, offset(20, 1000), "P1")), 0);
	const Target *a = table.findAid(0);
	ASSERT_NE(a, nullptr);
	EXPECT_NEAR(a->ais_offset_m, 20.0, 0.01);
	EXPECT_FALSE(a->ais_position_disagrees);
	// WHEN its next report is 85 m from the chart's position
	ASSERT_EQ(table.addAis(aid(992351001, kT0_ns + 180 * kSec_ns, offset(85, 1000), "P1")), 0);
	// THEN it disagrees, by that much
	EXPECT_NEAR(a->ais_offset_m, 85.0, 0.01);
	EXPECT_TRUE(a->ais_position_disagrees);
	// AND when its AIS part is lost, nothing of it stays
	table.update(ownAtOrigin(), kT0_ns + 3600 * kSec_ns);
	EXPECT_TRUE(std::isnan(a->ais_offset_m));
	EXPECT_FALSE(a->ais_position_disagrees);
}

TEST(NavAtonFlags, VirtualAndOffPositionFlagsAreTheLastReports)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	bb_ais_report r = aid(992351009, kT0_ns, offset(0, 1000), "VIRTUAL WRECK", 28);
	r.virtual_aid = 1;
	r.off_position = 1;
	ASSERT_EQ(table.addAis(r), 0);
	const Target *a = table.findAid(0);
	ASSERT_NE(a, nullptr);
	EXPECT_TRUE(a->virtual_aid);
	EXPECT_TRUE(a->off_position);
	EXPECT_TRUE(std::isnan(a->ais_offset_m)); // not charted: nothing to differ from
	r.hdr.t_meas_ns += 180 * kSec_ns;
	r.off_position = 0;
	ASSERT_EQ(table.addAis(r), 0);
	EXPECT_FALSE(a->off_position);
}

} // namespace
} // namespace bb::nav
