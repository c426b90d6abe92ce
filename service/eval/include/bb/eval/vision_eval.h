// SPDX-License-Identifier: MIT
// bridgebox vision-eval: the vision modules on the simulator's frames
// against its truth, with the tables for docs/VISION.md.
#pragma once

namespace bb::eval {

// `vision-eval marks [--seeds N] [--update FILE]` (argv[0] is "marks"):
// the mark detector and the association (vision_eval_marks.cpp). Returns
// the exit code: 0, 1 (a render or write failed), 2 (bad arguments).
int visionEvalMarks(int argc, char **argv);

} // namespace bb::eval
