// SPDX-License-Identifier: MIT
#include "cross_checks.h"

#include "scalar.h"

#include <bb/core/light_character.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>

namespace bb::cfg {

namespace {

class Reporter {
public:
	Reporter(const PositionMap &positions, const std::string &file, std::vector<ConfigError> &errors)
		: positions_(positions), file_(file), errors_(errors)
	{
	}

	// At @path's own position; else at the first of @also written in the
	// file; else at @path's closest enclosing mapping.
	void add(const std::string &path, std::string reason, std::initializer_list<const char *> also = {})
	{
		Pos p = lookup(path);
		if (!positions_.count(path))
			for (const char *a : also)
				if (positions_.count(a)) {
					p = positions_.at(a);
					break;
				}
		errors_.push_back(ConfigError{file_, p.line, p.column, path, std::move(reason)});
	}

private:
	// The key's own position, else that of the closest enclosing mapping.
	Pos lookup(std::string path) const
	{
		for (;;) {
			const auto it = positions_.find(path);
			if (it != positions_.end())
				return it->second;
			if (path.empty())
				return {};
			const std::size_t cut = path.find_last_of(".[");
			path = cut == std::string::npos ? std::string() : path.substr(0, cut);
		}
	}

	const PositionMap &positions_;
	const std::string &file_;
	std::vector<ConfigError> &errors_;
};

std::string at(const char *list, std::size_t i)
{
	return std::string(list) + "[" + std::to_string(i) + "]";
}

std::string num(double v)
{
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.4g", v);
	return buf;
}

void checkInputs(const SensorsConfig &s, Reporter &r)
{
	std::map<std::string, std::string> names, devices;
	for (std::size_t i = 0; i < s.serial.size(); ++i) {
		const std::string path = at("sensors.serial", i);
		const auto n = names.emplace(s.serial[i].name, path);
		if (!n.second)
			r.add(path + ".name", "duplicate input name '" + s.serial[i].name + "' (also " + n.first->second + ")");
		const auto d = devices.emplace(s.serial[i].device, path);
		if (!d.second)
			r.add(path + ".device", "device '" + s.serial[i].device + "' is already used by " + d.first->second);
	}
	for (std::size_t i = 0; i < s.udp.size(); ++i) {
		const std::string path = at("sensors.udp", i);
		const auto n = names.emplace(s.udp[i].name, path);
		if (!n.second)
			r.add(path + ".name", "duplicate input name '" + s.udp[i].name + "' (also " + n.first->second + ")");
		// A wildcard bind conflicts with every address on the same port.
		for (std::size_t j = 0; j < i; ++j) {
			const auto &a = s.udp[j], &b = s.udp[i];
			const auto wild = [](const std::string &x) { return x == "0.0.0.0" || x == "::"; };
			if (a.port == b.port && (a.bind_address == b.bind_address || wild(a.bind_address) || wild(b.bind_address))) {
				r.add(path + ".port", "port " + std::to_string(b.port) + " on " + b.bind_address +
							      " is already used by " + at("sensors.udp", j));
				break;
			}
		}
	}
}

void checkRotation(const Matrix3Rows &R, const std::string &path, Reporter &r)
{
	double dev = 0.0;
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) {
			double dot = 0.0;
			for (int k = 0; k < 3; ++k)
				dot += R[3 * k + i] * R[3 * k + j];
			dev = std::max(dev, std::fabs(dot - (i == j ? 1.0 : 0.0)));
		}
	const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
			   R[2] * (R[3] * R[7] - R[4] * R[6]);
	if (dev > kRotationTolerance)
		r.add(path, "not a rotation matrix: max |(R^T R - I)_ij| = " + num(dev) + " exceeds " +
				    num(kRotationTolerance));
	else if (det < 0)
		r.add(path, "not a rotation matrix: determinant " + num(det) + " (a reflection; one axis has the wrong sign)");
}

void checkCamera(const Config &c, Reporter &r)
{
	const CameraInstallation &cam = c.installation.camera;
	const double fx = cam.intrinsics_px[0], fy = cam.intrinsics_px[1];
	const double cx = cam.intrinsics_px[2], cy = cam.intrinsics_px[3];
	const int w = cam.image_size_px[0], h = cam.image_size_px[1];
	const std::string k = "installation.camera.intrinsics_px";
	if (fx <= 0 || fy <= 0)
		r.add(k, "focal lengths must be > 0 (fx = " + formatDouble(fx) + ", fy = " + formatDouble(fy) + ")");
	if (cx < 0 || cx > w || cy < 0 || cy > h)
		r.add(k, "principal point (" + formatDouble(cx) + ", " + formatDouble(cy) + ") px lies outside the " +
				 std::to_string(w) +
				 "x" + std::to_string(h) + " px image");
	const CameraSensorConfig &cap = c.sensors.camera;
	const bool live = cap.backend == CameraBackend::kV4l2 || cap.backend == CameraBackend::kLibcamera;
	if (live && (cap.width_px != w || cap.height_px != h))
		r.add("installation.camera.image_size_px",
		      "calibrated for " + std::to_string(w) + "x" + std::to_string(h) + " px but sensors.camera captures " +
			      std::to_string(cap.width_px) + "x" + std::to_string(cap.height_px) + " px",
		      {cap.width_px != w ? "sensors.camera.width_px" : "sensors.camera.height_px", "sensors.camera.backend"});
	checkRotation(cam.R_s_c, "installation.camera.R_s_c", r);
	checkRotation(c.installation.imu.R_s_imu, "installation.imu.R_s_imu", r);
}

void checkImu(const ImuConfig &imu, Reporter &r)
{
	if (!imu.enabled)
		return;
	struct ChipRule {
		ImuChip chip;
		std::vector<int64_t> rates_hz;
		std::vector<int64_t> addresses;
	};
	static const ChipRule kRules[] = {
		{ImuChip::kIcm42688p, {100, 200, 500, 1000}, {0x68, 0x69}},
		{ImuChip::kLsm6dsox, {104, 208, 416, 833, 1666}, {0x6a, 0x6b}},
	};
	for (const auto &rule : kRules) {
		if (rule.chip != imu.chip)
			continue;
		std::vector<std::string> rates, addrs;
		for (int64_t v : rule.rates_hz)
			rates.push_back(std::to_string(v));
		for (int64_t v : rule.addresses)
			addrs.push_back(formatInt(v, true));
		if (std::find(rule.rates_hz.begin(), rule.rates_hz.end(), imu.odr_hz) == rule.rates_hz.end())
			r.add("sensors.imu.odr_hz", std::to_string(imu.odr_hz) + " Hz is not a rate of the " +
							    enumName(imu.chip) + " (" + join(rates) + ")");
		if (std::find(rule.addresses.begin(), rule.addresses.end(), imu.address) == rule.addresses.end())
			r.add("sensors.imu.address", formatInt(imu.address, true) + " is not an address of the " +
							     enumName(imu.chip) + " (" + join(addrs) + ")");
	}
}

void checkGpio(const SensorsConfig &s, Reporter &r)
{
	const GpioConfig &g = s.gpio;
	const std::pair<const char *, int> lines[] = {
		{"sensors.gpio.pps_line", g.pps_line},
		{"sensors.gpio.status_led_line", g.status_led_line},
		{"sensors.gpio.led_target.blue_line", g.led_target.blue_line},
		{"sensors.gpio.led_target.red_line", g.led_target.red_line},
		{"sensors.gpio.led_target.green_line", g.led_target.green_line},
		{"sensors.gpio.camera_trigger_line", g.camera_trigger_line},
		{"sensors.imu.drdy_gpio_line", s.imu.enabled ? s.imu.drdy_gpio_line : -1},
	};
	std::map<int, const char *> used;
	for (const auto &l : lines) {
		if (l.second < 0)
			continue;
		const auto it = used.emplace(l.second, l.first);
		if (!it.second)
			r.add(l.first, "GPIO line " + std::to_string(l.second) + " is already used by " + it.first->second);
	}
}

void checkOutputs(const Config &c, Reporter &r)
{
	const NmeaOutput &n = c.outputs.nmea;
	if (n.enabled && n.device.empty() && !n.udp)
		r.add("outputs.nmea.enabled", "enabled, but neither outputs.nmea.device nor outputs.nmea.udp is set");
	for (std::size_t i = 0; i < c.sensors.serial.size(); ++i) {
		const SerialPortConfig &p = c.sensors.serial[i];
		if (n.enabled && !n.device.empty() && p.device == n.device && p.baud_bd != n.baud_bd)
			r.add("outputs.nmea.baud", std::to_string(n.baud_bd) + " Bd differs from " + at("sensors.serial", i) +
							   " on the same device (" + std::to_string(p.baud_bd) + " Bd)");
	}
}

} // namespace

