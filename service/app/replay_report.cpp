// SPDX-License-Identifier: MIT
#include "replay_report.h"

#include "cli.h"

#include <bb/err.h>
#include <bb/eval/fusion_eval.h>
#include <bb/eval/fusion_report.h>
#include <bb/log/channels.h>

#include <cstdio>
#include <iostream>

namespace bb::app {

namespace {

class TruthReport : public ReplayReport
{
public:
	TruthReport(const Config &cfg, const std::string &scenario_yaml) : truth_(cfg, scenario_yaml) {}

	void onMessage(const mcap::Message &m, const mcap::Reader &reader, const pipeline::Pipeline &p) override
	{
		truth_.onMessage(m, reader, p.fusion());
	}

	int finish(const std::string &path, const std::string &dir, double settle_s, const pipeline::Pipeline &p) override
	{
		eval::FusionReplayResult &fr = truth_.result();
		fr.has_truth = truth_.hasTruth();
		fr.status = p.fusion().status();
		fr.imu_samples = p.stats().imu_samples;
		fr.gnss_fixes = p.stats().gnss_fixes;
		fr.headings = p.stats().headings;
		if (!fr.has_truth) {
			std::fprintf(stderr, "bridgebox replay: %s has no ground truth: no error report\n", path.c_str());
			return kExitOk;
		}
		const int ret = eval::writeFusionReport(dir, fr, settle_s, std::cerr);
		if (ret < 0) {
			std::fprintf(stderr, "bridgebox replay: %s: %s\n", dir.c_str(), bb_strerror(ret));
			return kExitFailure;
		}
		return kExitOk;
	}

private:
	eval::TruthEvaluator truth_;
};

} // namespace

bool replayReportBuilt()
{
	return true;
}

std::unique_ptr<ReplayReport> makeReplayReport(const Config &cfg, const mcap::Reader &reader)
{
	std::string scenario_yaml;
	for (const auto &[name, kv] : reader.metadata())
		if (name == rec::kScenarioMetadata && kv.count("yaml"))
			scenario_yaml = kv.at("yaml");
	return std::make_unique<TruthReport>(cfg, scenario_yaml);
}

} // namespace bb::app
