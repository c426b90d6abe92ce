// SPDX-License-Identifier: MIT
// The files a scenario names (docs/SIMULATOR.md, "Charts and route files"):
// own_ship.route_file (RTZ or GPX, through bb_route) becomes the own-ship
// route; chart.path (an S-57 cell, through bb_chart and GDAL) adds its
// buoys and beacons as aids and its coastline and shoreline constructions
// as shores. The box reads the same files with the same libraries, so one
// chart drives the simulated camera and the overlay.
#include <bb/chart/chart_loader.h>
#include <bb/chart/charted_aids.h>
#include <bb/chart/light_text.h>
#include <bb/config/config.h>
#include <bb/core/geodesy.h>
#include <bb/route/route_io.h>
#include <bb/core/light_character.h>
#include <bb/sim/scenario.h>

#include <Eigen/Dense>

#include <cerrno>
#include <cmath>
#include <map>
#include <set>

namespace bb::sim {

namespace {

// Where the simulator's look comes from: the chart's shape (BOYSHP, BCNSHP)
// mapped onto the five bodies the renderer draws.
std::string shapeOf(const chart::Aid &a)
{
	const bool beacon = a.id.object_class.compare(0, 3, "BCN") == 0;
	if (beacon) {
		switch (a.shape) {
		case 1: // stake, pole, perch, post
		case 2: // withy
		case 7: // buoyant beacon
			return "spar";
		default: // tower, lattice, pile, cairn, or not charted
			return "pillar";
		}
	}
	switch (a.shape) {
	case 1: return "cone";
	case 2: return "can";
	case 3: return "sphere";
	case 4: return "pillar";
	case 5: return "spar";
	case 6: return "can";    // barrel
	case 7: return "pillar"; // super-buoy
	case 8: return "can";    // ice buoy
	default: return "";      // the category's usual shape
	}
}

IalaCategory categoryOf(AidType t)
{
	switch (t) {
	case AidType::kLateralPort:
	case AidType::kPreferredChannelPort: return IalaCategory::kPort;
	case AidType::kLateralStarboard:
	case AidType::kPreferredChannelStarboard: return IalaCategory::kStarboard;
	case AidType::kCardinalN: return IalaCategory::kNorth;
	case AidType::kCardinalE: return IalaCategory::kEast;
	case AidType::kCardinalS: return IalaCategory::kSouth;
	case AidType::kCardinalW: return IalaCategory::kWest;
	case AidType::kIsolatedDanger: return IalaCategory::kIsolatedDanger;
	case AidType::kSafeWater: return IalaCategory::kSafeWater;
	default: return IalaCategory::kSpecial;
	}
}

class Expander {
public:
	Expander(Scenario &s, const std::string &scenario_path, std::vector<ConfigError> &errors)
		: s_(s), path_(scenario_path), errors_(errors), world_(Geodetic{s.origin[0], s.origin[1], s.origin[2]})
	{
	}

	void route()
	{
		const std::string file = resolveConfigPath(path_, s_.own_ship.route_file);
		route::Route r;
		std::vector<route::RouteError> errs;
		if (route::readRouteFile(file, r, errs) != 0) {
			for (const route::RouteError &e : errs)
				error("own_ship.route_file", e.format());
			return;
		}
		size_t first = 0;
		if (s_.own_ship.route_from_id != 0) {
			first = r.waypoints.size();
			for (size_t i = 0; i < r.waypoints.size(); i++)
				if (r.waypoints[i].id == s_.own_ship.route_from_id)
					first = i;
			if (first + 1 >= r.waypoints.size()) {
				error("own_ship.route_from_id",
				      file + " has no waypoint " + std::to_string(s_.own_ship.route_from_id) +
					      " with a leg after it");
				return;
			}
		}
		s_.own_ship.route.clear();
		for (size_t i = first; i < r.waypoints.size(); i++) {
			Waypoint w;
			w.at.geodetic = true;
			w.at.lat_deg = r.waypoints[i].lat_deg;
			w.at.lon_deg = r.waypoints[i].lon_deg;
			w.speed_kn = i < r.legs.size() ? legSpeed_kn(r.legs[i]) : 0;
			s_.own_ship.route.push_back(w);
		}
		for (const Waypoint &w : s_.own_ship.route)
			if (tooFar(w.at)) {
				error("own_ship.route_file",
				      file + ": a waypoint lies more than 200 km from the scenario's origin");
				return;
			}
	}

