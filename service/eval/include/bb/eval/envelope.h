// SPDX-License-Identifier: MIT
// The operating envelope: one base scenario, cells that each change a few of
// its keys (sea state, IMU grade and mounting, chip clock, GNSS rate and
// line, heading sensor, turns, faults), every cell simulated over several
// seeds and measured against the truth through the box's own replay path.
// `bridgebox envelope` runs it and writes the table of docs/FUSION.md.
//
// Honesty is judged from the first sample on which the overlay draws world
// symbols (the first valid pose), not after a settling time: a symbol drawn
// with a covariance that is too small is worse than no symbol.
#pragma once

#include <bb/eval/fusion_eval.h>

#include <string>
#include <vector>

namespace bb::eval {

struct EnvelopeCell {
	std::string name;          // a short identifier: roll10-set2
	std::string what;          // one line for the table
	std::string scenario_yaml; // the base with the cell's overrides merged in
	double outage_end_s = -1;  // a GNSS outage ends here: the horizontal error there is reported
};

struct EnvelopeSpec {
	std::string base_path;
	int seeds = 10;
	double settle_s = 60;      // registration figures exclude the first settle_s
	std::vector<EnvelopeCell> cells;
};

// Reads a cells file (config/scenarios/envelope/cells.yaml): `base:` a
// scenario path relative to the file, `seeds:`, `settle_s:`, `cells:` a
// list of {name, what, scenario: overrides (maps merge, anything else
// replaces), outage_end_s}. Returns 0, or -EINVAL with every problem as
// FILE:LINE: reason in *errors.
int loadEnvelope(const std::string &path, EnvelopeSpec *out, std::vector<std::string> *errors);

// One axis of one cell over all seeds.
struct AxisFigures {
	double rms = 0, max = 0;   // of the error, from the first drawn sample
	double out_3sigma = 0;     // share of samples with |error| > 3 sigma
	size_t n = 0;
};

struct CellFigures {
	std::string name, what;
	int seeds = 0, failed_runs = 0;
	std::string first_failure;               // why a run failed
	AxisFigures roll, pitch, heading, north, east, down;
	double horizontal_rms_m = 0, horizontal_max_m = 0;
	double nees_att = 0, nees_pos = 0;       // mean over runs and time
	double nees_lo = 0, nees_hi = 0;         // 95 % bounds of a mean of `seeds` runs, 3 dof
	double nees_att_in_bounds = 0, nees_pos_in_bounds = 0; // share of times the run average is inside
	double gnss_fused_share = 0;             // of the valid fixes received
	double first_drawn_s = 0;                // mean time of the first drawn sample
	double reg_2km_rms_px = 0, reg_2km_max_px = 0;   // after settle_s
	double reg_buoys_rms_px = 0, reg_buoys_max_px = 0;
	size_t reg_buoys_n = 0;
	double outage_end_horizontal_m = -1, outage_end_sigma_m = -1; // worst over seeds
	// Targets (issue 12): mean NEES inside the bounds, <= 1 % outside 3 sigma.
	bool honest() const;
	std::string failures() const;            // "heading 3.1 % outside 3 sigma; ..."
};

// The figures of one cell from its runs (one FusionReplayResult per seed).
CellFigures cellFigures(const EnvelopeCell &cell, const std::vector<FusionReplayResult> &runs, double settle_s);

// Simulates (no frames) and evaluates one cell with one seed offset. The
// recording goes to tmp_path and is removed. Returns 0 or -errno with *why.
int runEnvelopeCell(const EnvelopeCell &cell, int seed_index, const std::string &tmp_path, FusionReplayResult *out,
		    std::string *why);

// The markdown of the table section.
std::string envelopeMarkdown(const EnvelopeSpec &spec, const std::vector<CellFigures> &cells,
			     const std::string &machine_line);

// The two-sided 95 % bounds of the mean of n chi-square(dof) variables
// divided by n (Wilson-Hilferty), for the NEES test.
void neesBounds(int dof, int n, double *lo, double *hi);

} // namespace bb::eval
