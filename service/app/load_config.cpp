// SPDX-License-Identifier: MIT
#include "load_config.h"

#include "config_files.h"

#include <bb/config/config.h>

namespace bb::app {

bool loadConfigOrReport(const std::string &path, Config *cfg, std::ostream &err, route::Route *route,
			chart::ChartSet *charts)
{
	std::vector<ConfigError> errors;
	Config loaded;
	const int ret = path.empty()
				? loadConfigString(defaultConfigYaml(), "<embedded default.yaml>", loaded, errors)
				: loadConfigFile(path, loaded, errors);
	if (ret != 0) {
		for (const ConfigError &e : errors)
			err << e.format() << "\n";
		return false;
	}
	// The route and chart files the config names are part of it: a bad one
	// stops the start as a bad key would; the charts' aids join charted_aids.
	route::Route r;
	chart::ChartSet set;
	if (!loadConfiguredFiles(path, &loaded, err, nullptr, &r, &set))
		return false;
	*cfg = std::move(loaded);
	if (route)
		*route = std::move(r);
	if (charts)
		*charts = std::move(set);
	return true;
}

} // namespace bb::app