	void chart()
	{
		const std::string file = resolveConfigPath(path_, s_.chart.path);
		chart::ChartSet set;
		std::vector<chart::ChartError> errs;
		if (chart::loadCharts({file}, chart::LoadOptions{}, set, errs) < 0) {
			for (const chart::ChartError &e : errs)
				error("chart.path", e.format());
			return;
		}
		std::map<std::string, int64_t> ais;
		for (const ChartedAis &a : s_.chart.ais)
			ais[a.name] = a.mmsi;
		std::set<std::string> names, used;
		for (const AidSpec &a : s_.aids)
			names.insert(a.name);
		for (const chart::Cell &cell : set.cells) {
			const Region region = cell.meta.marsys == 1 ? Region::kA
					      : cell.meta.marsys == 2 ? Region::kB
								      : s_.chart.region;
			if (s_.chart.aids)
				aids(cell, region, names, ais, used);
			if (s_.chart.shores)
				shores(cell);
		}
		for (const ChartedAis &a : s_.chart.ais)
			if (!used.count(a.name))
				error("chart.ais",
				      "no buoy or beacon named '" + a.name + "' within " + num(s_.chart.radius_m) +
					      " m of the origin in " + file);
	}

private:
	static std::string num(double v)
	{
		char b[32];
		std::snprintf(b, sizeof b, "%g", v);
		return b;
	}

	double legSpeed_kn(const route::Leg &l) const
	{
		// The middle of the planned window: what a ship on the plan sails.
		const bool lo = std::isfinite(l.speed_min_kn), hi = std::isfinite(l.speed_max_kn);
		const double v = lo && hi ? (l.speed_min_kn + l.speed_max_kn) / 2 : hi ? l.speed_max_kn
							     : lo ? l.speed_min_kn
								  : s_.own_ship.route_speed_kn;
		return std::min(40.0, v > 0 ? v : s_.own_ship.route_speed_kn);
	}

	Eigen::Vector2d local(double lat_deg, double lon_deg) const
	{
		return world_.worldFromGeodetic(Geodetic{lat_deg, lon_deg, 0}).head<2>();
	}

	bool tooFar(const Place &p) const { return local(p.lat_deg, p.lon_deg).norm() > 200000; }

	bool within(double lat_deg, double lon_deg) const
	{
		return local(lat_deg, lon_deg).norm() <= s_.chart.radius_m;
	}

	void aids(const chart::Cell &cell, Region region, std::set<std::string> &names,
		  const std::map<std::string, int64_t> &ais, std::set<std::string> &used)
	{
		for (const chart::Aid &a : cell.aids) {
			const std::optional<AidType> type = chart::aidTypeOf(a);
			if (!type || !within(a.position.lat_deg, a.position.lon_deg))
				continue;
			AidSpec spec;
			spec.name = a.id.objnam.empty() ? a.id.object_class + " " + a.id.lnam : a.id.objnam;
			if (names.count(spec.name))
				spec.name += " (" + a.id.lnam + ")"; // as mergeChartedAids() names it
			names.insert(spec.name);
			spec.at.geodetic = true;
			spec.at.lat_deg = a.position.lat_deg;
			spec.at.lon_deg = a.position.lon_deg;
			spec.category = categoryOf(*type);
			spec.region = region;
			spec.shape = shapeOf(a);
			const bool beacon = a.id.object_class.compare(0, 3, "BCN") == 0;
			spec.height_m = std::clamp(std::isfinite(a.height_m) ? a.height_m : beacon ? 4.0 : 2.0, 0.3, 30.0);
			spec.diameter_m = beacon ? 1.0 : 1.8;
			spec.light_character = lightOf(cell, a);
			const auto m = ais.find(a.id.objnam);
			if (m != ais.end()) {
				spec.mmsi = m->second;
				used.insert(m->first);
			}
			s_.aids.push_back(spec);
		}
	}

