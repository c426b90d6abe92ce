// SPDX-License-Identifier: MIT
// bridgebox sim, check-scenario, scenario-schema, contact-sheet.
#include "cli.h"

#include <bb/config/yaml_document.h>
#include <bb/sim/contact_sheet.h>
#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>
#include <bb/time.h>

#include <cstdio>
#include <getopt.h>
#include <iostream>
#include <sstream>

namespace bb::app {

namespace {

// Load a scenario and the route and chart files it names, or print every
// error (file:line:col: key: reason).
bool loadScenario(const std::string &path, sim::Scenario *s, std::string *text)
{
	std::vector<ConfigError> errors;
	if (cfg::readTextFile(path, text, errors) < 0 || sim::loadScenarioString(*text, path, *s, errors) < 0 ||
	    sim::loadScenarioFiles(*s, path, errors) < 0) {
		for (const ConfigError &e : errors)
			std::cerr << e.format() << "\n";
		return false;
	}
	return true;
}

const char kSimUsage[] =
	"usage: bridgebox sim SCENARIO.yaml --out VOYAGE.mcap [--no-frames] [--duration S]\n\n"
	"Simulate a voyage and write it as a recording: raw serial bytes of the GNSS,\n"
	"heading and AIS talkers, raw IMU FIFO bursts and JPEG camera frames, exactly\n"
	"as the drivers record them, plus ground-truth channels (docs/SIMULATOR.md).\n"
	"The same scenario and seed give the same bytes.\n\n"
	"  --out FILE      the recording to write\n"
	"  --no-frames     skip rendering (sensors and truth only)\n"
	"  --duration S    simulate S seconds instead of the scenario's duration\n";

} // namespace

int cmdSim(int argc, char **argv)
{
	static const option opts[] = {
		{"out", required_argument, nullptr, 'o'},
		{"no-frames", no_argument, nullptr, 'n'},
		{"duration", required_argument, nullptr, 'd'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	sim::SimOptions so;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "o:nd:h", opts, nullptr)) != -1) {
		switch (c) {
		case 'o':
			so.out_path = optarg;
			break;
		case 'n':
			so.render = false;
			break;
		case 'd':
			if (!parseSeconds(optarg, &so.duration_s)) {
				std::fprintf(stderr, "bridgebox sim: --duration: '%s' is not a number of seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		default:
			return usage(kSimUsage, c == 'h');
		}
	}
	if (so.out_path.empty() || optind + 1 != argc)
		return usage(kSimUsage, false);
	so.scenario_path = argv[optind];
	sim::Scenario s;
	if (!loadScenario(so.scenario_path, &s, &so.scenario_text))
		return kExitBadInput;
	sim::SimStats st;
	const uint64_t t0 = bb_time_monotonic_ns();
	const int ret = sim::runSimulation(s, so, &st, std::cerr);
	const double wall = (double)(bb_time_monotonic_ns() - t0) / 1e9;
	if (ret < 0)
		return ret == -EINVAL ? kExitBadInput : kExitFailure;
	const double simulated = so.duration_s >= 0 ? so.duration_s : s.duration_s;
	std::printf("%s: %.1f s simulated in %.1f s (%.2fx real time)\n", so.out_path.c_str(), simulated, wall,
		    simulated / wall);
	std::printf("  imu: %llu samples in %llu FIFO reads (%llu clipped)\n", (unsigned long long)st.imu_samples,
		    (unsigned long long)st.imu_reads, (unsigned long long)st.imu_clipped);
	std::printf("  serial: %llu reads; gnss %llu fixes, heading %llu outputs, ais %llu reports\n",
		    (unsigned long long)st.serial_reads, (unsigned long long)st.gnss_epochs,
		    (unsigned long long)st.heading_outputs, (unsigned long long)st.ais_messages);
	std::printf("  frames: %llu (render %.1f s, jpeg %.1f s)\n", (unsigned long long)st.frames, st.render_s,
		    st.encode_s);
	std::printf("  messages: %llu\n", (unsigned long long)st.messages);
	return kExitOk;
}

int cmdCheckScenario(int argc, char **argv)
{
	static const char kUsage[] = "usage: bridgebox check-scenario SCENARIO.yaml\n\n"
				     "Validate a simulator scenario: every error as FILE:LINE:COLUMN: KEY: reason,\n"
				     "exit 2 when there is one.\n";
	if (wantsHelp(argc, argv) || argc != 2)
		return usage(kUsage, wantsHelp(argc, argv));
	sim::Scenario s;
	std::string text;
	if (!loadScenario(argv[1], &s, &text))
		return kExitBadInput;
	size_t shore_points = 0;
	for (const sim::ShoreSpec &sh : s.shores)
		shore_points += sh.points.size();
	std::printf("%s: ok (%s, %.0f s, %zu cameras, %zu aids, %zu targets, %zu shores of %zu points)\n", argv[1],
		    s.name.c_str(), s.duration_s, s.cameras.size(), s.aids.size(), s.targets.size(), s.shores.size(),
		    shore_points);
	return kExitOk;
}

int cmdScenarioSchema(int argc, char **argv)
{
	if (wantsHelp(argc, argv) || argc != 1)
		return usage("usage: bridgebox scenario-schema\n\nPrint the reference of every scenario key "
			     "(the generated part of docs/SIMULATOR.md).\n",
			     wantsHelp(argc, argv));
	std::cout << sim::scenarioReferenceMarkdown();
	return kExitOk;
}

int cmdContactSheet(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox contact-sheet SCENARIO.yaml --out SHEET.png [--times T1,T2,...] [--width PX]\n\n"
		"Render the first camera of a scenario at a few instants under each visual\n"
		"condition (rows: clear, haze, low sun, night) into one PNG.\n";
	static const option opts[] = {
		{"out", required_argument, nullptr, 'o'},
		{"times", required_argument, nullptr, 't'},
		{"width", required_argument, nullptr, 'w'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	std::string out;
	std::vector<double> times;
	double width = 480;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "o:t:w:h", opts, nullptr)) != -1) {
		switch (c) {
		case 'o':
			out = optarg;
			break;
		case 't': {
			std::stringstream ss(optarg);
			std::string item;
			double v;
			while (std::getline(ss, item, ','))
				if (parseSeconds(item, &v))
					times.push_back(v);
				else
					return usage(kUsage, false);
			break;
		}
		case 'w':
			if (!parseSeconds(optarg, &width) || width < 64 || width > 4096)
				return usage(kUsage, false);
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (out.empty() || optind + 1 != argc)
		return usage(kUsage, false);
	sim::Scenario s;
	std::string text;
	if (!loadScenario(argv[optind], &s, &text))
		return kExitBadInput;
	if (times.empty())
		times = {0.0, s.duration_s / 2, s.duration_s * 0.9};
	const int ret = sim::writeContactSheet(s, times, (int)width, out, std::cerr);
	if (ret < 0)
		return kExitFailure;
	std::printf("wrote %s\n", out.c_str());
	return kExitOk;
}

} // namespace bb::app
