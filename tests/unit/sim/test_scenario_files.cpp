// SPDX-License-Identifier: MIT
// A scenario's route file (RTZ) and chart (S-57 cell, through GDAL): the
// own-ship route, the aids and the shores come from the files, and every
// fault names the scenario file, the key and the file's own error.
#include "sim_test_util.h"

#include <cmath>

namespace {

const std::string kData = std::string(BB_SOURCE_DIR) + "/tests/data/";

std::string scenario(const std::string &own_ship, const std::string &chart)
{
	return "version: 1\nname: t\nduration_s: 10\norigin: [47.2815, -122.4380, 0]\nown_ship:\n" + own_ship +
	       (chart.empty() ? "" : "chart:\n" + chart);
}

const std::string kRoute = "  route_file: " + kData + "routes/commencement-bay-inbound.rtz\n";
const std::string kChart = "  path: " + kData + "enc/US5WA22M/US5WA22M.000\n  radius_m: 3000\n";

int load(const std::string &text, bb::sim::Scenario &s, std::vector<bb::ConfigError> &errors)
{
	const int ret = bb::sim::loadScenarioString(text, "s.yaml", s, errors);
	return ret < 0 ? ret : bb::sim::loadScenarioFiles(s, "s.yaml", errors);
}

const bb::sim::AidSpec *aidNamed(const bb::sim::Scenario &s, const std::string &name)
{
	for (const bb::sim::AidSpec &a : s.aids)
		if (a.name == name)
			return &a;
	return nullptr;
}

} // namespace

TEST(ScenarioFiles, RouteFromRtzStartsAtTheGivenWaypointAtTheMiddleOfEachSpeedWindow)
{
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	ASSERT_EQ(load(scenario(kRoute + "  route_from_id: 4\n", ""), s, errors), 0)
		<< (errors.empty() ? "" : errors[0].format());
	ASSERT_EQ(s.own_ship.route.size(), 3u); // waypoints 4, 5, 6
	EXPECT_TRUE(s.own_ship.route[0].at.geodetic);
	EXPECT_DOUBLE_EQ(s.own_ship.route[0].at.lat_deg, 47.2815);
	EXPECT_DOUBLE_EQ(s.own_ship.route[0].at.lon_deg, -122.4380);
	EXPECT_DOUBLE_EQ(s.own_ship.route[0].speed_kn, 5.0); // leg 4-5: speedMin 4, speedMax 6
	EXPECT_DOUBLE_EQ(s.own_ship.route[1].speed_kn, 4.0); // leg 5-6: 3 .. 5
	EXPECT_DOUBLE_EQ(s.own_ship.route[2].at.lat_deg, 47.2840);

	// From the first waypoint: all six, leg 1-2 from the default leg (6 .. 10).
	ASSERT_EQ(load(scenario(kRoute, ""), s, errors), 0);
	ASSERT_EQ(s.own_ship.route.size(), 6u);
	EXPECT_DOUBLE_EQ(s.own_ship.route[0].speed_kn, 8.0);
}

