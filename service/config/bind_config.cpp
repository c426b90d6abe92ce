// SPDX-License-Identifier: MIT
// The top level, charted aids, the string rules, and the struct
// constructors (which take their defaults from the binders).
#include "bind.h"

#include <bb/config/config.h>

#include <arpa/inet.h>

#include <algorithm>

namespace bb::cfg {

void bindChartedAid(Binder &b, ChartedAid &c)
{
	b.key("name", c.name).required().check(isNonEmpty, "a non-empty string")
		.doc("Name of the aid as charted (\"P14\", \"Galheta\"); unique.");
	b.key("lat_deg", c.lat_deg).required().range(-90, 90).unit("deg").doc("WGS-84 latitude, north positive.");
	b.key("lon_deg", c.lon_deg).required().range(-180, 180).unit("deg").doc("WGS-84 longitude, east positive.");
	b.key("type", c.type).required()
		.doc("IALA category (or `light`: a lighthouse, a light on no buoy or beacon); it chooses the symbol and "
		     "colours.");
	b.key("region", c.region).def(IalaRegion::kA)
		.doc("IALA buoyage region: A (red to port entering harbour) or B (the Americas, Japan, Korea, the "
		     "Philippines: green to port).");
	b.key("height_m", c.height_m).def(2).range(0, 200).unit("m")
		.doc("Height of the top of the aid above the waterline.");
	b.key("light", c.light).def("")
		.doc("The aid's light character as charted (IALA / INT 1 abbreviations): rhythm F, Fl, LFl, Q, VQ, "
		     "Iso, Oc with an optional group (\"Fl(2)\", \"Q(6)+LFl\"), colour W, R, G, Y or Bu, period in "
		     "seconds: \"Fl G 4s\", \"Q(6)+LFl W 15s\", \"F Y\". \"\" = unlit. The overlay draws the "
		     "light's flare with this rhythm (docs/OVERLAY.md).");
}

void bindChartSource(Binder &b, ChartSource &c)
{
	// A mapping rather than a bare string, like every list of the
	// configuration (and room for per-chart settings).
	b.key("path", c.path).required().check(isNonEmpty, "a non-empty path")
		.doc("An S-57 ENC base cell (`.000`; its updates `.001`... are read from the same folder) or an "
		     "exchange set's `CATALOG.031` (every base cell it lists). Relative to the configuration "
		     "file's folder.");
}

void bindConfig(Binder &b, Config &c)
{
	b.key("version", c.version).required().def(kConfigVersion).oneOf({kConfigVersion})
		.doc("Configuration format version; this bridgebox reads version 1.");
	b.section("sensors", c.sensors, bindSensors).doc("Inputs: NMEA ports, IMU, GPIO, camera.");
	b.section("installation", c.installation, bindInstallation)
		.doc("Calibration and mounting of the sensors on this ship.");
	b.section("fusion", c.fusion, bindFusion)
		.doc("The INS/GNSS/heading filter that estimates where the camera points (docs/FUSION.md).");
	b.section("overlays", c.overlays, bindOverlays).doc("What is drawn over the camera picture.");
	b.section("vision", c.vision, bindVision)
		.doc("Vision on the camera's frames: the sea horizon and the marks, associated with the charted aids "
		     "(docs/VISION.md).");
	b.section("outputs", c.outputs, bindOutputs).doc("Display, NMEA and Modbus outputs, recording.");
	b.list("charted_aids", c.charted_aids, bindChartedAid).maxItems(10000)
		.doc("Charted aids to navigation drawn by the overlays; may be empty.");
	b.key("route", c.route).def("")
		.doc("The planned route: an RTZ (IEC 61174) or GPX 1.1 file, relative to this configuration file's "
		     "directory unless absolute; \"\" = no route. Read and checked at startup (docs/ROUTE.md); "
		     "`bridgebox route-info FILE` shows what it holds.");
	b.list("charts", c.charts, bindChartSource).maxItems(1000)
		.doc("S-57 electronic navigational charts whose aids, dangers and shoreline bridgebox loads "
		     "(docs/CHART.md); may be empty.");
}

bool isIdentifier(const std::string &s)
{
	return !s.empty() && s.size() <= 32 && std::all_of(s.begin(), s.end(), [](char ch) {
		return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
	});
}

bool isNonEmpty(const std::string &s)
{
	return !s.empty();
}

bool isAbsolutePath(const std::string &s)
{
	return !s.empty() && s[0] == '/';
}

bool isIpAddress(const std::string &s)
{
	unsigned char buf[16];
	return inet_pton(AF_INET, s.c_str(), buf) == 1 || inet_pton(AF_INET6, s.c_str(), buf) == 1;
}

} // namespace bb::cfg

