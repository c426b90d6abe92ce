// SPDX-License-Identifier: MIT
// The simulated ECDIS's sentences (WPL, RTE, RMB) read back by the box's
// own decoders field by field, and the talker's route and leg.
#include <bb/sim/nmea_encode.h>
#include <bb/sim/talkers.h>

#include <bb/nmea.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>

using namespace bb::sim;

namespace {

bb_nmea_message parse(const std::string &s)
{
	bb_nmea_message m{};
	EXPECT_EQ(bb_nmea_parse(s.c_str(), s.size() - 2, &m), 0) << s;
	return m;
}

std::vector<std::string> lines(const std::string &text)
{
	std::vector<std::string> out;
	for (size_t at = 0; at < text.size();) {
		const size_t end = text.find("\r\n", at);
		out.push_back(text.substr(at, end + 2 - at));
		at = end + 2;
	}
	return out;
}

} // namespace

TEST(RouteEncode, WplRteAndRmbReadBackThroughOurDecoders)
{
	std::string s;
	ASSERT_GT(encodeWpl(47.2815, -122.4380, "WP4", "EC", s), 0);
	EXPECT_EQ(s.substr(0, s.find('*')), "$ECWPL,4716.8900,N,12226.2800,W,WP4");
	bb_nmea_message m = parse(s);
	ASSERT_EQ(m.type, BB_NMEA_WPL);
	EXPECT_NEAR(m.wpl.lat_deg, 47.2815, 1e-6);
	EXPECT_NEAR(m.wpl.lon_deg, -122.4380, 1e-6);
	EXPECT_STREQ(m.wpl.id, "WP4");

	s.clear();
	ASSERT_GT(encodeRte(2, 1, false, "CB-INBOUND", {"WP1", "WP2", "WP3"}, "EC", s), 0);
	EXPECT_EQ(s.substr(0, s.find('*')), "$ECRTE,2,1,c,CB-INBOUND,WP1,WP2,WP3");
	m = parse(s);
	ASSERT_EQ(m.type, BB_NMEA_RTE);
	EXPECT_EQ(m.rte.total, 2);
	EXPECT_EQ(m.rte.number, 1);
	EXPECT_EQ(m.rte.mode, 'c');
	EXPECT_STREQ(m.rte.route_id, "CB-INBOUND");
	ASSERT_EQ(m.rte.nwaypoints, 3);
	EXPECT_STREQ(m.rte.waypoint[2], "WP3");

	s.clear();
	RmbFields f;
	f.xte_m = 18.52; // 0.01 NM to starboard: steer left
	f.origin_id = "WP1";
	f.dest_id = "WP2";
	f.dest_lat_deg = 47.2760;
	f.dest_lon_deg = -122.4260;
	f.range_m = 963.04;
	f.bearing_deg = 124.04;
	f.closing_m_s = 2.5;
	ASSERT_GT(encodeRmb(f, "EC", s), 0);
	EXPECT_EQ(s.substr(0, s.find('*')), "$ECRMB,A,0.010,L,WP1,WP2,4716.5600,N,12225.5600,W,0.52,124.0,4.9,V,A");
	m = parse(s);
	ASSERT_EQ(m.type, BB_NMEA_RMB);
	EXPECT_TRUE(m.rmb.valid);
	EXPECT_EQ(m.rmb.steer, 'L');
	EXPECT_NEAR(m.rmb.xte_m, 18.52, 0.01);
	EXPECT_STREQ(m.rmb.dest_id, "WP2");
	EXPECT_NEAR(m.rmb.dest_lat_deg, 47.2760, 1e-6);
}

TEST(RouteEncode, BadIdsAndTooManyIdsAreRefused)
{
	std::string s;
	EXPECT_EQ(encodeWpl(47, -122, "A,B", "EC", s), -EINVAL);
	EXPECT_EQ(encodeWpl(47, -122, "", "EC", s), -EINVAL);
	EXPECT_EQ(encodeWpl(95, -122, "A", "EC", s), -ERANGE);
	EXPECT_EQ(encodeRte(1, 2, false, "R", {"A"}, "EC", s), -EINVAL);
	EXPECT_EQ(encodeRte(1, 1, false, "R", {}, "EC", s), -EINVAL);
	const std::vector<std::string> many(20, "WPT123");
	EXPECT_EQ(encodeRte(1, 1, false, "R", many, "EC", s), -E2BIG);
	EXPECT_TRUE(s.empty());
}

TEST(RouteEncode, TalkerSendsTheWholeRouteInSentencesThatFitAndAdvancesTheLeg)
{
	EcdisSpec spec;
	spec.route_id = "LONG-ROUTE-NAME";
	std::vector<bb::Geodetic> wps;
	for (int i = 0; i < 25; i++)
		wps.push_back({47.0 + 0.01 * i, -122.0, 0});
	EcdisTalker t(spec, wps);
	const std::vector<std::string> out = lines(t.routeSentences());
	size_t wpl = 0, rte_ids = 0;
	int total = 0;
	for (const std::string &l : out) {
		EXPECT_LE(l.size(), 82u + 2) << l;
		const bb_nmea_message m = parse(l);
		if (m.type == BB_NMEA_WPL)
			wpl++;
		if (m.type == BB_NMEA_RTE) {
			rte_ids += m.rte.nwaypoints;
			total = m.rte.total;
		}
	}
	EXPECT_EQ(wpl, 25u);
	EXPECT_EQ(rte_ids, 25u);
	EXPECT_GE(total, 3);

	// Between WP1 and WP2, 20 m east of the northbound track: to starboard.
	const bb::Geodetic own{47.005, -122.0 + 20 / (6.39e6 * std::cos(47.005 * M_PI / 180)) * 180 / M_PI, 0};
	bb_nmea_message m = parse(t.rmb(own, {3, 0}));
	EXPECT_STREQ(m.rmb.dest_id, "WP2");
	EXPECT_EQ(m.rmb.steer, 'L');
	EXPECT_NEAR(m.rmb.xte_m, 20, 1);
	EXPECT_EQ(m.rmb.arrival, 'V');
	// Past WP2's perpendicular: the next leg.
	m = parse(t.rmb({47.0105, -122.0, 0}, {3, 0}));
	EXPECT_STREQ(m.rmb.dest_id, "WP3");
	EXPECT_STREQ(m.rmb.origin_id, "WP2");
}
