// SPDX-License-Identifier: MIT
// Which chart own ship is on and how good it is there: the data-quality
// areas (M_QUAL, CATZOC) of the loaded cells with their metadata (edition,
// update, issue date), for the overlay's chart panel (docs/CHART.md,
// "Quality at own ship").
#pragma once

#include <bb/chart/chart_types.h>

#include <string>
#include <vector>

namespace bb::chart {

// What quality() finds at a position.
struct QualityHit {
	int cell = -1;  // index into ChartQuality::cells(); -1 in no M_QUAL area of any cell
	int catzoc = 0; // the area's CATZOC (0 not charted)
};

class ChartQuality
{
public:
	/**
	 * build() - copy the metadata and M_QUAL areas of @set (the set may go
	 * away afterwards). Areas without a ring of three points or more are
	 * left out.
	 */
	void build(const ChartSet &set);

	/**
	 * at() - the M_QUAL area that contains a WGS-84 position (even-odd rule
	 * over the area's rings, so holes are outside; in the latitude/
	 * longitude plane, as S-57 edges are straight lines there). When areas
	 * of several cells contain it, the cell of the largest compilation
	 * scale (the most detailed, DSPM_CSCL smallest) wins; of one cell, the
	 * first area in chart order. Cost: a bounding-box test per area, then
	 * the rings of the areas whose box holds the point.
	 * Return: the hit; cell -1 when none contains it or the position is not
	 * finite.
	 */
	QualityHit at(double lat_deg, double lon_deg) const;

	const std::vector<CellMetadata> &cells() const { return cells_; }

private:
	struct Area {
		int cell = 0;
		int catzoc = 0;
		double lat_min = 0, lat_max = 0, lon_min = 0, lon_max = 0;
		std::vector<std::vector<LatLon>> rings;
	};
	std::vector<CellMetadata> cells_;
	std::vector<Area> areas_;
};

/**
 * catzocText() - the zone of confidence of a CATZOC value as charts print
 * it (S-57 Appendix A; S-52 "data quality"): 1 "A1", 2 "A2", 3 "B", 4 "C",
 * 5 "D", 6 "U" (not assessed). Return: the text; "" for any other value.
 */
std::string catzocText(int catzoc);

/**
 * cellName() - the cell's name for people: DSID_DSNM without its extension
 * ("US5WA22M.000" -> "US5WA22M"), else the file name of the path.
 */
std::string cellName(const CellMetadata &meta);

/**
 * isoDate() - an S-57 date "20200626" as "2020-06-26". Return: the input
 * unchanged when it is not 8 digits.
 */
std::string isoDate(const std::string &yyyymmdd);

} // namespace bb::chart