TEST(ScenarioFiles, ChartGivesTheCellsBuoysBeaconsLightsAndShoresWithinTheRadius)
{
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	const std::string ais = "  ais:\n    - {name: \"Commencement Bay Shoal Lighted Buoy A\", mmsi: 993672001}\n";
	ASSERT_EQ(load(scenario(kRoute + "  route_from_id: 4\n", kChart + ais), s, errors), 0)
		<< (errors.empty() ? "" : errors[0].format());
	EXPECT_EQ(s.aids.size(), 21u); // the BOY*/BCN* with a category within 3 km (of 43 in the cell)
	const bb::sim::AidSpec *a = aidNamed(s, "Commencement Bay Shoal Lighted Buoy A");
	ASSERT_NE(a, nullptr);
	EXPECT_EQ(a->category, bb::sim::IalaCategory::kSpecial); // BOYSPP
	EXPECT_EQ(a->region, bb::sim::Region::kB);               // the cell's M_NSYS: IALA B
	EXPECT_EQ(a->shape, "pillar");                          // BOYSHP 4
	EXPECT_EQ(a->light_character, "Fl Y 4s");               // its LIGHTS, RCID 76
	EXPECT_EQ(a->mmsi, 993672001);
	EXPECT_NEAR(a->at.lat_deg, 47.2728033, 1e-6);
	const bb::sim::AidSpec *b = aidNamed(s, "Blair Waterway Lighted Buoy 2");
	ASSERT_NE(b, nullptr);
	EXPECT_EQ(b->category, bb::sim::IalaCategory::kStarboard); // CATLAM 2
	EXPECT_EQ(b->light_character, "Fl R 4s");
	EXPECT_EQ(b->mmsi, 0);
	// Far outside the radius: not simulated.
	EXPECT_EQ(aidNamed(s, "Ruston Way Outfall Lighted Buoy"), nullptr);

	ASSERT_FALSE(s.shores.empty());
	for (const bb::sim::ShoreSpec &sh : s.shores) {
		ASSERT_GE(sh.points.size(), 2u);
		EXPECT_GE(sh.height_m, 0.5);
		for (const bb::sim::ShorePoint &p : sh.points)
			EXPECT_TRUE(p.at.geodetic && std::isfinite(p.at.lat_deg));
	}
	// The shores can be switched off; the aids stay.
	ASSERT_EQ(load(scenario(kRoute, kChart + "  shores: false\n"), s, errors), 0);
	EXPECT_TRUE(s.shores.empty());
	EXPECT_EQ(s.aids.size(), 21u);
}

TEST(ScenarioFiles, AScenarioWithFilesLoadsWithoutThemAsARecordedScenario)
{
	// loadScenarioString() reads no files: a recording's scenario loads
	// where its chart and route are not (the fusion report needs only its origin).
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	const std::string text = scenario("  route_file: gone.rtz\n", "  path: gone.000\n");
	ASSERT_EQ(bb::sim::loadScenarioString(text, "s.yaml", s, errors), 0);
	EXPECT_TRUE(s.own_ship.route.empty());
	EXPECT_TRUE(s.aids.empty());
}

TEST(ScenarioFiles, FaultsNameTheScenarioKeyAndTheFilesOwnError)
{
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	ASSERT_EQ(load(scenario("  route_file: gone.rtz\n", "  path: gone.000\n"), s, errors), -EINVAL);
	ASSERT_EQ(errors.size(), 2u);
	EXPECT_EQ(errors[0].line, 6);
	EXPECT_EQ(errors[0].key_path, "own_ship.route_file");
	EXPECT_NE(errors[0].reason.find("gone.rtz"), std::string::npos) << errors[0].reason;
	EXPECT_EQ(errors[1].line, 8);
	EXPECT_EQ(errors[1].key_path, "chart.path");
	EXPECT_NE(errors[1].reason.find("gone.000"), std::string::npos) << errors[1].reason;

	ASSERT_EQ(load(scenario(kRoute + "  route_from_id: 6\n", ""), s, errors), -EINVAL);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].key_path, "own_ship.route_from_id");
	EXPECT_NE(errors[0].reason.find("no waypoint 6 with a leg after it"), std::string::npos);

	ASSERT_EQ(load(scenario(kRoute, kChart + "  ais:\n    - {name: NOT THERE, mmsi: 993672001}\n"), s, errors),
		  -EINVAL);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].key_path, "chart.ais");
	EXPECT_NE(errors[0].reason.find("'NOT THERE'"), std::string::npos);

	// A route and a route file: one of them.
	errors.clear();
	const std::string both = kRoute + "  route:\n    - {east_m: 0, north_m: 0, speed_kn: 5}\n"
					  "    - {east_m: 100, north_m: 0, speed_kn: 5}\n";
	EXPECT_EQ(bb::sim::loadScenarioString(scenario(both, ""), "s.yaml", s, errors), -EINVAL);
	ASSERT_FALSE(errors.empty());
	EXPECT_EQ(errors[0].reason, "give either route or route_file, not both");
}

TEST(ScenarioFiles, BundledChartScenarioLoads)
{
	const bb::sim::Scenario s = simtest::loadScenario(simtest::scenarioPath("commencement-bay.yaml"));
	EXPECT_EQ(s.name, "commencement-bay");
	EXPECT_EQ(s.own_ship.route.size(), 3u);
	EXPECT_GT(s.aids.size(), 30u);
}
