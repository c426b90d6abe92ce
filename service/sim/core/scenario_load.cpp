// SPDX-License-Identifier: MIT
// Scenario loading: the binder checks each key; the rules across keys are
// here (places given one way, distances from the origin, camera geometry,
// rotations, unique names and MMSIs, light characters, target kinds and
// speeds, radar tracks).
#include "scenario_bind.h"

#include <bb/config/yaml_document.h>
#include <bb/core/geodesy.h>
#include <bb/core/light_character.h>

#include <Eigen/Dense>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>

namespace bb::sim {

namespace {

constexpr int kScenarioVersion = 1;
constexpr double kMaxDistance_m = 200000;

class Checker {
public:
	Checker(Scenario &s, const cfg::PositionMap &pos, const std::string &file, std::vector<ConfigError> &errors)
		: s_(s), pos_(pos), file_(file), errors_(errors), world_(Geodetic{s.origin[0], s.origin[1], s.origin[2]})
	{
	}

	void run()
	{
		if (std::abs(s_.origin[0]) > 89.0)
			error("origin", "latitude " + num(s_.origin[0]) + " deg is outside -89..89");
		if (s_.own_ship.route_file.empty())
			route("own_ship.route", s_.own_ship.route);
		else if (!s_.own_ship.route.empty())
			error("own_ship.route", "give either route or route_file, not both");
		for (const char *k : {"own_ship.route_file", "own_ship.route_from_id", "chart.path", "chart.ais"})
			if (given(k))
				s_.key_pos[k] = {pos_.at(k).line, pos_.at(k).column};
		for (size_t i = 0; i < s_.cameras.size(); i++)
			camera("cameras[" + std::to_string(i) + "]", s_.cameras[i]);
		rotation("imu.R_s_imu", s_.imu.R_s_imu);
		ports();
		std::set<int64_t> mmsis;
		std::set<std::string> names, target_names;
		for (size_t i = 0; i < s_.targets.size(); i++) {
			const std::string p = "targets[" + std::to_string(i) + "]";
			const Target &t = s_.targets[i];
			route(p + ".route", s_.targets[i].route);
			const bool aircraft = t.kind == TargetKind::kSarAircraft;
			if (aircraft && !t.ais)
				error(p + ".ais", "a SAR aircraft is simulated only as its AIS reports");
			if (t.ais && t.mmsi < 100000000)
				error(p + ".mmsi", "a target with AIS needs an MMSI of 9 digits");
			if (!t.ais && t.mmsi != 0)
				error(p + ".mmsi", "a target without AIS has no MMSI (leave it 0)");
			if (t.ais && !mmsis.insert(t.mmsi).second)
				error(p + ".mmsi", "MMSI " + std::to_string(t.mmsi) + " is used twice");
			if (!target_names.insert(t.name).second)
				error(p + ".name", "target name '" + t.name + "' is used twice");
			for (size_t k = 0; k < t.route.size(); k++)
				if (t.route[k].speed_kn > (aircraft ? 600 : 40)) {
					error(p + ".route[" + std::to_string(k) + "].speed_kn",
					      aircraft ? "faster than 600 kn" : "faster than 40 kn: a ship, not an aircraft");
					break; // once per route
				}
		}
		for (size_t i = 0; i < s_.radar.tracks.size(); i++) {
			const std::string &n = s_.radar.tracks[i].target;
			const std::string p = "radar.tracks[" + std::to_string(i) + "].target";
			bool found = false;
			for (const Target &t : s_.targets)
				if (t.name == n) {
					found = true;
					if (t.kind != TargetKind::kShip)
						error(p, "'" + n + "' is an aircraft: the radar tracks ships");
				}
			if (!found)
				error(p, "no target is named '" + n + "'");
		}
		for (size_t i = 0; i < s_.aids.size(); i++) {
			AidSpec &a = s_.aids[i];
			const std::string p = "aids[" + std::to_string(i) + "]";
			place(p, a.at);
			if (a.mmsi != 0 && !mmsis.insert(a.mmsi).second)
				error(p + ".mmsi", "MMSI " + std::to_string(a.mmsi) + " is used twice");
			if (!names.insert(a.name).second)
				error(p + ".name", "aid name '" + a.name + "' is used twice");
			if (a.virtual_aid && a.mmsi == 0)
				error(p + ".virtual", "a virtual aid exists only on AIS: give it an mmsi");
			if (!a.light_character.empty()) {
				core::LightSignal lc;
				std::string why;
				if (core::parseLightCharacter(a.light_character, &lc, &why) < 0)
					error(p + ".light", why);
			}
		}
		for (size_t i = 0; i < s_.chart.ais.size(); i++) {
			const std::string p = "chart.ais[" + std::to_string(i) + "].mmsi";
			if (!mmsis.insert(s_.chart.ais[i].mmsi).second)
				error(p, "MMSI " + std::to_string(s_.chart.ais[i].mmsi) + " is used twice");
		}
		for (size_t i = 0; i < s_.shores.size(); i++) {
			const std::string p = "shores[" + std::to_string(i) + "]";
			if (s_.shores[i].points.size() < 2)
				error(p + ".points", "a shoreline needs at least two points");
			for (size_t k = 0; k < s_.shores[i].points.size(); k++)
				place(p + ".points[" + std::to_string(k) + "]", s_.shores[i].points[k].at);
		}
		if (s_.cameras.size() > 0 && s_.duration_s * s_.cameras[0].fps_hz > 1e6)
			error("duration_s", "more than a million frames: shorten the scenario or lower fps_hz");
	}

private:
	static std::string num(double v)
	{
		char b[32];
		std::snprintf(b, sizeof b, "%g", v);
		return b;
	}

