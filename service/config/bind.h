// SPDX-License-Identifier: MIT
// The key binders: every configuration key is declared here once, with its
// type, default, constraints, unit and description (internal to bb_config).
#pragma once

#include <bb/config/binder.h>

#include <bb/config/config_types.h>

namespace bb::cfg {

void bindConfig(Binder &b, Config &c);

void bindSensors(Binder &b, SensorsConfig &c);
void bindSerialPort(Binder &b, SerialPortConfig &c);
void bindUdpInput(Binder &b, UdpInputConfig &c);
void bindImu(Binder &b, ImuConfig &c);
void bindGpio(Binder &b, GpioConfig &c);
void bindLedTarget(Binder &b, LedTargetConfig &c);
void bindCameraSensor(Binder &b, CameraSensorConfig &c);

void bindInstallation(Binder &b, InstallationConfig &c);
void bindCameraInstallation(Binder &b, CameraInstallation &c);
void bindImuInstallation(Binder &b, ImuInstallation &c);
void bindGnssAntenna(Binder &b, GnssAntennaInstallation &c);
void bindSpeedLog(Binder &b, SpeedLogInstallation &c);
void bindShip(Binder &b, ShipConfig &c);

void bindOverlays(Binder &b, OverlaysConfig &c);
void bindVision(Binder &b, VisionConfig &c);

void bindFusion(Binder &b, FusionConfig &c);
void bindFusionImuNoise(Binder &b, FusionImuNoise &c);
void bindFusionGnss(Binder &b, FusionGnss &c);
void bindFusionHeading(Binder &b, FusionHeading &c);
void bindFusionWater(Binder &b, FusionWater &c);
void bindFusionAttitude(Binder &b, FusionAttitude &c);
void bindFusionCamera(Binder &b, FusionCamera &c);
void bindDeviationEntry(Binder &b, DeviationEntry &c);

void bindOutputs(Binder &b, OutputsConfig &c);
void bindDisplay(Binder &b, DisplayOutput &c);
void bindNmeaOutput(Binder &b, NmeaOutput &c);
void bindUdpTarget(Binder &b, UdpTarget &c);
void bindModbus(Binder &b, ModbusOutput &c);
void bindRecording(Binder &b, RecordingOutput &c);

void bindChartedAid(Binder &b, ChartedAid &c);
void bindChartSource(Binder &b, ChartSource &c);

// String rules for Field::check().
bool isAbsolutePath(const std::string &s);
bool isIpAddress(const std::string &s);    // IPv4 dotted quad or IPv6

// Standard line rates of a UART (termios B300 .. B921600).
#define BB_CONFIG_BAUD_RATES 300, 600, 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600

} // namespace bb::cfg
