// SPDX-License-Identifier: MIT
// Keys of `sensors`: NMEA inputs, IMU, GPIO lines, camera capture.
#include "bind.h"

namespace bb::cfg {

void bindSerialPort(Binder &b, SerialPortConfig &c)
{
	b.key("name", c.name).required().check(isIdentifier, kIdentifierDoc)
		.doc("Name of the input in logs and recording topics (/serial/<name>); unique among all inputs.");
	b.key("device", c.device).required().check(isNonEmpty, "a non-empty path")
		.doc("tty device (/dev/ttyAMA0, /dev/bb-gnss), or a regular file of recorded NMEA replayed as a source "
		     "(tests, demo).");
	b.key("baud", c.baud_bd).def(4800).range(300, 921600).oneOf({BB_CONFIG_BAUD_RATES}).unit("Bd")
		.doc("Line rate: 4800 for NMEA 0183, 38400 for AIS and other NMEA 0183-HS talkers. Ignored for a file.");
	b.key("parity", c.parity).def(Parity::kNone).doc("Parity bit.");
	b.key("data_bits", c.data_bits).def(8).oneOf({7, 8}).doc("Data bits per character.");
	b.key("stop_bits", c.stop_bits).def(1).oneOf({1, 2}).doc("Stop bits per character.");
	b.key("role", c.role).def(InputRole::kGnss)
		.doc("What the port carries: gnss (position, velocity, time), heading (gyro or satellite compass), ais "
		     "(VDM/VDO), log (speed log: VHW), mru (motion reference unit or INS: PASHR, XDR pitch/roll, PHTRO), "
		     "radar (ARPA tracked targets: TTM, TLL, OSD, RSD), ecdis (the route: WPL, RTE, RMB), mixed (a multiplexer; each sentence goes to the decoder of its type).");
	b.key("latency_ms", c.latency_ms).def(110).range(0, 2000).unit("ms")
		.doc("Measurement latency of the talker, subtracted from the receive time of each sentence "
		     "(t_meas = t_rx - latency). Measure it against PPS.");
	b.key("heading_sigma_deg", c.heading_sigma_deg).def(0).range(0, 30).unit("deg")
		.doc("1-sigma noise of the heading this port carries (gyro compass 0.1-0.5, satellite compass 0.1-0.3, "
		     "magnetic compass 1-3); 0 takes fusion.heading.sigma_deg.");
	b.key("attitude_sigma_deg", c.attitude_sigma_deg).def(0).range(0, 10).unit("deg")
		.doc("1-sigma of the roll and pitch this port carries (an MRU 0.02-0.05, an autopilot's or a "
		     "MEMS AHRS's 0.5-1), including what its latency's error adds in a seaway; 0 takes "
		     "fusion.attitude.sigma_deg. A sensor that sends its own sigma (PASHR) is never trusted more than it says.");
	b.key("roll_positive", c.roll_positive).def(RollPositive::kStarboardDown)
		.doc("Which way this port's roll is positive (PASHR, XDR ROLL, PHTRO are read by their definitions, "
		     "starboard down; set port_down for a unit that sends the other sign).");
	b.key("pitch_positive", c.pitch_positive).def(PitchPositive::kBowUp)
		.doc("Which way this port's pitch is positive.");
	b.key("heave_positive", c.heave_positive).def(HeavePositive::kUp).doc("Which way this port's heave is positive.");
	b.key("max_sentence_length", c.max_sentence_length).def(82).range(82, 1024).unit("characters")
		.doc("Longest accepted sentence, from $ or ! to LF. NMEA 0183 allows 82; raise it for receivers "
		     "that send longer (proprietary) sentences.");
	b.key("require_checksum", c.require_checksum).def(true)
		.doc("Drop sentences without a *hh checksum. Turn off only for talkers that never send one.");
}

void bindUdpInput(Binder &b, UdpInputConfig &c)
{
	b.key("name", c.name).required().check(isIdentifier, kIdentifierDoc)
		.doc("Name of the input in logs and recording topics; unique among all inputs.");
	b.key("bind_address", c.bind_address).def("0.0.0.0").check(isIpAddress, "an IPv4 or IPv6 address")
		.doc("Local address to receive on; 0.0.0.0 for every interface.");
	b.key("port", c.port).def(10110).range(1, 65535).doc("UDP port; 10110 is the IANA port for NMEA 0183.");
	b.key("role", c.role).def(InputRole::kMixed).doc("What the datagrams carry (as for sensors.serial[].role).");
	b.key("latency_ms", c.latency_ms).def(0).range(0, 2000).unit("ms")
		.doc("Measurement latency subtracted from the receive time of each sentence.");
}

void bindImu(Binder &b, ImuConfig &c)
{
	b.key("enabled", c.enabled).def(false).doc("Read the IMU. Without it attitude comes from GNSS and heading only.");
	b.key("chip", c.chip).def(ImuChip::kIcm42688p).doc("IMU model: TDK ICM-42688-P or ST LSM6DSOX.");
	b.key("i2c_bus", c.i2c_bus).def(1).range(0, 31).doc("I2C bus: /dev/i2c-<i2c_bus>.");
	b.key("address", c.address).def(0x68).range(0x08, 0x77).hex()
		.doc("7-bit I2C address: 0x68 or 0x69 for the icm42688p (AD0 pin), 0x6a or 0x6b for the lsm6dsox (SA0).");
	b.key("odr_hz", c.odr_hz).def(200).range(1, 8000).unit("Hz")
		.doc("Output data rate, one of the chip's rates: icm42688p 100, 200, 500, 1000; "
		     "lsm6dsox 104, 208, 416, 833, 1666.");
	b.key("accel_range_g", c.accel_range_g).def(4).oneOf({2, 4, 8, 16}).unit("g")
		.doc("Accelerometer full scale (plus or minus).");
	b.key("gyro_range_dps", c.gyro_range_dps).def(500).oneOf({125, 250, 500, 1000, 2000}).unit("deg/s")
		.doc("Gyroscope full scale (plus or minus).");
	b.key("drdy_gpio_line", c.drdy_gpio_line).def(-1).range(-1, 1023)
		.doc("Line on sensors.gpio.chip wired to the data-ready interrupt; -1: poll the FIFO instead.");
	b.key("failed_after_ms", c.failed_after_ms).def(2000).range(100, 60000).unit("ms")
		.doc("After bus errors (NACK, EIO) for this long without a good read, the IMU is reported FAILED and "
		     "fusion runs without it; the driver keeps re-initialising it in the background.");
}

void bindLedTarget(Binder &b, LedTargetConfig &c)
{
	b.key("blue_line", c.blue_line).def(-1).range(-1, 1023).doc("Line of the blue LED; -1: not fitted.");
	b.key("red_line", c.red_line).def(-1).range(-1, 1023).doc("Line of the red LED; -1: not fitted.");
	b.key("green_line", c.green_line).def(-1).range(-1, 1023).doc("Line of the green LED; -1: not fitted.");
}

void bindGpio(Binder &b, GpioConfig &c)
{
	b.key("chip", c.chip).def("gpiochip0").check(isNonEmpty, "a non-empty name")
		.doc("GPIO character device (under /dev) that holds every line in this file.");
	b.key("pps_line", c.pps_line).def(-1).range(-1, 1023)
		.doc("Line with the GNSS pulse per second (rising edge at the UTC second); -1: no PPS.");
	b.key("status_led_line", c.status_led_line).def(-1).range(-1, 1023)
		.doc("Line driving the status LED; -1: none.");
	b.section("led_target", c.led_target, bindLedTarget)
		.doc("Three-colour LED target in the camera's view, flashed to check camera timing and alignment.");
	b.key("camera_trigger_line", c.camera_trigger_line).def(-1).range(-1, 1023)
		.doc("Line that triggers each camera exposure (cameras with a trigger input); -1: free-running.");
}

void bindCameraSensor(Binder &b, CameraSensorConfig &c)
{
	b.key("backend", c.backend).def(CameraBackend::kNone)
		.doc("Frame source: v4l2 (/dev/videoN), libcamera (Raspberry Pi CSI cameras), replay (frames of a "
		     "recording), none (no camera; overlays on a blank background).");
	b.key("device", c.device).def("/dev/video0")
		.doc("V4L2 device node (v4l2), camera id (libcamera; \"\" = the first camera), or the directory of "
		     "the frames (replay).");
	b.key("width_px", c.width_px).def(1920).range(16, 8192).unit("px").doc("Capture width.");
	b.key("height_px", c.height_px).def(1080).range(16, 8192).unit("px").doc("Capture height.");
	b.key("fps", c.fps_hz).def(30).range(1, 240).unit("Hz").doc("Capture frame rate.");
	b.key("pixel_format", c.pixel_format).def(PixelFormat::kYuyv).doc("Capture pixel format.");
	b.key("record_format", c.record_format).def(FrameRecording::kJpeg)
		.doc("What recordings keep of each frame: jpeg (MJPEG stored as captured, YUV compressed at "
		     "record_jpeg_quality), raw (the captured pixels: about 4 MB a 1920x1080 YUYV frame), off.");
	b.key("record_jpeg_quality", c.record_jpeg_quality).def(85).range(1, 100)
		.doc("JPEG quality of the frames written to recordings (1 smallest, 100 best).");
}

void bindSensors(Binder &b, SensorsConfig &c)
{
	b.list("serial", c.serial, bindSerialPort).maxItems(16)
		.doc("NMEA 0183 inputs on serial ports or files; may be empty.");
	b.list("udp", c.udp, bindUdpInput).maxItems(16).doc("NMEA 0183 inputs received over UDP; may be empty.");
	b.section("imu", c.imu, bindImu).doc("Inertial measurement unit on I2C.");
	b.section("gpio", c.gpio, bindGpio).doc("GPIO lines: PPS, LEDs, camera trigger.");
	b.section("camera", c.camera, bindCameraSensor).doc("Camera capture.");
}

} // namespace bb::cfg
