// SPDX-License-Identifier: MIT
// Each kind of bad input gives exactly the expected file, line, column, key
// path and reason; all errors of a file are reported at once; a failed load
// leaves the output untouched.
#include <bb/config/config.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <string>
#include <vector>

namespace {

struct Expected {
	int line;
	int column;
	std::string key_path;
	std::string reason;
};

std::string fixture(const char *name)
{
	return std::string(BB_TEST_DATA_DIR) + "/config/" + name;
}

std::string all(const std::vector<bb::ConfigError> &errors)
{
	std::string s;
	for (const auto &e : errors)
		s += e.format() + "\n";
	return s;
}

void expectErrors(const std::string &file, const std::vector<bb::ConfigError> &got, const std::vector<Expected> &want)
{
	ASSERT_EQ(got.size(), want.size()) << all(got);
	for (std::size_t i = 0; i < want.size(); ++i) {
		SCOPED_TRACE("error " + std::to_string(i) + ": " + got[i].format());
		EXPECT_EQ(got[i].file, file);
		EXPECT_EQ(got[i].line, want[i].line);
		EXPECT_EQ(got[i].column, want[i].column);
		EXPECT_EQ(got[i].key_path, want[i].key_path);
		EXPECT_EQ(got[i].reason, want[i].reason);
	}
}

// GIVEN a fixture file, WHEN it is loaded, THEN it fails with exactly @want
// and the output keeps its previous value.
void expectFileErrors(const char *name, const std::vector<Expected> &want)
{
	const std::string path = fixture(name);
	bb::Config out;
	out.version = 42;
	out.sensors.serial.emplace_back();
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigFile(path, out, errors), -EINVAL);
	expectErrors(path, errors, want);
	EXPECT_EQ(out.version, 42);
	EXPECT_EQ(out.sensors.serial.size(), 1u);
}

void expectStringErrors(const std::string &text, const std::vector<Expected> &want)
{
	bb::Config out;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigString(text, "<test>", out, errors), -EINVAL);
	expectErrors("<test>", errors, want);
}

const char *kBaudRates = "300, 600, 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600";

} // namespace

TEST(ConfigErrors, UnknownKeySuggestsTheNearestKnownKey)
{
	expectFileErrors("bad-unknown-key.yaml",
			 {{6, 7, "sensors.serial[0].bud", "unknown key (did you mean 'baud'?)"},
			  {8, 5, "sensors.imu.enabeld", "unknown key (did you mean 'enabled'?)"},
			  {9, 1, "overlay", "unknown key (did you mean 'overlays'?)"},
			  {11, 1, "frobnicate",
			   "unknown key (known keys here: version, sensors, installation, fusion, overlays, vision, outputs, charted_aids, route, charts)"}});
}

TEST(ConfigErrors, WrongTypeOfEveryKind)
{
	expectFileErrors(
		"bad-wrong-type.yaml",
		{{6, 13, "sensors.serial[0].baud", "expected an integer, got 'fast'"},
		 {7, 25, "sensors.serial[0].require_checksum",
		  "expected true/false, got 'yes' (a YAML 1.1 spelling; YAML 1.2 booleans are only true and false)"},
		 {8, 19, "sensors.serial[0].latency_ms", "expected an integer, got the quoted string \"110\""},
		 {10, 14, "sensors.imu.enabled", "expected true/false, got '1'"},
		 {13, 15, "installation.camera.p_s_sc_m", "expected a list of 3 numbers, got a list of 2"},
		 {14, 31, "installation.camera.intrinsics_px[2]", "expected a number, got 'x'"},
		 {15, 24, "installation.camera.R_s_c[1]", "expected a row of 3 numbers, got a list of 2"},
		 {17, 15, "installation.ship.length_m", "expected a number, got a list"},
		 {19, 12, "outputs.display", "expected a mapping, got 'offscreen'"}});
}

TEST(ConfigErrors, OutOfRange)
{
	expectFileErrors("bad-out-of-range.yaml",
			 {{6, 19, "sensors.serial[0].latency_ms", "5000 is out of range 0 .. 2000 ms"},
			  {8, 14, "sensors.imu.address", "0x7a is out of range 0x08 .. 0x77"},
			  {11, 22, "installation.camera.p_s_sc_m[2]", "600.5 is out of range -500 .. 500 m"},
			  {14, 14, "charted_aids[0].lat_deg", "-95 is out of range -90 .. 90 deg"}});
}