	void error(const std::string &path, const std::string &reason)
	{
		// Point at the key, or at the nearest enclosing mapping that was in the file.
		std::string p = path;
		while (!p.empty() && !pos_.count(p)) {
			const size_t cut = p.find_last_of(".[");
			p = cut == std::string::npos ? "" : p.substr(0, cut);
		}
		const cfg::Pos at = p.empty() ? cfg::Pos{} : pos_.at(p);
		errors_.push_back(ConfigError{file_, at.line, at.column, path, reason});
	}

	bool given(const std::string &path) const { return pos_.count(path) != 0; }

	void place(const std::string &p, Place &pl)
	{
		pl.world = given(p + ".east_m") || given(p + ".north_m");
		pl.geodetic = given(p + ".lat_deg") || given(p + ".lon_deg");
		if (pl.world == pl.geodetic) {
			error(p, pl.world ? "give either east_m/north_m or lat_deg/lon_deg, not both"
					  : "no position: give east_m/north_m or lat_deg/lon_deg");
			return;
		}
		if (pl.geodetic) {
			if (!given(p + ".lat_deg") || !given(p + ".lon_deg")) {
				error(p, "give both lat_deg and lon_deg");
				return;
			}
			const Eigen::Vector3d w = world_.worldFromGeodetic(Geodetic{pl.lat_deg, pl.lon_deg, 0});
			if (w.head<2>().norm() > kMaxDistance_m)
				error(p, "is " + num(std::round(w.head<2>().norm() / 1000)) +
						 " km from the world origin; the simulator works within " +
						 num(kMaxDistance_m / 1000) + " km");
		}
	}

	void route(const std::string &p, std::vector<Waypoint> &r)
	{
		if (r.size() < 2) {
			error(p, "a route needs at least two waypoints");
			return;
		}
		for (size_t i = 0; i < r.size(); i++)
			place(p + "[" + std::to_string(i) + "]", r[i].at);
		if (r[0].speed_kn <= 0)
			error(p + "[0].speed_kn", "the first leg needs a speed above 0");
	}

	void rotation(const std::string &p, const std::array<double, 9> &m)
	{
		const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
		if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
		    std::abs(R.determinant() - 1.0) > 1e-3)
			error(p, "is not a rotation (orthonormal with determinant +1)");
	}

	void camera(const std::string &p, const CameraSpec &c)
	{
		if (c.intrinsics_px[0] <= 0 || c.intrinsics_px[1] <= 0)
			error(p + ".intrinsics_px", "focal lengths must be positive");
		if (c.intrinsics_px[2] < 0 || c.intrinsics_px[2] > c.image_size_px[0] || c.intrinsics_px[3] < 0 ||
		    c.intrinsics_px[3] > c.image_size_px[1])
			error(p + ".intrinsics_px", "the principal point lies outside the image");
		rotation(p + ".R_s_c", c.R_s_c);
		for (size_t i = 0; i < s_.cameras.size(); i++)
			if (&s_.cameras[i] != &c && s_.cameras[i].name == c.name && &s_.cameras[i] < &c)
				error(p + ".name", "camera name '" + c.name + "' is used twice");
	}

