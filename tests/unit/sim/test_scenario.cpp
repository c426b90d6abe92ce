// SPDX-License-Identifier: MIT
// Scenario files are checked like bridgebox.yaml: file, line, column, key.
#include "sim_test_util.h"

#include <sys/stat.h>

#include <chrono>
#include <fcntl.h>
#include <future>

namespace {

// A minimal valid scenario; tests splice faults into it.
const std::string kBase = R"(version: 1
name: t
duration_s: 10
origin: [-25.5, -48.4, 0]
own_ship:
  route:
    - {east_m: 0, north_m: 0, speed_kn: 10}
    - {east_m: 1000, north_m: 0, speed_kn: 10}
)";

std::vector<bb::ConfigError> errorsOf(const std::string &text)
{
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::sim::loadScenarioString(text, "s.yaml", s, errors), -EINVAL);
	return errors;
}

} // namespace

TEST(Scenario, BundledScenariosLoad)
{
	for (const char *f : {"sample-voyage.yaml", "paranagua-sim.yaml", "paranagua-sim-set2.yaml"}) {
		const bb::sim::Scenario s = simtest::loadScenario(simtest::scenarioPath(f));
		EXPECT_FALSE(s.name.empty()) << f;
		EXPECT_GE(s.own_ship.route.size(), 2u) << f;
	}
}

TEST(Scenario, MinimalScenarioLoads)
{
	bb::sim::Scenario s;
	std::vector<bb::ConfigError> errors;
	ASSERT_EQ(bb::sim::loadScenarioString(kBase, "s.yaml", s, errors), 0);
	EXPECT_TRUE(s.own_ship.route[1].at.world);
	EXPECT_EQ(s.imu.noise, bb::sim::ImuNoise::kSet1);
}

TEST(Scenario, UnknownKeyWithSuggestion)
{
	const auto e = errorsOf(kBase + "gnss:\n  rate_hzz: 5\n");
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].line, 10);
	EXPECT_EQ(e[0].key_path, "gnss.rate_hzz");
	EXPECT_NE(e[0].reason.find("did you mean 'rate_hz'"), std::string::npos) << e[0].reason;
}

TEST(Scenario, NegativeSpeedIsOutOfRange)
{
	std::string t = kBase;
	t.replace(t.find("speed_kn: 10}"), 13, "speed_kn: -3}");
	const auto e = errorsOf(t);
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].key_path, "own_ship.route[0].speed_kn");
	EXPECT_EQ(e[0].line, 7);
}

TEST(Scenario, CameraWithNoPixels)
{
	const auto e = errorsOf(kBase + "cameras:\n  - image_size_px: [0, 720]\n");
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].key_path, "cameras[0].image_size_px[0]");
	EXPECT_EQ(e[0].line, 10);
}

TEST(Scenario, BuoyTenThousandKilometresAway)
{
	const auto e = errorsOf(kBase + "aids:\n  - {name: far, lat_deg: 50.0, lon_deg: 10.0}\n");
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].key_path, "aids[0]");
	EXPECT_EQ(e[0].line, 10);
	EXPECT_NE(e[0].reason.find("km from the world origin"), std::string::npos) << e[0].reason;
}

TEST(Scenario, PlaceGivenTwiceOrNotAtAll)
{
	auto e = errorsOf(kBase + "aids:\n  - {name: a, east_m: 1, lat_deg: -25.5, lon_deg: -48.4}\n");
	ASSERT_EQ(e.size(), 1u);
	EXPECT_NE(e[0].reason.find("not both"), std::string::npos);
	e = errorsOf(kBase + "aids:\n  - {name: a}\n");
	ASSERT_EQ(e.size(), 1u);
	EXPECT_NE(e[0].reason.find("no position"), std::string::npos);
}

TEST(Scenario, CrossFieldRules)
{
	// Duplicate MMSI, bad light, one-waypoint route, a rotation that is not one.
	const auto e = errorsOf(kBase +
				"aids:\n"
				"  - {name: a, east_m: 10, north_m: 0, mmsi: 997000001, light: 'Fl(2) X 6s'}\n"
				"  - {name: b, east_m: 20, north_m: 0, mmsi: 997000001}\n"
				"imu:\n  R_s_imu: [1, 0, 0, 0, 1, 0, 0, 0.5, 0.5]\n");
	ASSERT_EQ(e.size(), 3u);
	// In file order.
	EXPECT_EQ(e[0].key_path, "aids[0].light");
	EXPECT_EQ(e[1].key_path, "aids[1].mmsi");
	EXPECT_EQ(e[2].key_path, "imu.R_s_imu");
}

