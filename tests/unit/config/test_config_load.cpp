// SPDX-License-Identifier: MIT
// Good input: the shipped files load, values land in the right members,
// defaults are the declared ones, YAML written back reads back the same.
#include <bb/config/config.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kDefaultPath = std::string(BB_SOURCE_DIR) + "/config/default.yaml";
const std::string kExamplePath = std::string(BB_SOURCE_DIR) + "/config/examples/paranagua-bulk-carrier.yaml";

std::string readFile(const std::string &path)
{
	std::ifstream f(path, std::ios::binary);
	std::stringstream ss;
	ss << f.rdbuf();
	return ss.str();
}

std::string all(const std::vector<bb::ConfigError> &errors)
{
	std::string s;
	for (const auto &e : errors)
		s += e.format() + "\n";
	return s;
}

bb::Config loadOk(const std::string &text)
{
	bb::Config cfg;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigString(text, "<test>", cfg, errors), 0) << all(errors);
	EXPECT_TRUE(errors.empty());
	return cfg;
}

bb::Config loadFileOk(const std::string &path)
{
	bb::Config cfg;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigFile(path, cfg, errors), 0) << all(errors);
	return cfg;
}

} // namespace

TEST(ConfigLoad, DefaultFileIsTheDeclaredDefaultsWithOffscreenDisplay)
{
	// GIVEN config/default.yaml, WHEN loaded, THEN it equals a
	// default-constructed Config except for the keys it deliberately sets.
	const bb::Config cfg = loadFileOk(kDefaultPath);
	bb::Config expected;
	expected.outputs.display.backend = bb::DisplayBackend::kOffscreen;
	EXPECT_EQ(bb::configToYaml(cfg), bb::configToYaml(expected));
	// The hardware-free promises, spelled out.
	EXPECT_TRUE(cfg.sensors.serial.empty());
	EXPECT_TRUE(cfg.sensors.udp.empty());
	EXPECT_FALSE(cfg.sensors.imu.enabled);
	EXPECT_EQ(cfg.sensors.camera.backend, bb::CameraBackend::kNone);
	EXPECT_EQ(cfg.outputs.display.backend, bb::DisplayBackend::kOffscreen);
	EXPECT_FALSE(cfg.outputs.recording.enabled);
}

TEST(ConfigLoad, EmbeddedDefaultIsTheFile)
{
	EXPECT_EQ(std::string(bb::defaultConfigYaml()), readFile(kDefaultPath));
	const bb::Config cfg = loadOk(std::string(bb::defaultConfigYaml()));
	EXPECT_EQ(bb::configToYaml(cfg), bb::configToYaml(loadFileOk(kDefaultPath)));
}

TEST(ConfigLoad, VersionOnlyGivesTheDefaults)
{
	EXPECT_EQ(bb::configToYaml(loadOk("version: 1\n")), bb::configToYaml(bb::Config{}));
	const bb::Config d;
	EXPECT_EQ(d.version, 1);
	EXPECT_EQ(d.sensors.imu.odr_hz, 200);
	EXPECT_EQ(d.sensors.imu.address, 0x68);
	EXPECT_EQ(d.outputs.recording.chunk_duration_ms, 1000);
	EXPECT_EQ(d.outputs.recording.directory, "/var/lib/bridgebox/recordings");
	EXPECT_DOUBLE_EQ(d.overlays.attitude_sigma_fade_deg, 1.0);
	// List elements are defaulted too.
	const bb::SerialPortConfig p;
	EXPECT_EQ(p.baud_bd, 4800);
	EXPECT_EQ(p.parity, bb::Parity::kNone);
	EXPECT_EQ(p.data_bits, 8);
	EXPECT_EQ(p.max_sentence_length, 82);
	EXPECT_TRUE(p.require_checksum);
}