namespace bb {

using cfg::fillDefaults;

SerialPortConfig::SerialPortConfig() { fillDefaults(*this, cfg::bindSerialPort); }
UdpInputConfig::UdpInputConfig() { fillDefaults(*this, cfg::bindUdpInput); }
ImuConfig::ImuConfig() { fillDefaults(*this, cfg::bindImu); }
LedTargetConfig::LedTargetConfig() { fillDefaults(*this, cfg::bindLedTarget); }
GpioConfig::GpioConfig() { fillDefaults(*this, cfg::bindGpio); }
CameraSensorConfig::CameraSensorConfig() { fillDefaults(*this, cfg::bindCameraSensor); }
SensorsConfig::SensorsConfig() { fillDefaults(*this, cfg::bindSensors); }
CameraInstallation::CameraInstallation() { fillDefaults(*this, cfg::bindCameraInstallation); }
ImuInstallation::ImuInstallation() { fillDefaults(*this, cfg::bindImuInstallation); }
GnssAntennaInstallation::GnssAntennaInstallation() { fillDefaults(*this, cfg::bindGnssAntenna); }
SpeedLogInstallation::SpeedLogInstallation() { fillDefaults(*this, cfg::bindSpeedLog); }
ShipConfig::ShipConfig() { fillDefaults(*this, cfg::bindShip); }
InstallationConfig::InstallationConfig() { fillDefaults(*this, cfg::bindInstallation); }
OverlaysConfig::OverlaysConfig() { fillDefaults(*this, cfg::bindOverlays); }
VisionConfig::VisionConfig() { fillDefaults(*this, cfg::bindVision); }
DisplayOutput::DisplayOutput() { fillDefaults(*this, cfg::bindDisplay); }
UdpTarget::UdpTarget() { fillDefaults(*this, cfg::bindUdpTarget); }
NmeaOutput::NmeaOutput() { fillDefaults(*this, cfg::bindNmeaOutput); }
ModbusOutput::ModbusOutput() { fillDefaults(*this, cfg::bindModbus); }
RecordingOutput::RecordingOutput() { fillDefaults(*this, cfg::bindRecording); }
OutputsConfig::OutputsConfig() { fillDefaults(*this, cfg::bindOutputs); }
ChartedAid::ChartedAid() { fillDefaults(*this, cfg::bindChartedAid); }
ChartSource::ChartSource() { fillDefaults(*this, cfg::bindChartSource); }
FusionImuNoise::FusionImuNoise() { fillDefaults(*this, cfg::bindFusionImuNoise); }
FusionGnss::FusionGnss() { fillDefaults(*this, cfg::bindFusionGnss); }
DeviationEntry::DeviationEntry() { fillDefaults(*this, cfg::bindDeviationEntry); }
FusionHeading::FusionHeading() { fillDefaults(*this, cfg::bindFusionHeading); }
FusionWater::FusionWater() { fillDefaults(*this, cfg::bindFusionWater); }
FusionAttitude::FusionAttitude() { fillDefaults(*this, cfg::bindFusionAttitude); }
FusionCamera::FusionCamera() { fillDefaults(*this, cfg::bindFusionCamera); }
FusionConfig::FusionConfig() { fillDefaults(*this, cfg::bindFusion); }
Config::Config() { fillDefaults(*this, cfg::bindConfig); }

std::string resolveConfigPath(const std::string &config_file, const std::string &path)
{
	if (path.empty() || path[0] == '/')
		return path;
	const size_t slash = config_file.find_last_of('/');
	return slash == std::string::npos ? path : config_file.substr(0, slash + 1) + path;
}

} // namespace bb
