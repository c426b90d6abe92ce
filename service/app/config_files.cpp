// SPDX-License-Identifier: MIT
#include "config_files.h"

#include <bb/chart/chart_loader.h>
#include <bb/chart/charted_aids.h>
#include <bb/config/config.h>
#include <bb/route/route_io.h>

#include <cstdio>

namespace bb::app {

bool loadConfiguredFiles(const std::string &config_path, Config *cfg, std::ostream &err, std::ostream *info,
			 route::Route *route, chart::ChartSet *charts)
{
	route::Route r;
	if (!cfg->route.empty()) {
		std::vector<route::RouteError> route_errors;
		const std::string path = route::resolveRoutePath(config_path, cfg->route);
		if (route::readRouteFile(path, r, route_errors) != 0) {
			for (const route::RouteError &e : route_errors)
				err << e.format() << "\n";
			return false;
		}
		if (info)
			*info << path << ": route ok (" << r.waypoints.size() << " waypoints)\n";
	}
	if (route)
		*route = r;
	if (charts)
		charts->cells.clear();
	if (cfg->charts.empty())
		return true;
	std::vector<std::string> paths;
	for (const ChartSource &c : cfg->charts)
		paths.push_back(resolveConfigPath(config_path, c.path));
	chart::ChartSet set;
	std::vector<chart::ChartError> chart_errors;
	if (chart::loadCharts(paths, chart::LoadOptions{}, set, chart_errors) < 0) {
		for (const chart::ChartError &e : chart_errors)
			err << e.format() << "\n";
		return false;
	}
	// A cell that does not say its IALA region takes the configured aids'
	// (they are the installer's), else A.
	const IalaRegion region = cfg->charted_aids.empty() ? IalaRegion::kA : cfg->charted_aids.front().region;
	const size_t configured = cfg->charted_aids.size();
	const std::vector<chart::ChartedAidEntry> merged = chart::mergeChartedAids(cfg->charted_aids, set, region);
	cfg->charted_aids = chart::aidsOf(merged);
	if (info) {
		for (const chart::Cell &c : set.cells)
			*info << c.meta.path << ": chart ok (edition " << c.meta.edition << ", update "
			      << c.meta.update << ", " << c.aids.size() << " aids)\n";
		*info << "charted aids: " << configured << " configured, "
		      << cfg->charted_aids.size() - configured << " from the charts\n";
		// Each with where it comes from: the installer sees which of
		// bridgebox.yaml's aids stand in for (or beside) the chart's.
		for (const chart::ChartedAidEntry &e : merged) {
			char pos[64];
			std::snprintf(pos, sizeof pos, "%.7f %.7f", e.aid.lat_deg, e.aid.lon_deg);
			*info << "  " << e.aid.name << ": " << enumName(e.aid.type) << " at " << pos
			      << (e.aid.light.empty() ? "" : ", light " + e.aid.light) << " (" << e.source << ")\n";
		}
	}
	if (charts)
		*charts = std::move(set);
	return true;
}

} // namespace bb::app
