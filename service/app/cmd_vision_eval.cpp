// SPDX-License-Identifier: MIT
// bridgebox vision-eval MODULE: the vision modules measured on the
// simulator's frames (bb/eval/vision_eval.h), one evaluation per module.
#include "cli.h"

#include <bb/eval/vision_eval.h>

#include <cstdio>
#include <cstring>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox vision-eval MODULE [ARGS]\n\n"
	"Measure a vision module on frames of the simulator's camera against its ground truth and print\n"
	"(or write into docs/VISION.md) the table. `bridgebox vision-eval MODULE --help` for its options.\n\n"
	"modules:\n"
	"  horizon   the sea horizon as roll and pitch (bb_vision_horizon)\n"
	"  marks     buoys and beacons: detection, association (bb_vision_marks)\n";

struct Module {
	const char *name;
	int (*run)(int argc, char **argv); // argv[0] is the module's name
};

const Module kModules[] = {
	{"horizon", eval::visionEvalHorizon},
	{"marks", eval::visionEvalMarks},
};

} // namespace

int cmdVisionEval(int argc, char **argv)
{
	if (argc < 2)
		return usage(kUsage, false);
	if (!std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help"))
		return usage(kUsage, true);
	for (const Module &m : kModules)
		if (!std::strcmp(argv[1], m.name))
			return m.run(argc - 1, argv + 1);
	std::fprintf(stderr, "bridgebox vision-eval: unknown module '%s'\n\n", argv[1]);
	return usage(kUsage, false);
}

} // namespace bb::app