void checkCrossFields(const Config &c, const PositionMap &positions, const std::string &file,
		      std::vector<ConfigError> &errors)
{
	Reporter r(positions, file, errors);
	checkInputs(c.sensors, r);
	checkImu(c.sensors.imu, r);
	checkGpio(c.sensors, r);
	checkCamera(c, r);
	const ShipConfig &ship = c.installation.ship;
	if (ship.beam_m >= ship.length_m)
		r.add("installation.ship.beam_m",
		      "beam " + formatDouble(ship.beam_m) + " m is not smaller than the length " +
			      formatDouble(ship.length_m) + " m");
	checkOutputs(c, r);
	std::map<std::string, std::string> aids;
	for (std::size_t i = 0; i < c.charted_aids.size(); ++i) {
		const auto it = aids.emplace(c.charted_aids[i].name, at("charted_aids", i));
		if (!it.second)
			r.add(at("charted_aids", i) + ".name",
			      "duplicate aid name '" + c.charted_aids[i].name + "' (also " + it.first->second + ")");
		// The light parser's reason ("'Fl R' needs a period like 6s"),
		// which a string check of the binder could not give.
		const std::string &light = c.charted_aids[i].light;
		core::LightSignal signal;
		std::string why;
		if (!light.empty() && core::parseLightCharacter(light, &signal, &why) < 0)
			r.add(at("charted_aids", i) + ".light", "light character '" + light.substr(0, 40) + "': " + why);
	}
}

} // namespace bb::cfg