	// The first attached light the renderer can show; unlit otherwise (a
	// character the simulator's parser does not know is left dark).
	std::string lightOf(const chart::Cell &cell, const chart::Aid &a) const
	{
		for (int k : a.attached) {
			const chart::Aid &l = cell.aids[(size_t)k];
			if (l.id.object_class != "LIGHTS")
				continue;
			const std::string text = chart::lightCharacterText(l.light);
			core::LightSignal lc;
			std::string why;
			if (!text.empty() && core::parseLightCharacter(text, &lc, &why) == 0)
				return text;
		}
		return "";
	}

	void shores(const chart::Cell &cell)
	{
		for (const chart::Shape &sh : cell.shapes) {
			const std::string &c = sh.id.object_class;
			if (c != "COALNE" && c != "SLCONS")
				continue;
			double h = sh.height_source == chart::HeightSource::kDefault && c == "COALNE" ? s_.chart.land_height_m
												 : sh.height_m;
			h = std::clamp(std::isfinite(h) ? h : s_.chart.land_height_m, 0.5, 500.0);
			for (const chart::GeometryPart &part : sh.geometry.parts) {
				// Cut each line where it leaves the radius: only what is
				// near is simulated.
				ShoreSpec run;
				run.height_m = h;
				for (const chart::LatLon &p : part.points) {
					if (within(p.lat_deg, p.lon_deg)) {
						ShorePoint sp;
						sp.at.geodetic = true;
						sp.at.lat_deg = p.lat_deg;
						sp.at.lon_deg = p.lon_deg;
						run.points.push_back(sp);
						continue;
					}
					flush(run);
				}
				flush(run);
			}
		}
	}

	void flush(ShoreSpec &run)
	{
		if (run.points.size() >= 2)
			s_.shores.push_back(simplified(run));
		run.points.clear();
	}

	// Douglas-Peucker to kSimplify_m: a chart's pier outlines carry a vertex
	// every metre or two, which costs the renderer a wall each and shows
	// nothing at the ranges the camera sees them (2 m is 2 px at 1 km).
	ShoreSpec simplified(const ShoreSpec &in) const
	{
		constexpr double kSimplify_m = 2.0;
		std::vector<Eigen::Vector2d> p;
		for (const ShorePoint &sp : in.points)
			p.push_back(local(sp.at.lat_deg, sp.at.lon_deg));
		std::vector<bool> keep(p.size(), false);
		keep.front() = keep.back() = true;
		std::vector<std::pair<size_t, size_t>> todo{{0, p.size() - 1}};
		while (!todo.empty()) {
			const auto [i, j] = todo.back();
			todo.pop_back();
			const Eigen::Vector2d d = p[j] - p[i];
			double worst = 0;
			size_t at = i;
			for (size_t k = i + 1; k < j; k++) {
				const Eigen::Vector2d v = p[k] - p[i];
				const double dist = d.norm() > 1e-9 ? std::abs(d.x() * v.y() - d.y() * v.x()) / d.norm() : v.norm();
				if (dist > worst)
					worst = dist, at = k;
			}
			if (worst > kSimplify_m) {
				keep[at] = true;
				todo.push_back({i, at});
				todo.push_back({at, j});
			}
		}
		ShoreSpec out;
		out.height_m = in.height_m;
		for (size_t k = 0; k < p.size(); k++)
			if (keep[k])
				out.points.push_back(in.points[k]);
		return out;
	}

	void error(const std::string &key, const std::string &reason)
	{
		const auto at = s_.key_pos.find(key);
		const std::array<int, 2> pos = at == s_.key_pos.end() ? std::array<int, 2>{0, 0} : at->second;
		errors_.push_back(ConfigError{path_, pos[0], pos[1], key, reason});
	}

	Scenario &s_;
	const std::string &path_;
	std::vector<ConfigError> &errors_;
	WorldFrame world_;
};

} // namespace

int loadScenarioFiles(Scenario &s, const std::string &scenario_path, std::vector<ConfigError> &errors)
{
	const size_t before = errors.size();
	Expander x(s, scenario_path, errors);
	if (!s.own_ship.route_file.empty())
		x.route();
	if (!s.chart.path.empty())
		x.chart();
	return errors.size() == before ? 0 : -EINVAL;
}

} // namespace bb::sim
