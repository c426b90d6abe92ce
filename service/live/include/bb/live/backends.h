// SPDX-License-Identifier: MIT
// The back ends of live sources, one file each: a tty or a regular file
// through drivers/serial (serial_backend.cpp), a UDP socket
// (udp_backend.cpp), the IMU over I2C (imu_backend.cpp), the camera through
// service/capture (camera_backend.cpp), and a null source (null_backend.cpp)
// that opens and never reads.
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/config/config_types.h>
#include <bb/i2c_bus.h>
#include <bb/live/source.h>

#include <functional>
#include <memory>
#include <string>

namespace bb::live {

// How the IMU's bus and the camera are opened; tests put models here.
using OpenImuBus = std::function<int(const std::string &path, bb_i2c_bus *bus)>;
using OpenCamera = std::function<std::unique_ptr<capture::FrameSource>(const CameraSensorConfig &, std::string *why)>;

// A tty (polled) or a regular file, paced at the line's baud rate as a UART
// would deliver it. `path` is the resolved device path.
std::unique_ptr<Backend> makeSerialBackend(const SerialPortConfig &c, const std::string &path, uint16_t port);
std::unique_ptr<Backend> makeUdpBackend(const UdpInputConfig &c, uint16_t port);
// nullptr when the chip has no driver.
std::unique_ptr<Backend> makeImuBackend(const ImuConfig &c, OpenImuBus open_bus = {});
std::unique_ptr<Backend> makeCameraBackend(const CameraSensorConfig &c, OpenCamera open_camera = {});
std::unique_ptr<Backend> makeNullBackend(const std::string &what);

} // namespace bb::live
