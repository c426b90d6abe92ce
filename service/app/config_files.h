// SPDX-License-Identifier: MIT
// The files a configuration names (its route, its charts) are part of it: a
// bad one stops a start, a reload or check-config as a bad key would.
#pragma once

#include <bb/config/config_types.h>
#include <bb/route/route_types.h>

#include <ostream>
#include <string>

namespace bb::chart {
struct ChartSet;
}

namespace bb::app {

/**
 * loadConfiguredFiles() - read the route and every chart @cfg names.
 * @config_path: the configuration file (relative paths are from its folder;
 *               "" for the embedded default, which names none)
 * @cfg:         the loaded configuration; on success the chart aids are
 *               merged into cfg->charted_aids after the YAML ones
 *               (bb::chart::mergeChartedAids: the YAML entries win)
 * @err:         every error, one per line ("FILE:LINE: ELEMENT: reason" for
 *               a route, "FILE: RECORD: reason" for a chart)
 * @info:        if not null, one "PATH: ... ok (...)" line per file read
 * @route:       if not null, receives the route (no waypoints when none)
 * @charts:      if not null, receives the loaded charts (no cells when
 *               none), for the pipeline's chart panel (Pipeline::setCharts)
 *
 * Return: true when every file read; @cfg is unchanged otherwise.
 */
bool loadConfiguredFiles(const std::string &config_path, Config *cfg, std::ostream &err, std::ostream *info,
			 route::Route *route = nullptr, chart::ChartSet *charts = nullptr);

} // namespace bb::app
