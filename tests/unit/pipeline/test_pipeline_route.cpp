// SPDX-License-Identifier: MIT
// The planned route through the pipeline: the sample voyage's RTZ
// (config/routes/sample-voyage.rtz) agrees with the scenario's own route
// plan converted by the simulator's world frame; given to the pipeline, the
// tracker follows the simulated ship on the first leg (she steers the
// plan, so the cross-track error stays within the GNSS noise and the
// filter's error), the draw lists carry the route's panel from the first
// frame with a pose, and none before.
#include <bb/core/geodesy.h>
#include <bb/log/mcap_reader.h>
#include <bb/pipeline/pipeline.h>
#include <bb/route/route_io.h>
#include <bb/route/ecdis_route.h>
#include <bb/route/route_tracker.h>
#include <bb/sim/scenario.h>

#include "voyage_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

using namespace bb;

namespace {

route::Route sampleRoute()
{
	route::Route r;
	std::vector<route::RouteError> errors;
	EXPECT_EQ(route::readRouteFile(std::string(BB_SOURCE_DIR) + "/config/routes/sample-voyage.rtz", r, errors), 0);
	return r;
}

bool hasText(const overlay::DrawList &dl, const std::string &needle)
{
	for (const overlay::Text &t : dl.texts)
		if (t.utf8.find(needle) != std::string::npos)
			return true;
	return false;
}

} // namespace

TEST(PipelineRoute, SampleRouteIsTheScenarioPlan)
{
	const std::string yaml = readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/sample-voyage.yaml");
	sim::Scenario s;
	std::vector<ConfigError> errors;
	ASSERT_EQ(sim::loadScenarioString(yaml, "sample-voyage", s, errors), 0);
	const route::Route r = sampleRoute();
	ASSERT_EQ(r.waypoints.size(), s.own_ship.route.size());
	const WorldFrame world(Geodetic{s.origin[0], s.origin[1], s.origin[2]});
	for (size_t i = 0; i < r.waypoints.size(); i++) {
		const Geodetic g = world.geodeticFromWorld({s.own_ship.route[i].at.east_m, s.own_ship.route[i].at.north_m, 0});
		// 1e-7 deg: 1 cm, the file's 7 decimals.
		EXPECT_NEAR(r.waypoints[i].lat_deg, g.lat_deg, 1e-7) << i;
		EXPECT_NEAR(r.waypoints[i].lon_deg, g.lon_deg, 1e-7) << i;
	}
}

TEST(PipelineRoute, TrackerFollowsTheSimulatedShipAndThePanelShowsIt)
{
	const std::string out = simulateSampleVoyage("route", 30, {});
	VoyageReplay v;
	ASSERT_TRUE(v.open(out));
	StubRenderer *r = v.r;
	pipeline::Pipeline &p = *v.p;
	p.setRoute(sampleRoute());
	int with_pose = 0, panel_with_pose = 0, panel_without_pose = 0;
	double xte_max_m = 0;
	EXPECT_EQ(v.run([&](uint64_t) {
		const overlay::DrawList &dl = r->lists.back();
		const bool panel = hasText(dl, "XTE") && hasText(dl, "Canal bend");
		if (p.lastOverlay().world_symbols) {
			with_pose++;
			panel_with_pose += panel;
			const route::RouteStatus &st = p.routeTracker()->status();
			EXPECT_TRUE(st.valid);
			EXPECT_EQ(st.active_leg, 0u);
			xte_max_m = std::max(xte_max_m, std::fabs(st.xte_m));
		} else {
			panel_without_pose += panel;
		}
	}), 0);
	unlink(out.c_str());
	std::printf("%d frames with a pose, |XTE| max %.2f m\n", with_pose, xte_max_m);
	EXPECT_GT(with_pose, 300);
	EXPECT_EQ(panel_with_pose, with_pose);
	EXPECT_EQ(panel_without_pose, 0);
	EXPECT_LT(xte_max_m, 10.0);
}