TEST(ConfigErrors, NotInTheAllowedSet)
{
	expectFileErrors("bad-not-in-set.yaml",
			 {{6, 13, "sensors.serial[0].baud", std::string("4801 is not one of ") + kBaudRates + " Bd"},
			  {7, 15, "sensors.serial[0].parity", "'Even' is not one of none, even, odd (did you mean 'even'?)"},
			  {8, 13, "sensors.serial[0].role", "'compass' is not one of gnss, heading, ais, log, mru, radar, ecdis, mixed"},
			  {10, 20, "sensors.imu.accel_range_g", "3 is not one of 2, 4, 8, 16 g"},
			  {12, 14, "sensors.camera.backend",
			   "'v4l' is not one of v4l2, libcamera, replay, none (did you mean 'v4l2'?)"}});
}

TEST(ConfigErrors, MissingRequiredKeyIsReportedAtItsParentMapping)
{
	expectFileErrors("bad-missing-required.yaml",
			 {{4, 7, "sensors.serial[0].device", "missing required key"},
			  {6, 7, "sensors.serial[1].name", "missing required key"},
			  {8, 5, "charted_aids[0].lat_deg", "missing required key"},
			  {8, 5, "charted_aids[0].lon_deg", "missing required key"},
			  {13, 7, "outputs.nmea.udp.address", "missing required key"}});
}

TEST(ConfigErrors, DuplicateKeys)
{
	expectFileErrors("bad-duplicate-key.yaml",
			 {{7, 7, "sensors.serial[0].baud", "duplicate key (first defined at line 6)"},
			  {11, 1, "outputs", "duplicate key (first defined at line 8)"}});
}

TEST(ConfigErrors, UnsupportedVersionIsReportedAlone)
{
	// GIVEN version 2 and an unknown key, THEN only the version is reported:
	// the rest of a file in another format means nothing to this loader.
	expectFileErrors("bad-version.yaml",
			 {{1, 10, "version", "unsupported version 2 (this bridgebox reads version 1)"}});
}

TEST(ConfigErrors, MissingOrMistypedVersion)
{
	expectStringErrors("# no version\nsensors:\n  serial: []\n", {{2, 1, "version", "missing required key"}});
	expectStringErrors("version: \"1\"\n", {{1, 10, "version", "expected an integer, got the quoted string \"1\""}});
	expectStringErrors("version: 1.0\n", {{1, 10, "version", "expected an integer, got '1.0'"}});
}

TEST(ConfigErrors, YamlSyntaxError)
{
	expectFileErrors("bad-syntax.yaml", {{5, 4, "", "YAML syntax error: end of map not found"}});
	expectStringErrors("version: 1\nsensors: [1, 2\n", {{3, 1, "", "YAML syntax error: end of sequence flow not found"}});
	// yaml-cpp 0.7's LoadAll() never returns on this one (issue #1040).
	expectStringErrors("\n,\n", {{2, 1, "", "YAML syntax error: unexpected ','"}});
}

TEST(ConfigErrors, DeepNestingAndMergeKeys)
{
	expectStringErrors("version: 1\nsensors: " + std::string(3000, '[') + "\n",
			   {{3, 1, "", "YAML syntax error: nested more than 499 levels deep"}});
	expectStringErrors("version: 1\n"
			   "sensors:\n"
			   "  serial:\n"
			   "    - {name: a, device: /dev/ttyS0}\n"
			   "    - <<: {baud: 9600}\n"
			   "      name: b\n"
			   "      device: \"\"\n",
			   {{5, 7, "sensors.serial[1].<<", "YAML merge keys (<<) are not supported; write the keys out"},
			    {7, 15, "sensors.serial[1].device", "invalid value '': expected a non-empty path"}});
}

TEST(ConfigErrors, EmptyFile)
{
	const char *reason = "empty file; expected a mapping that starts with 'version: 1'";
	expectFileErrors("bad-empty.yaml", {{1, 1, "", reason}});
	expectStringErrors("# only a comment\n", {{1, 1, "", reason}});
	expectStringErrors("---\n...\n", {{1, 1, "", reason}});
}

TEST(ConfigErrors, TopLevelListOrScalar)
{
	expectFileErrors("bad-top-level-list.yaml", {{2, 1, "", "expected a mapping at the top level, got a list"}});
	expectStringErrors("bridgebox\n", {{1, 1, "", "expected a mapping at the top level, got a scalar"}});
}

TEST(ConfigErrors, MoreThanOneDocument)
{
	expectStringErrors("version: 1\n---\nversion: 1\n",
			   {{2, 1, "", "more than one YAML document; a configuration file holds exactly one"}});
}

