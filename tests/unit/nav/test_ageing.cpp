// SPDX-License-Identifier: MIT
// Ageing of AIS targets (docs/NAV.md, "Ageing"): the M.1371 nominal
// reporting intervals, stale after 3 of them, lost after max(6 min, twice
// the stale time).
#include "nav_test_util.h"

#include <gtest/gtest.h>

namespace bb::nav {
namespace {

using namespace test;

constexpr uint32_t kMmsi = 244670000;

TEST(NavAgeing, NominalIntervalTable)
{
	const double k = kKnot_m_s;
	struct Row {
		AisClass c;
		double sog_kn;
		uint8_t status;
		double interval_s;
	};
	const Row rows[] = {
		{AisClass::kA, 0.0, 1, 180},   // at anchor, not moving
		{AisClass::kA, 3.0, 5, 180},   // moored, at the 3 kn limit
		{AisClass::kA, 3.1, 1, 10},    // "at anchor" but moving faster than 3 kn
		{AisClass::kA, NAN, 1, 180},   // at anchor, speed not available
		{AisClass::kA, 0.0, 0, 10},    // under way, stopped
		{AisClass::kA, 13.9, 0, 10},
		{AisClass::kA, 14.0, 0, 6},
		{AisClass::kA, 23.0, 0, 6},
		{AisClass::kA, 23.1, 0, 2},
		{AisClass::kA, NAN, 0, 10},    // speed not available: the 0-14 kn row
		{AisClass::kB, 2.0, 15, 180},
		{AisClass::kB, 2.1, 15, 30},
		{AisClass::kB, 30.0, 15, 30},
		{AisClass::kB, NAN, 15, 30},
		{AisClass::kLongRange, 10.0, 0, 180},
		{AisClass::kAton, NAN, 15, 180},
	};
	for (const Row &r : rows)
		EXPECT_DOUBLE_EQ(nominalReportInterval_s(r.c, r.sog_kn * k, r.status), r.interval_s)
			<< "class " << (int)r.c << " sog " << r.sog_kn << " status " << (int)r.status;
	EXPECT_TRUE(std::isnan(nominalReportInterval_s(AisClass::kNone, 5 * k, 0)));

	EXPECT_EQ(aisClassOfMessage(1), AisClass::kA);
	EXPECT_EQ(aisClassOfMessage(3), AisClass::kA);
	EXPECT_EQ(aisClassOfMessage(18), AisClass::kB);
	EXPECT_EQ(aisClassOfMessage(19), AisClass::kB);
	EXPECT_EQ(aisClassOfMessage(27), AisClass::kLongRange);
	EXPECT_EQ(aisClassOfMessage(21), AisClass::kAton);
	EXPECT_EQ(aisClassOfMessage(5), AisClass::kNone);
}

struct AgeCase {
	const char *what;
	uint8_t msg_type;
	uint8_t nav_status;
	double sog_kn;
	double stale_s; // 3 x the nominal interval
	double lost_s;  // max(360, 2 x stale_s)
};

class NavAgeingPerClass : public ::testing::TestWithParam<AgeCase>
{
};

TEST_P(NavAgeingPerClass, StaleThenLostAtTheRightTimes)
{
	const AgeCase &c = GetParam();
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// GIVEN one report at t0
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns, offset(0, 1000), c.sog_kn, 90, c.msg_type, c.nav_status)), 0);
	const auto at = [](double s) { return kT0_ns + (uint64_t)(s * 1e9); };

	// THEN fresh just before the stale time
	EXPECT_EQ(table.update(ownAtOrigin(), at(c.stale_s - 0.1)), 0);
	ASSERT_NE(table.findShip(kMmsi), nullptr);
	EXPECT_FALSE(table.findShip(kMmsi)->stale) << c.what;
	// stale, but still listed (and drawn as stale) just after it
	EXPECT_EQ(table.update(ownAtOrigin(), at(c.stale_s + 0.1)), 0);
	ASSERT_NE(table.findShip(kMmsi), nullptr);
	EXPECT_TRUE(table.findShip(kMmsi)->stale) << c.what;
	EXPECT_TRUE(table.findShip(kMmsi)->ais_stale);
	EXPECT_EQ(table.targets().size(), 1u);
	// listed until the lost time, removed after it
	EXPECT_EQ(table.update(ownAtOrigin(), at(c.lost_s - 0.1)), 0);
	EXPECT_NE(table.findShip(kMmsi), nullptr) << c.what;
	EXPECT_EQ(table.update(ownAtOrigin(), at(c.lost_s + 0.1)), 1);
	EXPECT_EQ(table.findShip(kMmsi), nullptr) << c.what;
	EXPECT_TRUE(table.targets().empty());
}

INSTANTIATE_TEST_SUITE_P(
	M1371, NavAgeingPerClass,
	::testing::Values(AgeCase{"A anchored", 1, 1, 0.2, 540, 1080}, AgeCase{"A moored", 3, 5, 0, 540, 1080},
			  AgeCase{"A 10 kn", 1, 0, 10, 30, 360}, AgeCase{"A 18 kn", 2, 0, 18, 18, 360},
			  AgeCase{"A 30 kn", 1, 0, 30, 6, 360}, AgeCase{"B 1 kn", 18, 15, 1, 540, 1080},
			  AgeCase{"B 8 kn", 18, 15, 8, 90, 360}, AgeCase{"B ext 20 kn", 19, 15, 20, 90, 360},
			  AgeCase{"long range", 27, 0, 12, 540, 1080}));