TEST(Scenario, TargetKindsAndRadarTracks)
{
	// GIVEN a boat without AIS that still has an MMSI, a ship with AIS and
	// none, a ship at aircraft speed, and a radar tracking an aircraft and
	// a name no target has
	const std::string route = "    route: [{east_m: 0, north_m: 500, speed_kn: 5}, {east_m: 900, north_m: 500, speed_kn: 5}]\n";
	const auto e = errorsOf(kBase +
				"radar:\n  enabled: true\n  tracks: [{target: SAR}, {target: GHOST}]\n"
				"targets:\n"
				"  - name: BOAT\n    ais: false\n    mmsi: 710000001\n" + route +
				"  - name: SHIP\n" + route +
				"  - name: SAR\n    kind: sar_aircraft\n    mmsi: 111710021\n"
				"    route: [{east_m: 0, north_m: 900, speed_kn: 90}, {east_m: 900, north_m: 900, speed_kn: 90}]\n"
				"  - name: FAST\n    mmsi: 710000002\n"
				"    route: [{east_m: 0, north_m: 900, speed_kn: 90}, {east_m: 900, north_m: 900, speed_kn: 90}]\n");
	// THEN each is refused at its key
	for (const auto &x : e)
		SCOPED_TRACE(x.format());
	ASSERT_EQ(e.size(), 5u) << (e.size() > 5 ? e[5].format() : "");
	EXPECT_EQ(e[0].key_path, "radar.tracks[0].target");
	EXPECT_NE(e[0].reason.find("aircraft"), std::string::npos) << e[0].reason;
	EXPECT_EQ(e[1].key_path, "radar.tracks[1].target");
	EXPECT_EQ(e[2].key_path, "targets[0].mmsi");
	EXPECT_EQ(e[3].key_path, "targets[1].mmsi");
	EXPECT_EQ(e[4].key_path, "targets[3].route[0].speed_kn");
}

TEST(Scenario, WrongTypeAndVersion)
{
	std::string t = kBase;
	t.replace(t.find("duration_s: 10"), 14, "duration_s: ten");
	auto e = errorsOf(t);
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].key_path, "duration_s");
	t = kBase;
	t.replace(0, 10, "version: 7");
	e = errorsOf(t);
	ASSERT_EQ(e.size(), 1u);
	EXPECT_EQ(e[0].key_path, "version");
}

TEST(Scenario, ControlCharactersAndFifosAreRefusedAsInBridgeboxYaml)
{
	// GIVEN a NUL in a value (yaml-cpp would read "<NUL>x41" as 'A') and an
	// ESC in a comment, THEN both are errors at their line:col.
	std::string t = kBase;
	t.replace(t.find("name: t"), 7, std::string("name: t\0x41 # \x1b", 15));
	const auto e = errorsOf(t);
	ASSERT_EQ(e.size(), 2u);
	EXPECT_EQ(e[0].format(), "s.yaml:2:8: control character 0x00 (NUL) is not allowed (of the control characters "
				 "only tab, CR and LF are)");
	EXPECT_EQ(e[1].line, 2);
	EXPECT_EQ(e[1].column, 15);
	// GIVEN a FIFO as the scenario path, THEN it is refused at once (a
	// blocking open would wait for a writer for ever: one is opened after 5 s
	// to release a regression rather than hang).
	const std::string fifo = simtest::tmpPath("scenario.fifo");
	::unlink(fifo.c_str());
	ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
	std::vector<bb::ConfigError> errors;
	std::future<int> ret = std::async(std::launch::async, [&] {
		bb::sim::Scenario s;
		return bb::sim::loadScenarioFile(fifo, s, errors);
	});
	if (ret.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
		ADD_FAILURE() << "loadScenarioFile blocked on a FIFO";
		const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
		if (w >= 0)
			::close(w);
	}
	EXPECT_EQ(ret.get(), -EBADFD);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].format(), fifo + ": cannot read: a FIFO (named pipe), not a regular file");
}

TEST(Scenario, ReferenceInDocsIsCurrent)
{
	// docs/SIMULATOR.md ends with the generated key reference; regenerate it
	// after changing a key (the command is in the file, above the marker).
	const std::string doc = simtest::readFile(std::string(BB_SOURCE_DIR) + "/docs/SIMULATOR.md");
	const std::string marker = "## Scenario key reference\n\n";
	const size_t at = doc.find(marker);
	ASSERT_NE(at, std::string::npos);
	EXPECT_TRUE(doc.substr(at + marker.size()) == bb::sim::scenarioReferenceMarkdown())
		<< "docs/SIMULATOR.md is stale: regenerate its key reference with `bridgebox scenario-schema`";
}