TEST(ConfigErrors, CrossFieldRules)
{
	expectFileErrors(
		"bad-cross-field.yaml",
		{{6, 13, "sensors.serial[1].name", "duplicate input name 'gnss' (also sensors.serial[0])"},
		 {7, 15, "sensors.serial[1].device", "device '/dev/ttyAMA0' is already used by sensors.serial[0]"},
		 {10, 13, "sensors.imu.odr_hz", "250 Hz is not a rate of the icm42688p (100, 200, 500, 1000)"},
		 {13, 22, "sensors.gpio.status_led_line", "GPIO line 18 is already used by sensors.gpio.pps_line"},
		 {17, 20, "installation.camera.intrinsics_px",
		  "principal point (1961.72, 438.6) px lies outside the 1920x880 px image"},
		 {18, 12, "installation.camera.R_s_c", "not a rotation matrix: max |(R^T R - I)_ij| = 0.5 exceeds 0.001"},
		 {20, 14, "installation.imu.R_s_imu",
		  "not a rotation matrix: determinant -1 (a reflection; one axis has the wrong sign)"}});
}

TEST(ConfigErrors, CrossFieldRulesPointAtTheNearestMappingForDefaultedKeys)
{
	// GIVEN an IMU at an lsm6dsox address but the default chip (icm42688p)
	// and a drdy line that is also the PPS line.
	expectStringErrors("version: 1\n"
			   "sensors:\n"
			   "  imu:\n"
			   "    enabled: true\n"
			   "    address: 0x6a\n"
			   "    drdy_gpio_line: 18\n"
			   "  gpio: {pps_line: 18}\n",
			   {{5, 14, "sensors.imu.address", "0x6a is not an address of the icm42688p (0x68, 0x69)"},
			    {6, 21, "sensors.imu.drdy_gpio_line", "GPIO line 18 is already used by sensors.gpio.pps_line"}});
	// THEN a rule about keys left at their defaults points at their mapping.
	expectStringErrors("version: 1\ninstallation:\n  ship: {length_m: 20}\n",
			   {{3, 9, "installation.ship.beam_m", "beam 20 m is not smaller than the length 20 m"}});
	expectStringErrors("version: 1\noutputs:\n  nmea:\n    enabled: true\n",
			   {{4, 14, "outputs.nmea.enabled",
			     "enabled, but neither outputs.nmea.device nor outputs.nmea.udp is set"}});
	expectStringErrors("version: 1\nsensors:\n  camera: {backend: v4l2, height_px: 720}\n",
			   {{3, 38, "installation.camera.image_size_px",
			     "calibrated for 1920x1080 px but sensors.camera captures 1920x720 px"}});
}

TEST(ConfigErrors, CrossFieldRulesOnInputsAndAids)
{
	expectStringErrors("version: 1\n"
			   "sensors:\n"
			   "  serial:\n"
			   "    - {name: nav, device: /dev/ttyS0}\n"
			   "  udp:\n"
			   "    - {name: mux, port: 10110}\n"
			   "    - {name: nav, bind_address: 192.168.1.5, port: 10110}\n"
			   "charted_aids:\n"
			   "  - {name: P1, lat_deg: 1, lon_deg: 2, type: special}\n"
			   "  - {name: P1, lat_deg: 1, lon_deg: 3, type: special}\n",
			   {{7, 14, "sensors.udp[1].name", "duplicate input name 'nav' (also sensors.serial[0])"},
			    {7, 52, "sensors.udp[1].port", "port 10110 on 192.168.1.5 is already used by sensors.udp[0]"},
			    {10, 12, "charted_aids[1].name", "duplicate aid name 'P1' (also charted_aids[0])"}});
}

// A charted aid's light character is read by the light parser
// (bb/core/light_character.h); its reason names what is wrong.
TEST(ConfigErrors, LightCharacterOfAnAid)
{
	expectStringErrors("version: 1\n"
			   "charted_aids:\n"
			   "  - {name: P1, lat_deg: 1, lon_deg: 2, type: special, light: \"Fl R\"}\n"
			   "  - {name: P2, lat_deg: 1, lon_deg: 3, type: special, light: \"Fl(2) G 6s\"}\n"
			   "  - {name: P3, lat_deg: 1, lon_deg: 4, type: special, light: Blink}\n"
			   "  - {name: P4, lat_deg: 1, lon_deg: 5, type: special, light: \"Fl(5) R 2s\"}\n",
			   {{3, 62, "charted_aids[0].light", "light character 'Fl R': 'Fl' needs a period like 6s"},
			    {5, 62, "charted_aids[2].light",
			     "light character 'Blink': unsupported rhythm 'Blink' (F, Fl, LFl, Q, VQ, Iso, Oc)"},
			    {6, 62, "charted_aids[3].light",
			     "light character 'Fl(5) R 2s': the flashes of 'Fl(5)' take longer than the period"}});
}

