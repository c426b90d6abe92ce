// SPDX-License-Identifier: MIT
// The bridgebox command line: one function per subcommand.
#pragma once

#include <string>

namespace bb::app {

struct Command {
	const char *name;
	const char *summary;
	int (*run)(int argc, char **argv); // argv[0] is the subcommand name
};

// The subcommands, in the order `bridgebox --help` lists them.
const Command *commands();

int cmdVersion(int argc, char **argv);
int cmdCheckConfig(int argc, char **argv);
int cmdConfigSchema(int argc, char **argv);
int cmdRecord(int argc, char **argv);
int cmdProbe(int argc, char **argv);
int cmdRun(int argc, char **argv);
int cmdReplay(int argc, char **argv);
int cmdInfo(int argc, char **argv);
int cmdSim(int argc, char **argv);
int cmdCheckScenario(int argc, char **argv);
int cmdScenarioSchema(int argc, char **argv);
int cmdContactSheet(int argc, char **argv);
int cmdEnvelope(int argc, char **argv);
int cmdVisionEval(int argc, char **argv);
int cmdFrames(int argc, char **argv);
int cmdNmeaDecode(int argc, char **argv);
int cmdAisDecode(int argc, char **argv);
int cmdRouteInfo(int argc, char **argv);
int cmdChartInfo(int argc, char **argv);

// Exit codes, sysexits-like but few: 0 ok, 1 runtime failure, 2 bad usage
// or bad input file (config, scenario, recording).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// True when argv has -h or --help anywhere after the subcommand.
bool wantsHelp(int argc, char **argv);

// Print a command's usage text: to stdout when it was asked for (--help),
// to stderr when the command line was wrong. Returns the exit code to use.
int usage(const char *text, bool asked);

// Parse "123", "1.5", ... as a non-negative duration in seconds; false if bad.
bool parseSeconds(const std::string &s, double *out_s);

std::string versionString();

} // namespace bb::app
