// SPDX-License-Identifier: MIT
#include <bb/live/config_sources.h>

#include <bb/config/config.h>

namespace bb::live {

bool liveCamera(const CameraSensorConfig &c)
{
	return c.backend == CameraBackend::kV4l2 || c.backend == CameraBackend::kLibcamera;
}

std::string resolveDevicePath(const std::string &device, const std::string &config_path)
{
	if (device.empty() || device[0] == '/' || config_path.empty())
		return device;
	const size_t slash = config_path.rfind('/');
	if (slash == std::string::npos)
		return device;
	return config_path.substr(0, slash + 1) + device;
}

std::vector<std::unique_ptr<LiveSource>> sourcesFromConfig(const Config &cfg, const SourceOptions &o,
							   std::ostream &log)
{
	std::vector<std::unique_ptr<LiveSource>> out;
	const SensorsConfig &s = cfg.sensors;
	for (size_t i = 0; i < s.serial.size(); i++) {
		const SerialPortConfig &c = s.serial[i];
		out.push_back(std::make_unique<LiveSource>(
			c.name, ingest::InputKind::kSerial, (uint16_t)i,
			makeSerialBackend(c, resolveDevicePath(c.device, o.config_path), (uint16_t)i), o.lifecycle));
	}
	for (size_t i = 0; i < s.udp.size(); i++)
		out.push_back(std::make_unique<LiveSource>(s.udp[i].name, ingest::InputKind::kUdp, (uint16_t)i,
							   makeUdpBackend(s.udp[i], (uint16_t)i), o.lifecycle));
	if (s.imu.enabled) {
		std::unique_ptr<Backend> b = makeImuBackend(s.imu, o.open_imu_bus);
		if (b)
			out.push_back(std::make_unique<LiveSource>("imu", ingest::InputKind::kImu, 0, std::move(b),
								   o.lifecycle));
		else
			log << o.lifecycle.log_prefix << "imu: " << enumName(s.imu.chip)
			    << " has no driver yet; not reading the IMU\n";
	}
	if (liveCamera(s.camera))
		out.push_back(std::make_unique<LiveSource>("camera", ingest::InputKind::kFrame, 0,
							   makeCameraBackend(s.camera, o.open_camera), o.lifecycle));
	return out;
}

} // namespace bb::live
