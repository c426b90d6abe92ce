// SPDX-License-Identifier: MIT
// The envelope's cells file: a base scenario and per cell the keys it
// changes, merged into the base (maps merge key by key, lists and scalars
// replace), so that each cell says only what is different about it.
#include <bb/eval/envelope.h>

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace bb::eval {

namespace {

void merge(YAML::Node base, const YAML::Node &over)
{
	for (const auto &kv : over) {
		const std::string key = kv.first.as<std::string>();
		YAML::Node b = base[key];
		if (b.IsMap() && kv.second.IsMap())
			merge(b, kv.second);
		else
			base[key] = YAML::Clone(kv.second);
	}
}

std::string where(const std::string &path, const YAML::Mark &m)
{
	return path + ":" + std::to_string(m.line + 1) + ": ";
}

std::string dirOf(const std::string &path)
{
	const size_t s = path.rfind('/');
	return s == std::string::npos ? std::string(".") : path.substr(0, s);
}

} // namespace

int loadEnvelope(const std::string &path, EnvelopeSpec *out, std::vector<std::string> *errors)
{
	EnvelopeSpec spec;
	YAML::Node root, base;
	try {
		root = YAML::LoadFile(path);
	} catch (const YAML::Exception &e) {
		errors->push_back(where(path, e.mark) + e.msg);
		return -EINVAL;
	}
	if (!root.IsMap() || !root["base"] || !root["cells"] || !root["cells"].IsSequence()) {
		errors->push_back(path + ":1: needs `base:` (a scenario) and `cells:` (a list)");
		return -EINVAL;
	}
	try {
		const std::string base_name = root["base"].as<std::string>();
		spec.base_path = !base_name.empty() && base_name[0] == '/' ? base_name : dirOf(path) + "/" + base_name;
		if (root["seeds"])
			spec.seeds = root["seeds"].as<int>();
		if (root["settle_s"])
			spec.settle_s = root["settle_s"].as<double>();
	} catch (const YAML::Exception &e) {
		errors->push_back(where(path, e.mark) + e.msg);
		return -EINVAL;
	}
	if (spec.seeds < 1 || spec.seeds > 1000) {
		errors->push_back(where(path, root["seeds"].Mark()) + "seeds: 1 .. 1000");
		return -EINVAL;
	}
	try {
		base = YAML::LoadFile(spec.base_path);
	} catch (const YAML::Exception &e) {
		errors->push_back(where(spec.base_path, e.mark) + e.msg);
		return -EINVAL;
	}
	for (const YAML::Node &c : root["cells"]) {
		EnvelopeCell cell;
		try {
			if (!c.IsMap() || !c["name"]) {
				errors->push_back(where(path, c.Mark()) + "a cell needs a `name:`");
				continue;
			}
			cell.name = c["name"].as<std::string>();
			cell.what = c["what"] ? c["what"].as<std::string>() : "";
			if (c["outage_end_s"])
				cell.outage_end_s = c["outage_end_s"].as<double>();
			YAML::Node merged = YAML::Clone(base);
			if (c["scenario"]) {
				if (!c["scenario"].IsMap()) {
					errors->push_back(where(path, c["scenario"].Mark()) + "scenario: a map of keys to change");
					continue;
				}
				merge(merged, c["scenario"]);
			}
			merged["name"] = cell.name;
			YAML::Emitter e;
			e << merged;
			cell.scenario_yaml = std::string("# ") + cell.name + " (from " + path + ")\n" + e.c_str() + "\n";
		} catch (const YAML::Exception &e) {
			errors->push_back(where(path, e.mark) + e.msg);
			continue;
		}
		for (const EnvelopeCell &o : spec.cells)
			if (o.name == cell.name)
				errors->push_back(where(path, c.Mark()) + "cell `" + cell.name + "` twice");
		spec.cells.push_back(cell);
	}
	if (!errors->empty())
		return -EINVAL;
	*out = spec;
	return 0;
}

} // namespace bb::eval
