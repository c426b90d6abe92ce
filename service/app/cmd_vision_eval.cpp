// SPDX-License-Identifier: MIT
// bridgebox vision-eval WHAT: the vision modules against the simulator's
// truth (bb/eval/vision_eval.h). One line per module below.
#include "cli.h"

#include <bb/eval/vision_eval.h>

#include <cstdio>
#include <cstring>

namespace bb::app {

namespace {

const char kUsage[] = "usage: bridgebox vision-eval marks [--seeds N] [--update FILE]\n";

} // namespace

int cmdVisionEval(int argc, char **argv)
{
	if (argc >= 2 && std::strcmp(argv[1], "marks") == 0)
		return eval::visionEvalMarks(argc - 1, argv + 1);
	return usage(kUsage, argc >= 2 && std::strcmp(argv[1], "--help") == 0);
}

} // namespace bb::app