	void ports()
	{
		// Two simulated talkers may share a line (a multiplexer) only at one rate.
		std::map<std::string, std::pair<int, std::string>> rate;
		auto use = [&](bool on, const std::string &port, int baud, const std::string &who) {
			if (!on)
				return;
			auto [it, fresh] = rate.emplace(port, std::make_pair(baud, who));
			if (!fresh && it->second.first != baud)
				error(who + ".baud", "port '" + port + "' is also used by " + it->second.second + " at " +
							     std::to_string(it->second.first) + " Bd");
		};
		use(s_.gnss.enabled, s_.gnss.port, s_.gnss.baud_bd, "gnss");
		use(s_.heading.enabled, s_.heading.port, s_.heading.baud_bd, "heading");
		use(s_.speed_log.enabled, s_.speed_log.port, s_.speed_log.baud_bd, "speed_log");
		use(s_.mru.enabled, s_.mru.port, s_.mru.baud_bd, "mru");
		use(s_.ais.enabled, s_.ais.port, s_.ais.baud_bd, "ais");
		use(s_.radar.enabled, s_.radar.port, s_.radar.baud_bd, "radar");
		use(s_.ecdis.enabled, s_.ecdis.port, s_.ecdis.baud_bd, "ecdis");
	}

	Scenario &s_;
	const cfg::PositionMap &pos_;
	const std::string &file_;
	std::vector<ConfigError> &errors_;
	WorldFrame world_;
};

} // namespace

bool isTalker(const std::string &s)
{
	return s.size() == 2 && std::isupper((unsigned char)s[0]) && std::isupper((unsigned char)s[1]);
}

bool parseUtc(const std::string &s, int64_t *t_utc_ns)
{
	int y, mo, d, h, mi, sec;
	char z = 0;
	if (s.size() != 20 || std::sscanf(s.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &y, &mo, &d, &h, &mi, &sec, &z) != 7 ||
	    z != 'Z' || y < 1980 || y > 2100 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || sec > 59)
		return false;
	struct tm tm {};
	tm.tm_year = y - 1900;
	tm.tm_mon = mo - 1;
	tm.tm_mday = d;
	tm.tm_hour = h;
	tm.tm_min = mi;
	tm.tm_sec = sec;
	const time_t t = timegm(&tm);
	struct tm back {};
	gmtime_r(&t, &back);
	if (back.tm_mday != d) // 31 February
		return false;
	*t_utc_ns = (int64_t)t * 1000000000LL;
	return true;
}

bool isUtcTime(const std::string &s)
{
	int64_t t;
	return parseUtc(s, &t);
}

int loadScenarioString(const std::string &text, const std::string &name, Scenario &out,
		       std::vector<ConfigError> &errors)
{
	Scenario s;
	const int ret = cfg::loadDocument(
		text, name, kScenarioVersion, [&s](cfg::Binder &b) { bindScenario(b, s); },
		[&s](const cfg::PositionMap &pos, const std::string &file, std::vector<ConfigError> &errs) {
			Checker(s, pos, file, errs).run();
		},
		errors);
	if (ret == 0)
		out = std::move(s);
	return ret;
}

int loadScenarioFile(const std::string &path, Scenario &out, std::vector<ConfigError> &errors)
{
	std::string text;
	int ret = cfg::readTextFile(path, &text, errors);
	if (ret < 0)
		return ret;
	Scenario s;
	ret = loadScenarioString(text, path, s, errors);
	if (ret == 0)
		ret = loadScenarioFiles(s, path, errors);
	if (ret == 0)
		out = std::move(s);
	return ret;
}

std::string scenarioReferenceMarkdown()
{
	Scenario s;
	return cfg::referenceMarkdown([&s](cfg::Binder &b) { bindScenario(b, s); });
}

} // namespace bb::sim
