// SPDX-License-Identifier: MIT
// bridgebox probe [--config FILE]: what hardware the box can see. For the
// installer at the bring-up, and for "why is there no picture" later. Missing
// hardware is reported, never an error: probe exits 0 unless the
// configuration itself does not load (exit 2).
#include "cli.h"
#include "load_config.h"

#include <bb/camera.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/gpio.h>
#include <bb/imu.h>
#include <bb/v4l2_capture.h>
#ifdef BB_HAVE_LIBCAMERA
#include <bb/libcamera_capture.h>
#endif

#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <getopt.h>
#include <iostream>
#include <string>
#include <vector>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox probe [--config FILE]\n\n"
	"List the I2C buses and the IMU on them, the GPIO chips, and every V4L2 and\n"
	"libcamera camera with its formats, sizes and frame rates. With --config,\n"
	"also check the configured IMU address, GPIO lines and camera format against\n"
	"what is there. Missing hardware is reported; the exit status is 0 unless the\n"
	"configuration is broken (2).\n";

std::vector<int> i2cBuses()
{
	std::vector<int> buses;
	if (DIR *d = opendir("/dev")) {
		while (const dirent *e = readdir(d)) {
			int n;
			char tail;
			if (std::sscanf(e->d_name, "i2c-%d%c", &n, &tail) == 1)
				buses.push_back(n);
		}
		closedir(d);
	}
	std::sort(buses.begin(), buses.end());
	return buses;
}

std::string fourccText(uint32_t f)
{
	char s[5] = {(char)(f & 0xff), (char)(f >> 8 & 0xff), (char)(f >> 16 & 0xff), (char)(f >> 24 & 0xff), 0};
	return s;
}

int probeImu(const Config *cfg)
{
	std::printf("IMU (I2C)\n");
	const std::vector<int> buses = i2cBuses();
	if (buses.empty())
		std::printf("  no /dev/i2c-* bus (on a Raspberry Pi: dtparam=i2c_arm=on in config.txt)\n");
	std::vector<int> addrs = {0x68, 0x69, 0x6a, 0x6b};
	if (cfg && cfg->sensors.imu.enabled)
		addrs = {cfg->sensors.imu.address};
	bool found = false;
	for (int bus : buses) {
		const std::string path = "/dev/i2c-" + std::to_string(bus);
		for (int a : addrs) {
			bb_imu_probe_result r{};
			const int ret = bb_imu_probe(path.c_str(), (uint8_t)a, &r);
			if (ret == 0)
				found = true;
			if (ret == 0 || (cfg && cfg->sensors.imu.enabled) || r.who_am_i >= 0)
				std::printf("  %s 0x%02x: %s\n", path.c_str(), a, r.msg[0] ? r.msg : bb_strerror(ret));
		}
	}
	if (cfg && cfg->sensors.imu.enabled) {
		const bool bus_ok = std::find(buses.begin(), buses.end(), cfg->sensors.imu.i2c_bus) != buses.end();
		std::printf("  configured: %s on /dev/i2c-%d at 0x%02x: %s\n", enumName(cfg->sensors.imu.chip),
			    cfg->sensors.imu.i2c_bus, cfg->sensors.imu.address,
			    !bus_ok ? "the bus does not exist" : found ? "found" : "not found");
	} else if (!found && !buses.empty()) {
		std::printf("  no known IMU at 0x68, 0x69, 0x6a or 0x6b\n");
	}
	return 0;
}

void probeGpio(const Config *cfg)
{
	std::printf("GPIO\n");
	bb_gpio_chip_info chips[16];
	const int n = bb_gpio_list_chips(chips, 16);
	if (n <= 0)
		std::printf("  no /dev/gpiochip*%s\n", n < 0 ? (std::string(": ") + bb_strerror(n)).c_str() : "");
	for (int i = 0; i < std::min(n, 16); i++)
		std::printf("  %s [%s]: %u lines\n", chips[i].name, chips[i].label, chips[i].num_lines);
	if (!cfg)
		return;
	const GpioConfig &g = cfg->sensors.gpio;
	const std::pair<const char *, int> lines[] = {
		{"pps_line", g.pps_line},
		{"status_led_line", g.status_led_line},
		{"led_target.blue_line", g.led_target.blue_line},
		{"led_target.red_line", g.led_target.red_line},
		{"led_target.green_line", g.led_target.green_line},
		{"camera_trigger_line", g.camera_trigger_line},
		{"imu.drdy_gpio_line", cfg->sensors.imu.enabled ? cfg->sensors.imu.drdy_gpio_line : -1},
	};
	const bb_gpio_chip_info *chip = nullptr;
	for (int i = 0; i < std::min(n, 16); i++)
		if (g.chip == chips[i].name || g.chip == chips[i].label || g.chip == std::string("/dev/") + chips[i].name)
			chip = &chips[i];
	for (const auto &[key, line] : lines) {
		if (line < 0)
			continue;
		if (!chip)
			std::printf("  configured %s %d: chip %s not present\n", key, line, g.chip.c_str());
		else if ((unsigned)line >= chip->num_lines)
			std::printf("  configured %s %d: %s has only %u lines\n", key, line, chip->name, chip->num_lines);
		else
			std::printf("  configured %s %d on %s\n", key, line, chip->name);
	}
}

