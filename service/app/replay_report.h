// SPDX-License-Identifier: MIT
// `replay --report DIR`: the fusion filter of the replay against the
// recording's ground truth (service/eval), written to DIR. Built into
// `bridgebox` only (replay_report.cpp); the box binary has the stub of
// not_in_box.cpp and says that the report is not in its build.
#pragma once

#include <bb/config/config_types.h>
#include <bb/log/mcap_reader.h>
#include <bb/pipeline/pipeline.h>

#include <memory>
#include <string>

namespace bb::app {

class ReplayReport
{
public:
	virtual ~ReplayReport() = default;
	// Every message, before the pipeline takes it.
	virtual void onMessage(const mcap::Message &m, const mcap::Reader &reader, const pipeline::Pipeline &p) = 0;
	// After the replay: DIR written. Returns an exit code (0, or kExitFailure).
	virtual int finish(const std::string &path, const std::string &dir, double settle_s,
			   const pipeline::Pipeline &p) = 0;
};

// False in the box binary, whose build has no report.
bool replayReportBuilt();
// The report for this recording (nullptr when this build has none).
std::unique_ptr<ReplayReport> makeReplayReport(const Config &cfg, const mcap::Reader &reader);

} // namespace bb::app
