// SPDX-License-Identifier: MIT
// `replay --report DIR`: the fusion filter against the simulator's truth, as
// plots (error with the filter's +-3 sigma, per axis) and a summary in JSON
// and markdown with RMS and 95th-percentile errors against the targets.
#pragma once

#include <bb/eval/fusion_eval.h>

#include <ostream>
#include <string>

namespace bb::eval {

// Errors are summarised over the whole run and after settle_s (the filter's
// convergence from its initial uncertainty). Returns 0 or -errno.
int writeFusionReport(const std::string &dir, const FusionReplayResult &r, double settle_s, std::ostream &log);

} // namespace bb::eval
