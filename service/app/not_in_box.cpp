// SPDX-License-Identifier: MIT
// What the box binary (`bridgebox-box`) is built without: the simulator
// (bb_sim) and the evaluation of `replay --report` (bb_eval). Its commands
// stay listed so that a user on the box is told where they are, not that
// they do not exist.
#include "cli.h"
#include "replay_report.h"

#include <cstdio>

namespace bb::app {

namespace {

int notInThisBuild(const char *cmd)
{
	std::fprintf(stderr,
		     "bridgebox %s: not in this build: the box binary is linked without the simulator; "
		     "run `bridgebox %s` on a development machine\n",
		     cmd, cmd);
	return kExitBadInput;
}

} // namespace

int cmdSim(int, char **)
{
	return notInThisBuild("sim");
}

int cmdCheckScenario(int, char **)
{
	return notInThisBuild("check-scenario");
}

int cmdScenarioSchema(int, char **)
{
	return notInThisBuild("scenario-schema");
}

int cmdContactSheet(int, char **)
{
	return notInThisBuild("contact-sheet");
}

int cmdEnvelope(int, char **)
{
	return notInThisBuild("envelope");
}

int cmdVisionEval(int, char **)
{
	return notInThisBuild("vision-eval");
}

bool replayReportBuilt()
{
	return false;
}

std::unique_ptr<ReplayReport> makeReplayReport(const Config &, const mcap::Reader &)
{
	return nullptr;
}

} // namespace bb::app