TEST(PipelineRoute, WithoutARouteFileTheRouteTheEcdisSendsIsFollowed)
{
	// The simulated ECDIS sends the voyage's own route as WPL + RTE every
	// 10 s and RMB each second on its own port (role ecdis).
	const std::string out = simulateSampleVoyage("ecdis", 30, [](sim::Scenario &s) {
		s.ecdis.enabled = true;
		s.ecdis.route_id = "CANAL";
	});
	VoyageReplay v;
	ASSERT_TRUE(v.open(out));
	StubRenderer *r = v.r;
	pipeline::Pipeline &p = *v.p;
	int with_pose = 0, panel_with_pose = 0;
	double xte_max_m = 0, ecdis_xte_diff_max_m = 0;
	EXPECT_EQ(v.run([&](uint64_t) {
		if (!p.lastOverlay().world_symbols || !p.routeTracker())
			return;
		with_pose++;
		panel_with_pose += hasText(r->lists.back(), "ROUTE CANAL") && hasText(r->lists.back(), "WP2");
		const route::RouteStatus &st = p.routeTracker()->status();
		EXPECT_TRUE(st.valid);
		xte_max_m = std::max(xte_max_m, std::fabs(st.xte_m));
		// The ECDIS's own XTE (RMB, of the true position) and ours (of
		// the fused one) agree within the position errors.
		if (std::isfinite(p.ecdisRoute().ecdisXte_m()))
			ecdis_xte_diff_max_m =
				std::max(ecdis_xte_diff_max_m, std::fabs(p.ecdisRoute().ecdisXte_m() - st.xte_m));
	}), 0);
	unlink(out.c_str());
	const route::EcdisRouteCounters &c = p.ecdisRoute().counters();
	std::printf("%d frames with a pose and the ECDIS route, |XTE| max %.2f m, ECDIS vs ours %.2f m; "
		    "%llu WPL, %llu RTE, %llu routes\n",
		    with_pose, xte_max_m, ecdis_xte_diff_max_m, (unsigned long long)c.waypoints,
		    (unsigned long long)c.route_sentences, (unsigned long long)c.routes);
	EXPECT_FALSE(p.routeFromFile());
	EXPECT_EQ(c.waypoints, 3u * 3u); // 3 waypoints at t = 0, 10, 20 s
	EXPECT_EQ(c.route_sentences, 3u);
	EXPECT_EQ(c.routes, 1u); // the same route each time: taken once
	EXPECT_EQ(c.rejected, 0u);
	ASSERT_NE(p.routeTracker(), nullptr);
	EXPECT_EQ(p.routeTracker()->route().format, route::RouteFormat::kNmea);
	EXPECT_EQ(p.routeTracker()->route().waypoints.size(), 3u);
	EXPECT_GT(with_pose, 300);
	EXPECT_EQ(panel_with_pose, with_pose);
	EXPECT_LT(xte_max_m, 10.0);
	EXPECT_LT(ecdis_xte_diff_max_m, 10.0);
	EXPECT_EQ(p.ecdisRoute().destination(), "WP2");
}

TEST(PipelineRoute, ARouteFileWinsOverTheEcdis)
{
	const std::string out = simulateSampleVoyage("ecdis-file", 12, [](sim::Scenario &s) { s.ecdis.enabled = true; });
	VoyageReplay v;
	ASSERT_TRUE(v.open(out));
	pipeline::Pipeline &p = *v.p;
	p.setRoute(sampleRoute());
	EXPECT_EQ(v.run([&](uint64_t) {}), 0);
	unlink(out.c_str());
	EXPECT_TRUE(p.routeFromFile());
	EXPECT_EQ(p.ecdisRoute().counters().route_sentences, 2u);
	EXPECT_EQ(p.ecdisRoute().counters().routes, 0u);
	EXPECT_EQ(p.routeTracker()->route().format, route::RouteFormat::kRtz);
}
