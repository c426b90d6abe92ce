// SPDX-License-Identifier: MIT
// The live sources a configuration names, in one order for `run` and
// `record`: serial ports, UDP inputs, the IMU, the camera.
#pragma once

#include <bb/config/config_types.h>
#include <bb/live/backends.h>
#include <bb/live/live_source.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace bb::live {

struct SourceOptions {
	std::string config_path; // file-source paths are relative to its folder
	LifecycleOptions lifecycle;
	OpenImuBus open_imu_bus;
	OpenCamera open_camera;
};

// An IMU chip without a driver is left out (and said so in `log`); a camera
// backend of none or replay is not a live source.
std::vector<std::unique_ptr<LiveSource>> sourcesFromConfig(const Config &cfg, const SourceOptions &o,
							   std::ostream &log);

// True when the camera backend is a live device (V4L2 or libcamera).
bool liveCamera(const CameraSensorConfig &c);

// A file source's path relative to the configuration file's folder; absolute
// paths and /dev paths are kept as they are.
std::string resolveDevicePath(const std::string &device, const std::string &config_path);

} // namespace bb::live