TEST(ConfigLoad, ExampleInstallation)
{
	const bb::Config c = loadFileOk(kExamplePath);
	ASSERT_EQ(c.sensors.serial.size(), 3u);
	EXPECT_EQ(c.sensors.serial[0].name, "gnss");
	EXPECT_EQ(c.sensors.serial[0].baud_bd, 4800);
	EXPECT_EQ(c.sensors.serial[1].role, bb::InputRole::kAis);
	EXPECT_EQ(c.sensors.serial[1].baud_bd, 38400);
	EXPECT_EQ(c.sensors.serial[2].role, bb::InputRole::kHeading);
	EXPECT_EQ(c.sensors.serial[2].device, "/dev/bb-compass");
	EXPECT_TRUE(c.sensors.imu.enabled);
	EXPECT_EQ(c.sensors.imu.i2c_bus, 1);
	EXPECT_EQ(c.sensors.imu.address, 0x68);
	EXPECT_EQ(c.sensors.imu.drdy_gpio_line, 24);
	EXPECT_EQ(c.sensors.gpio.pps_line, 18);
	EXPECT_EQ(c.sensors.camera.backend, bb::CameraBackend::kV4l2);
	EXPECT_EQ(c.sensors.camera.width_px, 1920);
	EXPECT_EQ(c.sensors.camera.height_px, 1080);
	const std::array<double, 4> k{796.32, 748.41, 961.72, 438.60};
	EXPECT_EQ(c.installation.camera.intrinsics_px, k);
	// The dissertation's R^c_s = [[0,-1,0],[0,0,-1],[1,0,0]], transposed.
	const bb::Matrix3Rows R_s_c{0, 0, 1, -1, 0, 0, 0, -1, 0};
	EXPECT_EQ(c.installation.camera.R_s_c, R_s_c);
	const bb::Matrix3Rows R_s_imu{1, 0, 0, 0, -1, 0, 0, 0, -1};
	EXPECT_EQ(c.installation.imu.R_s_imu, R_s_imu);
	EXPECT_EQ(c.outputs.display.backend, bb::DisplayBackend::kKms);
	EXPECT_TRUE(c.outputs.recording.enabled);
	ASSERT_EQ(c.charted_aids.size(), 3u);
	EXPECT_EQ(c.charted_aids[1].type, bb::AidType::kLateralStarboard);
	EXPECT_EQ(c.charted_aids[1].region, bb::IalaRegion::kB);
	EXPECT_DOUBLE_EQ(c.charted_aids[1].lat_deg, -25.5652);
}

TEST(ConfigLoad, ChartedAidLight)
{
	bb::Config c;
	std::vector<bb::ConfigError> errors;
	ASSERT_EQ(bb::loadConfigString("version: 1\n"
				       "charted_aids:\n"
				       "  - {name: P1, lat_deg: 1, lon_deg: 2, type: lateral_port, light: \"Fl G 4s\"}\n"
				       "  - {name: P2, lat_deg: 1, lon_deg: 3, type: special}\n",
				       "<test>", c, errors),
		  0);
	ASSERT_EQ(c.charted_aids.size(), 2u);
	EXPECT_EQ(c.charted_aids[0].light, "Fl G 4s");
	EXPECT_EQ(c.charted_aids[1].light, ""); // unlit
	EXPECT_TRUE(c.charted_aids[0].light_sectors.empty()); // from the chart only
}

TEST(ConfigLoad, WrittenYamlReadsBackTheSame)
{
	for (const std::string &path : {kDefaultPath, kExamplePath}) {
		SCOPED_TRACE(path);
		const bb::Config a = loadFileOk(path);
		const std::string yaml = bb::configToYaml(a);
		const bb::Config b = loadOk(yaml);
		EXPECT_EQ(bb::configToYaml(b), yaml);
	}
	// Doubles survive exactly, optional sections too.
	bb::Config c;
	c.overlays.attitude_sigma_fade_deg = 0.1 + 0.2;
	c.installation.camera.intrinsics_px = {1234.5678901234567, 1e3, 960.125, 540};
	c.outputs.nmea.udp.emplace();
	c.outputs.nmea.udp->address = "239.192.0.1";
	c.charted_aids.emplace_back();
	c.charted_aids.back().name = "a \"quoted\": name";
	const bb::Config d = loadOk(bb::configToYaml(c));
	EXPECT_EQ(d.overlays.attitude_sigma_fade_deg, 0.1 + 0.2);
	EXPECT_EQ(d.installation.camera.intrinsics_px, c.installation.camera.intrinsics_px);
	ASSERT_TRUE(d.outputs.nmea.udp.has_value());
	EXPECT_EQ(d.outputs.nmea.udp->address, "239.192.0.1");
	EXPECT_EQ(d.charted_aids.at(0).name, "a \"quoted\": name");
}

TEST(ConfigLoad, NumberSpellings)
{
	const bb::Config c = loadOk("version: 1\n"
				    "sensors:\n"
				    "  imu: {address: 0x69, odr_hz: 0o764, i2c_bus: +3}\n"
				    "  gpio: {pps_line: -1}\n"
				    "  camera: {fps: 2.5e1}\n"
				    "installation:\n"
				    "  ship: {length_m: 185, draft_m: .5}\n");
	EXPECT_EQ(c.sensors.imu.address, 0x69);
	EXPECT_EQ(c.sensors.imu.odr_hz, 500);
	EXPECT_EQ(c.sensors.imu.i2c_bus, 3);
	EXPECT_EQ(c.sensors.gpio.pps_line, -1);
	EXPECT_DOUBLE_EQ(c.sensors.camera.fps_hz, 25.0);
	EXPECT_DOUBLE_EQ(c.installation.ship.length_m, 185.0);
	EXPECT_DOUBLE_EQ(c.installation.ship.draft_m, 0.5);
}