TEST(NavAgeing, NewReportMakesAStaleShipFresh)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns, offset(0, 1000), 10, 90)), 0);
	table.update(ownAtOrigin(), kT0_ns + 31 * kSec_ns);
	EXPECT_TRUE(table.findShip(kMmsi)->stale);
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns + 32 * kSec_ns, offset(0, 1000), 10, 90)), 0);
	table.update(ownAtOrigin(), kT0_ns + 33 * kSec_ns);
	EXPECT_FALSE(table.findShip(kMmsi)->stale);
}

TEST(NavAgeing, SpeedOfTheLastReportDecides)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	// It was doing 30 kn (stale after 6 s), then slows to 10 kn (30 s).
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns, offset(0, 1000), 30, 90)), 0);
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns + kSec_ns, offset(15, 1000), 10, 90)), 0);
	table.update(ownAtOrigin(), kT0_ns + 20 * kSec_ns);
	EXPECT_FALSE(table.findShip(kMmsi)->stale);
	EXPECT_DOUBLE_EQ(table.findShip(kMmsi)->report_interval_s, 10.0);
}

TEST(NavAgeing, ConfiguredFactorAndLostTime)
{
	NavDisplayParams p;
	p.stale_factor = 5;
	p.lost_after_s = 120;
	TargetTable table;
	ASSERT_EQ(table.init({}, p), 0);
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns, offset(0, 1000), 10, 90)), 0);
	table.update(ownAtOrigin(), kT0_ns + 49 * kSec_ns);
	EXPECT_FALSE(table.findShip(kMmsi)->stale);
	table.update(ownAtOrigin(), kT0_ns + 51 * kSec_ns);
	EXPECT_TRUE(table.findShip(kMmsi)->stale);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 119 * kSec_ns), 0);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 121 * kSec_ns), 1);
}

TEST(NavAgeing, AisOnlyAidIsStaleAfterNineMinutesAndLostAfterEighteen)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(aid(992351002, kT0_ns, offset(0, 1000), "VIRTUAL WRECK", 4)), 0);
	table.update(ownAtOrigin(), kT0_ns + 539 * kSec_ns);
	EXPECT_FALSE(table.findAid(0)->stale);
	table.update(ownAtOrigin(), kT0_ns + 541 * kSec_ns);
	EXPECT_TRUE(table.findAid(0)->stale);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 1079 * kSec_ns), 0);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 1081 * kSec_ns), 1);
	EXPECT_EQ(table.findAid(0), nullptr);
}

TEST(NavAgeing, ChartedAidLosesOnlyItsAisPart)
{
	TargetTable table;
	ASSERT_EQ(table.init({charted("N1", offset(0, 1000), AidType::kCardinalN)}), 0);
	ASSERT_EQ(table.addAis(aid(992351003, kT0_ns, offset(0, 1000), "N1")), 0);
	// AIS stale: the charted aid itself stays valid
	table.update(ownAtOrigin(), kT0_ns + 600 * kSec_ns);
	const Target *a = table.findAid(0);
	EXPECT_TRUE(a->ais_stale);
	EXPECT_FALSE(a->stale);
	EXPECT_EQ(a->sources, kSourceCharted | kSourceAis);
	// AIS lost: back to the chart alone, not removed
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 1100 * kSec_ns), 0);
	a = table.findAid(0);
	ASSERT_NE(a, nullptr);
	EXPECT_EQ(a->sources, kSourceCharted);
	EXPECT_EQ(a->mmsi, 0u);
	EXPECT_FALSE(a->ais_stale);
	EXPECT_TRUE(std::isnan(a->ais_lat_deg));
	// It comes back: merged again into the same aid
	ASSERT_EQ(table.addAis(aid(992351003, kT0_ns + 1200 * kSec_ns, offset(0, 1000), "")), 0);
	EXPECT_EQ(table.findAid(0)->sources, kSourceCharted | kSourceAis);
	EXPECT_EQ(table.targets().size(), 1u);
}

TEST(NavAgeing, ShipWithOnlyStaticDataIsLostAfterSixMinutes)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	bb_ais_report st = blankReport(BB_AIS_STATIC, 5, kMmsi, kT0_ns);
	std::strcpy(st.name, "GHOST");
	ASSERT_EQ(table.addAis(st), 0);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 359 * kSec_ns), 0);
	EXPECT_FALSE(table.findShip(kMmsi)->stale);
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 361 * kSec_ns), 1);
}

TEST(NavAgeing, LostShipLeavesTheSelection)
{
	TargetTable table;
	ASSERT_EQ(table.init({}), 0);
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns, offset(0, 1000), 10, 90)), 0);
	ASSERT_EQ(table.select(kMmsi), 0);
	EXPECT_TRUE(table.isSelected(kMmsi));
	EXPECT_EQ(table.update(ownAtOrigin(), kT0_ns + 400 * kSec_ns), 1);
	EXPECT_FALSE(table.isSelected(kMmsi));
	// the same MMSI returning is a new, unselected target
	ASSERT_EQ(table.addAis(position(kMmsi, kT0_ns + 401 * kSec_ns, offset(0, 1000), 10, 90)), 0);
	EXPECT_FALSE(table.isSelected(kMmsi));
}

TEST(NavAgeing, ReportFromTheFutureIsFresh)
{
	EXPECT_DOUBLE_EQ(reportAge_s(kT0_ns + kSec_ns, kT0_ns), 0.0);
	EXPECT_DOUBLE_EQ(reportAge_s(kT0_ns, kT0_ns + 2 * kSec_ns), 2.0);
}

} // namespace
} // namespace bb::nav
