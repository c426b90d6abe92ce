// SPDX-License-Identifier: MIT
// The ECDIS's route from WPL and RTE: a group of RTE sentences in order
// gives the route once every waypoint has a position; lost, interleaved or
// absurd sentences are counted and never give a wrong route.
#include <bb/route/ecdis_route.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>



using bb::route::EcdisRoute;
using bb::route::Route;

namespace {

constexpr size_t kRteChunk = 16; // waypoint ids in one RTE sentence (BB_NMEA_RTE_MAX)

void positions(EcdisRoute &e)
{
	EXPECT_EQ(e.addWaypoint("ENTR", 47.2990, -122.4950), 0);
	EXPECT_EQ(e.addWaypoint("RUST", 47.2925, -122.4720), 0);
	EXPECT_EQ(e.addWaypoint("MID", 47.2880, -122.4520), 0);
	EXPECT_EQ(e.addWaypoint("FOSS", 47.2815, -122.4380), 0);
}

} // namespace

TEST(EcdisRoute, ARouteInTwoSentencesWithItsWaypointsIsTakenOnce)
{
	EcdisRoute e;
	positions(e);
	Route r;
	EXPECT_EQ(e.addRouteSentence(2, 1, false, "INBOUND", {"ENTR", "RUST"}), 0);
	EXPECT_FALSE(e.take(&r)); // half a group
	EXPECT_EQ(e.addRouteSentence(2, 2, false, "INBOUND", {"MID", "FOSS"}), 1);
	ASSERT_TRUE(e.take(&r));
	EXPECT_EQ(r.format, bb::route::RouteFormat::kNmea);
	EXPECT_EQ(r.name, "INBOUND");
	ASSERT_EQ(r.waypoints.size(), 4u);
	ASSERT_EQ(r.legs.size(), 3u);
	EXPECT_EQ(r.waypoints[0].id, 1);
	EXPECT_EQ(r.waypoints[0].name, "ENTR");
	EXPECT_DOUBLE_EQ(r.waypoints[3].lat_deg, 47.2815);
	EXPECT_TRUE(std::isnan(r.legs[0].xtd_port_m)); // RTE carries no limits
	// The ECDIS repeats the route: nothing new to take.
	e.addRouteSentence(2, 1, false, "INBOUND", {"ENTR", "RUST"});
	e.addRouteSentence(2, 2, false, "INBOUND", {"MID", "FOSS"});
	EXPECT_FALSE(e.take(&r));
	// A waypoint moved: the changed route is taken.
	e.addWaypoint("MID", 47.2870, -122.4530);
	e.addRouteSentence(2, 1, false, "INBOUND", {"ENTR", "RUST"});
	e.addRouteSentence(2, 2, false, "INBOUND", {"MID", "FOSS"});
	ASSERT_TRUE(e.take(&r));
	EXPECT_DOUBLE_EQ(r.waypoints[2].lat_deg, 47.2870);
	EXPECT_EQ(e.counters().routes, 2u);
}

TEST(EcdisRoute, ALostOrInterleavedSentenceDropsTheGroup)
{
	EcdisRoute e;
	positions(e);
	Route r;
	EXPECT_EQ(e.addRouteSentence(3, 1, false, "A", {"ENTR"}), 0);
	EXPECT_EQ(e.addRouteSentence(3, 3, false, "A", {"FOSS"}), -EINVAL); // 2 of 3 lost
	EXPECT_FALSE(e.take(&r));
	EXPECT_EQ(e.addRouteSentence(2, 1, false, "A", {"ENTR"}), 0);
	EXPECT_EQ(e.addRouteSentence(2, 2, false, "B", {"FOSS"}), -EINVAL); // another route's
	EXPECT_FALSE(e.take(&r));
	EXPECT_EQ(e.addRouteSentence(2, 0, false, "A", {"FOSS"}), -EINVAL);
	EXPECT_EQ(e.addRouteSentence(2, 3, false, "A", {"FOSS"}), -EINVAL);
	EXPECT_EQ(e.counters().rejected, 4u);
	// A whole single-sentence route still works after the damage.
	EXPECT_EQ(e.addRouteSentence(1, 1, true, "A", {"MID", "FOSS"}), 1);
	ASSERT_TRUE(e.take(&r));
	EXPECT_EQ(r.waypoints.size(), 2u);
}

TEST(EcdisRoute, AWaypointWithoutPositionHoldsTheRouteBackUntilItsWplArrives)
{
	EcdisRoute e;
	Route r;
	EXPECT_EQ(e.addWaypoint("ENTR", 47.2990, -122.4950), 0);
	EXPECT_EQ(e.addRouteSentence(1, 1, false, "R", {"ENTR", "RUST"}), 1);
	EXPECT_FALSE(e.take(&r));
	EXPECT_EQ(e.counters().incomplete, 1u);
	EXPECT_EQ(e.addWaypoint("RUST", 47.2925, -122.4720), 0);
	EXPECT_FALSE(e.take(&r)); // the group was counted; the next one is tried
	EXPECT_EQ(e.addRouteSentence(1, 1, false, "R", {"ENTR", "RUST"}), 1);
	EXPECT_TRUE(e.take(&r));
}

TEST(EcdisRoute, AbsurdWaypointsAndAFloodOfThemAreBounded)
{
	EcdisRoute e;
	EXPECT_EQ(e.addWaypoint("", 1, 1), -EINVAL);
	EXPECT_EQ(e.addWaypoint("X", 91, 1), -EINVAL);
	EXPECT_EQ(e.addWaypoint("X", 1, NAN), -EINVAL);
	EXPECT_EQ(e.counters().rejected, 3u);
	for (size_t i = 0; i < EcdisRoute::kMaxWaypoints + 50; i++)
		EXPECT_EQ(e.addWaypoint("W" + std::to_string(i), 10, 10), 0);
	// The oldest were dropped: a route naming them waits; the newest work.
	Route r;
	e.addRouteSentence(1, 1, false, "R", {"W0", "W1"});
	EXPECT_FALSE(e.take(&r));
	const std::string last = "W" + std::to_string(EcdisRoute::kMaxWaypoints + 49);
	e.addRouteSentence(1, 1, false, "R", {"W100", last});
	EXPECT_TRUE(e.take(&r));
	// A route longer than kMaxRouteLength is refused.
	std::vector<std::string> many(kRteChunk, "W100");
	int ret = 0;
	const int total = (int)(EcdisRoute::kMaxRouteLength / kRteChunk) + 2;
	for (int n = 1; n <= total && ret >= 0; n++)
		ret = e.addRouteSentence(total, n, false, "LONG", many);
	EXPECT_EQ(ret, -EINVAL);
}

TEST(EcdisRoute, SteeringKeepsTheLastRmb)
{
	EcdisRoute e;
	EXPECT_TRUE(e.destination().empty());
	e.steering("FOSS", -12.5, 1000);
	EXPECT_EQ(e.destination(), "FOSS");
	EXPECT_DOUBLE_EQ(e.ecdisXte_m(), -12.5);
	EXPECT_EQ(e.steeringTime_ns(), 1000u);
}