void printDevice(const bb_v4l2_device_info &d)
{
	std::printf("  %s: %s (%s, %s)\n", d.path, d.card, d.driver, d.bus_info);
	for (uint32_t f = 0; f < d.n_formats; f++) {
		const bb_v4l2_format_info &fi = d.formats[f];
		std::printf("    %s %s:", fourccText(fi.fourcc).c_str(), fi.description);
		for (uint32_t s = 0; s < fi.n_sizes; s++) {
			const bb_v4l2_frame_size &sz = fi.sizes[s];
			std::printf(" %ux%u", sz.width_px, sz.height_px);
			if (sz.n_intervals && sz.intervals[0].num) {
				std::printf("@");
				for (uint32_t k = 0; k < sz.n_intervals; k++)
					std::printf("%s%.3g", k ? "/" : "", (double)sz.intervals[k].den / sz.intervals[k].num);
			}
		}
		std::printf("\n");
	}
	if (d.truncated)
		std::printf("    (more than fits in this list)\n");
}

void probeCameras(const Config *cfg)
{
	std::printf("Cameras (V4L2)\n");
	std::vector<bb_v4l2_device_info> devs(8);
	const int n = bb_v4l2_list_devices(devs.data(), devs.size(), nullptr, nullptr);
	if (n <= 0)
		std::printf("  no capture device under /dev/video*%s\n", n < 0 ? (std::string(": ") + bb_strerror(n)).c_str() : "");
	for (int i = 0; i < std::min<int>(n, (int)devs.size()); i++)
		printDevice(devs[i]);
	std::printf("Cameras (libcamera)\n");
#ifdef BB_HAVE_LIBCAMERA
	bb_libcamera_info cams[8];
	const int m = bb_libcamera_list(cams, 8);
	if (m < 0)
		std::printf("  the camera manager does not start: %s\n", bb_strerror(m));
	else if (m == 0)
		std::printf("  no camera\n");
	for (int i = 0; i < std::min(m, 8); i++)
		std::printf("  %s%s%s\n", cams[i].id, cams[i].model[0] ? ": " : "", cams[i].model);
#else
	std::printf("  not built with libcamera\n");
#endif
	if (!cfg || cfg->sensors.camera.backend != CameraBackend::kV4l2)
		return;
	const CameraSensorConfig &c = cfg->sensors.camera;
	const uint32_t want = c.pixel_format == PixelFormat::kYuyv ? BB_CAMERA_FOURCC_YUYV
			      : c.pixel_format == PixelFormat::kNv12 ? BB_CAMERA_FOURCC_NV12
								    : BB_CAMERA_FOURCC_MJPG;
	bb_v4l2_device_info d{};
	const int ret = bb_v4l2_enumerate(c.device.c_str(), &d, nullptr);
	if (ret < 0) {
		std::printf("  configured %s: %s\n", c.device.c_str(), bb_strerror(ret));
		return;
	}
	for (uint32_t f = 0; f < d.n_formats; f++) {
		if (d.formats[f].fourcc != want)
			continue;
		for (uint32_t s = 0; s < d.formats[f].n_sizes; s++)
			if (d.formats[f].sizes[s].width_px == (uint32_t)c.width_px &&
			    d.formats[f].sizes[s].height_px == (uint32_t)c.height_px) {
				std::printf("  configured %s %s %dx%d: offered\n", c.device.c_str(),
					    enumName(c.pixel_format), c.width_px, c.height_px);
				return;
			}
	}
	std::printf("  configured %s %s %dx%d: NOT offered by this camera\n", c.device.c_str(), enumName(c.pixel_format),
		    c.width_px, c.height_px);
}

} // namespace

int cmdProbe(int argc, char **argv)
{
	static const option opts[] = {
		{"config", required_argument, nullptr, 'c'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	std::string config_path;
	bool have_config = false;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "h", opts, nullptr)) != -1) {
		if (c == 'c') {
			config_path = optarg;
			have_config = true;
		} else {
			return usage(kUsage, c == 'h');
		}
	}
	if (optind != argc)
		return usage(kUsage, false);
	Config cfg;
	if (have_config && !loadConfigOrReport(config_path, &cfg, std::cerr))
		return kExitBadInput;
	const Config *pc = have_config ? &cfg : nullptr;
	probeImu(pc);
	probeGpio(pc);
	probeCameras(pc);
	return kExitOk;
}

} // namespace bb::app
