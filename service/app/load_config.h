// SPDX-License-Identifier: MIT
#pragma once

#include <bb/chart/chart_types.h>
#include <bb/config/config_types.h>
#include <bb/route/route_types.h>

#include <ostream>
#include <string>

namespace bb::app {

// Load `path` (or the embedded default when empty) into *cfg. On any error
// print every error (FILE:LINE:COL: KEY: reason) to `err` and return false;
// *cfg is then untouched: bridgebox never starts on a half-read config.
// The route file the config names (`route:`) is read too, and a bad one is
// an error like a bad key; @route (optional) receives it, or is cleared
// (no waypoints) when the config names none.
// @charts (optional) receives the charts it names, loaded (no cells when none).
bool loadConfigOrReport(const std::string &path, Config *cfg, std::ostream &err, route::Route *route = nullptr,
			chart::ChartSet *charts = nullptr);

} // namespace bb::app
