// SPDX-License-Identifier: MIT
// bridgebox envelope: the fusion filter over its operating envelope, every
// cell over seeds, and the table for docs/FUSION.md (bb/eval/envelope.h).
#include "cli.h"

#include <bb/eval/doc_section.h>
#include <bb/eval/envelope.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <getopt.h>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <sys/utsname.h>
#include <thread>
#include <unistd.h>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox envelope CELLS.yaml [--seeds N] [--jobs J] [--cell NAME]... [--update FILE]\n"
	"       bridgebox envelope CELLS.yaml --print-scenario NAME\n\n"
	"Simulate every cell of the operating envelope (a base scenario and the keys each cell changes,\n"
	"config/scenarios/envelope/cells.yaml) with N seeds, replay each through the box's path, and print\n"
	"the table of accuracy and honesty (NEES, share outside 3 sigma) as markdown.\n\n"
	"  --seeds N            seeds per cell (default: the file's `seeds:`)\n"
	"  --jobs J             runs in parallel (default: the number of CPUs)\n"
	"  --cell NAME          only this cell (repeatable)\n"
	"  --update FILE        write the table into FILE between <!-- envelope:begin --> and\n"
	"                       <!-- envelope:end --> instead of printing it\n"
	"  --print-scenario NAME  print the merged scenario of one cell (to run it with `bridgebox sim`)\n\n"
	"Exit 0 when every run completed (failing cells are named in the table), 1 when a run failed,\n"
	"2 on a bad cells file.\n";

std::string machineLine(double wall_s, int jobs)
{
	struct utsname u {};
	uname(&u);
	char date[32];
	const time_t now = time(nullptr);
	strftime(date, sizeof date, "%Y-%m-%d", gmtime(&now));
	char b[256];
	std::snprintf(b, sizeof b, "%s, %s %s, %ld CPUs, %d jobs, %.0f s wall", date, u.sysname, u.machine,
		      sysconf(_SC_NPROCESSORS_ONLN), jobs, wall_s);
	return b;
}

int updateFile(const std::string &path, const std::string &table)
{
	std::string s;
	if (!eval::readDocument(path, &s)) {
		std::fprintf(stderr, "bridgebox envelope: cannot read %s\n", path.c_str());
		return -1;
	}
	const std::string b = "<!-- envelope:begin -->\n", e = "<!-- envelope:end -->";
	if (!eval::replaceMarkedSection(&s, b, e, table)) {
		std::fprintf(stderr, "bridgebox envelope: %s has no %s ... %s section\n", path.c_str(),
			     "<!-- envelope:begin -->", e.c_str());
		return -1;
	}
	if (!eval::writeDocumentAtomically(path, s)) {
		std::fprintf(stderr, "bridgebox envelope: cannot write %s\n", path.c_str());
		return -1;
	}
	return 0;
}

} // namespace

int cmdEnvelope(int argc, char **argv)
{
	static const option opts[] = {
		{"seeds", required_argument, nullptr, 's'}, {"jobs", required_argument, nullptr, 'j'},
		{"cell", required_argument, nullptr, 'c'},  {"update", required_argument, nullptr, 'u'},
		{"print-scenario", required_argument, nullptr, 'p'}, {"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	int seeds = 0, jobs = (int)sysconf(_SC_NPROCESSORS_ONLN);
	std::set<std::string> only;
	std::string update, print;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "s:j:c:u:p:h", opts, nullptr)) != -1) {
		switch (c) {
		case 's':
			seeds = std::atoi(optarg);
			if (seeds < 1 || seeds > 1000) {
				std::fprintf(stderr, "bridgebox envelope: --seeds: 1 .. 1000\n");
				return kExitBadInput;
			}
			break;
		case 'j':
			jobs = std::max(1, std::atoi(optarg));
			break;
		case 'c':
			only.insert(optarg);
			break;
		case 'u':
			update = optarg;
			break;
		case 'p':
			print = optarg;
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (optind + 1 != argc)
		return usage(kUsage, false);
	eval::EnvelopeSpec spec;
	std::vector<std::string> errors;
	if (eval::loadEnvelope(argv[optind], &spec, &errors) < 0) {
		for (const std::string &e : errors)
			std::fprintf(stderr, "%s\n", e.c_str());
		return kExitBadInput;
	}
	if (!print.empty()) {
		for (const eval::EnvelopeCell &cell : spec.cells) {
			if (cell.name == print) {
				std::fputs(cell.scenario_yaml.c_str(), stdout);
				return kExitOk;
			}
		}
		std::fprintf(stderr, "bridgebox envelope: no cell `%s`\n", print.c_str());
		return kExitBadInput;
	}
	if (seeds)
		spec.seeds = seeds;
	std::vector<eval::EnvelopeCell> cells;
	for (const eval::EnvelopeCell &cell : spec.cells)
		if (only.empty() || only.count(cell.name))
			cells.push_back(cell);
	if (cells.empty()) {
		std::fprintf(stderr, "bridgebox envelope: no cell selected\n");
		return kExitBadInput;
	}

	// Every (cell, seed) is one job; J threads take them in order.
	const size_t n_jobs = cells.size() * spec.seeds;
	std::vector<eval::FusionReplayResult> results(n_jobs);
	std::vector<std::string> why(n_jobs);
	std::vector<int> rets(n_jobs, 0);
	std::atomic<size_t> next{0}, done{0};
	std::mutex log_mutex;
	const auto t0 = std::chrono::steady_clock::now();
	auto worker = [&] {
		for (size_t k; (k = next++) < n_jobs;) {
			const eval::EnvelopeCell &cell = cells[k / spec.seeds];
			const std::string tmp = "/tmp/bb-envelope-" + std::to_string(getpid()) + "-" + std::to_string(k) +
						".mcap";
			rets[k] = eval::runEnvelopeCell(cell, (int)(k % spec.seeds), tmp, &results[k], &why[k]);
			const size_t d = ++done;
			std::lock_guard<std::mutex> g(log_mutex);
			std::fprintf(stderr, "\r[%zu/%zu] %s seed %zu%s", d, n_jobs, cell.name.c_str(), k % spec.seeds,
				     rets[k] < 0 ? (": " + why[k] + "\n").c_str() : "   ");
		}
	};
	std::vector<std::thread> pool;
	for (int i = 0; i < std::min<int>(jobs, (int)n_jobs); i++)
		pool.emplace_back(worker);
	for (std::thread &t : pool)
		t.join();
	std::fprintf(stderr, "\n");
	const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

	bool run_failed = false;
	std::vector<eval::CellFigures> figures;
	for (size_t i = 0; i < cells.size(); i++) {
		std::vector<eval::FusionReplayResult> runs;
		int failed = 0;
		std::string first;
		for (int s = 0; s < spec.seeds; s++) {
			const size_t k = i * spec.seeds + s;
			if (rets[k] < 0) {
				failed++;
				if (first.empty())
					first = why[k];
			} else {
				runs.push_back(std::move(results[k]));
			}
		}
		eval::CellFigures f = eval::cellFigures(cells[i], runs, spec.settle_s);
		f.failed_runs = failed;
		f.first_failure = first;
		run_failed |= failed > 0;
		figures.push_back(f);
	}
	const std::string md = eval::envelopeMarkdown(spec, figures, machineLine(wall_s, jobs));
	if (!update.empty()) {
		if (updateFile(update, md) < 0)
			return kExitFailure;
		std::printf("%s: envelope table of %zu cells written\n", update.c_str(), figures.size());
	} else {
		std::fputs(md.c_str(), stdout);
	}
	return run_failed ? kExitFailure : kExitOk;
}

} // namespace bb::app
