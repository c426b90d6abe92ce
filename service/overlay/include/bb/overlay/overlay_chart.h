// SPDX-License-Identifier: MIT
// What the chart adds to one frame's input (overlay_input.h): the light of
// a charted aid, with its sectors, and the chart in use with its quality at
// own ship's position (docs/OVERLAY.md, "Lights" and "Chart panel"). Plain
// values; the pipeline fills them from the target table and the chart set.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace bb::overlay {

// One sector of a sectored light.
struct OverlayLightSector {
	// As charted (S-57 SECTR1/SECTR2): true bearings of the light seen
	// from seaward; the sector runs clockwise from sectr1 to sectr2.
	double sectr1_deg = 0, sectr2_deg = 0;
	std::string colour;    // "W", "R", "G", "Y" ... (the chart's colour letters)
	std::string character; // "Fl W 5s"; "" not known
};

struct OverlayLight {
	std::string character;                // "Fl(2) R 6s"; "" = unlit (nothing drawn)
	std::vector<OverlayLightSector> sectors; // empty: an all-round light
};

// The chart in use at own ship's position.
struct OverlayChart {
	bool loaded = false;      // at least one cell is loaded
	bool located = false;     // own ship's position is known (else covered is false and means nothing)
	bool covered = false;     // own ship is inside an M_QUAL area of a loaded cell
	std::string cell;         // "US5WA22M" (the covering cell, else the first loaded)
	std::string edition;      // DSID_EDTN "40"
	std::string update;       // DSID_UPDN "4"
	std::string issue_date;   // "2020-06-26" (DSID_ISDT of the last update applied)
	std::string zoc;          // CATZOC of the area: "A1", "A2", "B", "C", "D", "U"; "" not charted
};

/**
 * chartPanelText() - the state panel's chart line: "chart US5WA22M ed 40
 * upd 4 2020-06-26 · ZOC B" (the covering cell and the CATZOC of the
 * M_QUAL area own ship is in; "ZOC not charted" when the area has none),
 * "chart US5WA22M ed 40 upd 4 2020-06-26" while own ship's position is not
 * known, "own ship outside chart coverage" when no loaded cell's M_QUAL
 * area contains her, "no chart" when none is loaded.
 * Return: the line, without a newline.
 */
std::string chartPanelText(const OverlayChart &chart);

} // namespace bb::overlay