TEST(ConfigErrors, BooleansAndNumbersFollowYaml12)
{
	expectStringErrors("version: 1\n"
			   "overlays:\n"
			   "  grid: on\n"
			   "  zoom: \"true\"\n"
			   "  attitude_sigma_fade_deg: .inf\n"
			   "  range_ring_spacing_m: 1_852\n",
			   {{3, 9, "overlays.grid",
			     "expected true/false, got 'on' (a YAML 1.1 spelling; YAML 1.2 booleans are only true and false)"},
			    {4, 9, "overlays.zoom", "expected true/false, got the quoted string \"true\""},
			    {5, 28, "overlays.attitude_sigma_fade_deg", "expected a finite number, got '.inf'"},
			    {6, 25, "overlays.range_ring_spacing_m", "expected a number, got '1_852'"}});
}

TEST(ConfigErrors, EmptyValuesAndWrongContainers)
{
	expectStringErrors("version: 1\n"
			   "sensors:\n"
			   "  serial:\n"
			   "    name: gnss\n"
			   "  camera:\n"
			   "    device:\n"
			   "    fps:\n",
			   {{4, 5, "sensors.serial", "expected a list, got a mapping"},
			    {6, 5, "sensors.camera.device", "expected a string, got an empty value"},
			    {7, 5, "sensors.camera.fps", "expected a number, got an empty value"}});
	expectStringErrors("version: 1\nsensors:\n  serial:\n    - gnss\n",
			   {{4, 7, "sensors.serial[0]", "expected a mapping, got 'gnss'"}});
}

TEST(ConfigErrors, StringRules)
{
	expectStringErrors("version: 1\n"
			   "sensors:\n"
			   "  serial:\n"
			   "    - {name: GNSS 1, device: /dev/ttyS0}\n"
			   "outputs:\n"
			   "  recording: {directory: recordings}\n"
			   "  modbus: {listen_address: localhost}\n",
			   {{4, 14, "sensors.serial[0].name",
			     "invalid value 'GNSS 1': expected 1 to 32 characters of a-z, 0-9, '_', '-'"},
			    {6, 26, "outputs.recording.directory", "invalid value 'recordings': expected an absolute path"},
			    {7, 28, "outputs.modbus.listen_address",
			     "invalid value 'localhost': expected an IPv4 or IPv6 address"}});
}

TEST(ConfigErrors, TooManyListEntries)
{
	std::string text = "version: 1\nsensors:\n  udp:\n";
	for (int i = 0; i < 17; ++i)
		text += "    - {name: u" + std::to_string(i) + ", port: " + std::to_string(10000 + i) + "}\n";
	expectStringErrors(text, {{4, 5, "sensors.udp", "too many entries: 17 (at most 16)"}});
}

TEST(ConfigErrors, UnreadableFile)
{
	bb::Config out;
	std::vector<bb::ConfigError> errors;
	const std::string missing = fixture("does-not-exist.yaml");
	EXPECT_EQ(bb::loadConfigFile(missing, out, errors), -ENOENT);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].format(), missing + ": cannot read: No such file or directory");
	EXPECT_EQ(bb::loadConfigFile(std::string(BB_TEST_DATA_DIR) + "/config", out, errors), -EISDIR);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].line, 0);
}

TEST(ConfigErrors, FormatLeavesOutMissingParts)
{
	EXPECT_EQ((bb::ConfigError{"a.yaml", 3, 7, "sensors.imu", "why"}.format()), "a.yaml:3:7: sensors.imu: why");
	EXPECT_EQ((bb::ConfigError{"a.yaml", 3, 7, "", "why"}.format()), "a.yaml:3:7: why");
	EXPECT_EQ((bb::ConfigError{"a.yaml", 0, 0, "", "why"}.format()), "a.yaml: why");
}

TEST(ConfigErrors, FailedLoadLeavesAPreviousConfigUntouched)
{
	// GIVEN a loaded configuration (as before a SIGHUP reload).
	bb::Config cfg;
	std::vector<bb::ConfigError> errors;
	ASSERT_EQ(bb::loadConfigFile(std::string(BB_SOURCE_DIR) + "/config/examples/paranagua-bulk-carrier.yaml", cfg,
				     errors),
		  0);
	const std::string before = bb::configToYaml(cfg);
	// WHEN a file with a good first half and a bad key near the end is loaded.
	EXPECT_EQ(bb::loadConfigString("version: 1\nsensors:\n  serial: []\n  imu: {enabled: false}\n"
				       "charted_aids: nope\n",
				       "<sighup>", cfg, errors),
		  -EINVAL);
	// THEN nothing of it was applied.
	EXPECT_EQ(bb::configToYaml(cfg), before);
	ASSERT_EQ(errors.size(), 1u);
	EXPECT_EQ(errors[0].format(), "<sighup>:5:15: charted_aids: expected a list, got 'nope'");
}