TEST(ConfigLoad, BooleansAndStrings)
{
	const bb::Config c = loadOk("version: 1\n"
				    "overlays: {grid: True, zoom: FALSE, highlight: false}\n"
				    "outputs:\n"
				    "  display: {connector: \"HDMI-A-1\"}\n"
				    "charted_aids:\n"
				    "  - {name: 'no', lat_deg: 0, lon_deg: 0, type: special, region: B}\n");
	EXPECT_TRUE(c.overlays.grid);
	EXPECT_FALSE(c.overlays.zoom);
	EXPECT_FALSE(c.overlays.highlight);
	EXPECT_EQ(c.outputs.display.connector, "HDMI-A-1");
	EXPECT_EQ(c.charted_aids.at(0).name, "no");
}

TEST(ConfigLoad, MatrixAsNestedRowsOrNineNumbers)
{
	const bb::Config a = loadOk("version: 1\ninstallation:\n  imu:\n    R_s_imu: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]\n");
	const bb::Config b = loadOk("version: 1\ninstallation:\n  imu:\n    R_s_imu: [0, 1, 0, -1, 0, 0, 0, 0, 1]\n");
	const bb::Matrix3Rows want{0, 1, 0, -1, 0, 0, 0, 0, 1};
	EXPECT_EQ(a.installation.imu.R_s_imu, want);
	EXPECT_EQ(b.installation.imu.R_s_imu, want);
	// A rounded but valid rotation (45 deg about z) is within tolerance.
	loadOk("version: 1\ninstallation:\n  imu:\n    R_s_imu: [[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]]\n");
}

TEST(ConfigLoad, OptionalAndEmptySections)
{
	// An absent optional section is nullopt; a present one gets defaults.
	EXPECT_FALSE(loadOk("version: 1\n").outputs.nmea.udp.has_value());
	const bb::Config c = loadOk("version: 1\noutputs:\n  nmea:\n    udp: {address: 192.168.1.20}\n");
	ASSERT_TRUE(c.outputs.nmea.udp.has_value());
	EXPECT_EQ(c.outputs.nmea.udp->port, 10110);
	// `key:` with no value is an empty mapping or list.
	const bb::Config e = loadOk("version: 1\nsensors:\n  imu:\n  serial:\ncharted_aids:\n");
	EXPECT_EQ(e.sensors.imu.odr_hz, 200);
	EXPECT_TRUE(e.sensors.serial.empty());
	// Anchors and aliases are plain YAML and work.
	const bb::Config f = loadOk("version: 1\n"
				    "sensors:\n"
				    "  serial:\n"
				    "    - &port {name: a, device: /dev/ttyS0, baud: 9600}\n"
				    "    - {name: b, device: /dev/ttyS1}\n");
	EXPECT_EQ(f.sensors.serial.at(0).baud_bd, 9600);
}

TEST(ConfigLoad, Summary)
{
	EXPECT_EQ(bb::configSummary(loadFileOk(kExamplePath)),
		  "3 serial ports, imu icm42688p on i2c-1 0x68, camera v4l2 1920x1080@30");
	EXPECT_EQ(bb::configSummary(loadFileOk(kDefaultPath)), "0 serial ports, imu off, camera none");
	bb::Config c;
	c.sensors.serial.resize(1);
	c.sensors.udp.resize(2);
	c.sensors.camera.backend = bb::CameraBackend::kReplay;
	c.sensors.camera.fps_hz = 12.5;
	EXPECT_EQ(bb::configSummary(c), "1 serial port, 2 udp inputs, imu off, camera replay 1920x1080@12.5");
}

TEST(ConfigLoad, CheckConfigCommand)
{
	std::ostringstream out, err;
	EXPECT_EQ(bb::runCheckConfig(kExamplePath, out, err), 0);
	EXPECT_EQ(out.str(), kExamplePath + ": ok (3 serial ports, imu icm42688p on i2c-1 0x68, camera v4l2 1920x1080@30)\n");
	EXPECT_EQ(err.str(), "");

	const std::string bad = std::string(BB_TEST_DATA_DIR) + "/config/bad-duplicate-key.yaml";
	std::ostringstream out2, err2;
	EXPECT_EQ(bb::runCheckConfig(bad, out2, err2), 2);
	EXPECT_EQ(out2.str(), "");
	EXPECT_EQ(err2.str(), bad + ":7:7: sensors.serial[0].baud: duplicate key (first defined at line 6)\n" + bad +
				      ":11:1: outputs: duplicate key (first defined at line 8)\n");

	std::ostringstream out3, err3;
	EXPECT_EQ(bb::runCheckConfig("/nonexistent/bridgebox.yaml", out3, err3), 2);
	EXPECT_EQ(err3.str(), "/nonexistent/bridgebox.yaml: cannot read: No such file or directory\n");
}

TEST(ConfigLoad, EnumNames)
{
	EXPECT_STREQ(bb::enumName(bb::ImuChip::kLsm6dsox), "lsm6dsox");
	EXPECT_STREQ(bb::enumName(bb::AidType::kCardinalW), "cardinal_w");
	EXPECT_STREQ(bb::enumName(bb::IalaRegion::kB), "B");
	EXPECT_STREQ(bb::enumName(static_cast<bb::Parity>(99)), "?");
}
