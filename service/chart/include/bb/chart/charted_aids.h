// SPDX-License-Identifier: MIT
// Chart aids into the ChartedAid entries the nav target table takes
// (bb/nav/target_table.h, TargetTable::init), merged with the aids of the
// configuration's `charted_aids` (docs/CHART.md, "Into the target table").
#pragma once

#include <bb/chart/chart_types.h>
#include <bb/config/config_types.h>

#include <optional>
#include <string>
#include <vector>

namespace bb::chart {

struct ChartedAidEntry {
	ChartedAid aid;
	// Where it comes from: "config" or "chart US5WA22M.000 BOYLAT LNAM 02260001A0250001".
	std::string source;
};

/**
 * aidTypeOf() - the IALA category of a buoy or beacon: CATLAM 1/2/3/4 for
 * BOYLAT/BCNLAT (port, starboard, preferred channel to starboard = port-hand
 * mark, preferred channel to port = starboard-hand mark), CATCAM 1-4 for
 * BOYCAR/BCNCAR, and the class for BOYISD/BCNISD, BOYSAW/BCNSAW,
 * BOYSPP/BCNSPP. std::nullopt for anything else (lights, marks, landmarks,
 * a lateral or cardinal mark without its category).
 */
std::optional<AidType> aidTypeOf(const Aid &aid);

/**
 * mergeChartedAids() - the configuration's aids, then every buoy and beacon
 * of @charts that aidTypeOf() knows, every lit landmark (a lighthouse:
 * LNDMRK with a LIGHTS on it) and every light on no structure, these two
 * as AidType::kLight, that is not already configured.
 * @yaml:   Config::charted_aids (they win: an operator's correction)
 * @charts: loaded cells
 * @region: IALA region of the chart aids of a cell that does not say
 *          (its M_NSYS MARSYS, CellMetadata::marsys, is 1 A or 2 B
 *          otherwise)
 *
 * A chart aid is "already configured" when a configured aid has the same
 * name (ignoring case and spaces) or lies within 10 m. Chart names are
 * OBJNAM, or "<class> <LNAM>" when uncharted; a name used twice in the chart
 * gets " (<LNAM>)" appended so that names stay unique for the AIS match.
 * Heights are the structure's (its light's, else the class default),
 * clamped to the configuration's 0..200 m. The lights on the structure
 * (Aid::attached) give ChartedAid::light, the character of its first
 * all-round light (else of its first sector; lightCharacterText()), and
 * ChartedAid::light_sectors, one per sectored light.
 * Return: the merged list, configuration entries first, then chart order.
 */
std::vector<ChartedAidEntry> mergeChartedAids(const std::vector<ChartedAid> &yaml, const ChartSet &charts,
					      IalaRegion region);

// The ChartedAid values of @entries, for TargetTable::init().
std::vector<ChartedAid> aidsOf(const std::vector<ChartedAidEntry> &entries);

} // namespace bb::chart
