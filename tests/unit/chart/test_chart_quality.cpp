// SPDX-License-Identifier: MIT
// The quality at own ship (bb/chart/chart_quality.h): the M_QUAL areas of
// the NOAA cell US5WA22M at positions whose containing area GDAL 3.6.2
// (with GEOS) gives: OGRGeometry::Contains over the M_QUAL layer with
// UPDATES=APPLY, at a PointOnSurface of an area of each CATZOC and at points
// of the cell's extent that no area contains (land). Then hand-made areas
// for holes and for the choice between cells.
#include "chart_test_util.h"

#include <bb/chart/chart_loader.h>
#include <bb/chart/chart_quality.h>

#include <gtest/gtest.h>

namespace bb::chart {
namespace {

TEST(ChartQuality, NoaaCellZonesOfConfidence)
{
	ChartSet set;
	std::vector<ChartError> errors;
	ASSERT_EQ(loadCharts({test::kCell}, LoadOptions(), set, errors), 0);
	ASSERT_EQ(set.cells.at(0).quality.size(), 46u);
	ChartQuality q;
	q.build(set);
	ASSERT_EQ(q.cells().size(), 1u);
	struct Case {
		double lat, lon;
		const char *zoc; // nullptr: in no area
	} cases[] = {
		{47.301009, -122.480085, "A1"}, // RCID 2807
		{47.302475, -122.444882, "B"},  // RCID 2816
		{47.280971, -122.396684, "C"},  // RCID 2802
		{47.243139, -122.405093, "D"},  // RCID 2803
		{47.2780556, -122.4216667, "A1"}, // RCID 2820, at the light LNAM 022600019FEA0001
		{47.30, -122.36, nullptr},        // Tacoma, ashore
		{47.24, -122.53, nullptr},
		{47.31, -122.40, nullptr},
		{47.0, -122.0, nullptr},          // outside the cell
	};
	for (const Case &c : cases) {
		const QualityHit h = q.at(c.lat, c.lon);
		if (c.zoc) {
			EXPECT_EQ(h.cell, 0) << c.lat << " " << c.lon;
			EXPECT_EQ(catzocText(h.catzoc), c.zoc) << c.lat << " " << c.lon;
		} else {
			EXPECT_EQ(h.cell, -1) << c.lat << " " << c.lon;
		}
	}
	EXPECT_EQ(q.at(NAN, -122.4).cell, -1);
	EXPECT_EQ(cellName(q.cells()[0]), "US5WA22M");
	EXPECT_EQ(isoDate(q.cells()[0].issue_date), "2020-06-26");
	EXPECT_EQ(q.cells()[0].edition, "40");
	EXPECT_EQ(q.cells()[0].update, "4");
}

QualityArea square(double lat0, double lon0, double size, int catzoc, bool with_hole)
{
	QualityArea a;
	a.catzoc = catzoc;
	a.geometry.kind = GeometryKind::kArea;
	auto ring = [](double la, double lo, double s) {
		GeometryPart p;
		p.points = {{la, lo}, {la, lo + s}, {la + s, lo + s}, {la + s, lo}, {la, lo}};
		return p;
	};
	a.geometry.parts.push_back(ring(lat0, lon0, size));
	if (with_hole) {
		a.geometry.parts.push_back(ring(lat0 + size / 4, lon0 + size / 4, size / 2));
		a.geometry.parts.back().hole = true;
	}
	return a;
}

TEST(ChartQuality, HolesAndTheMostDetailedCell)
{
	ChartSet set;
	set.cells.resize(2);
	set.cells[0].meta.dsnm = "GB1OVIEW.000";
	set.cells[0].meta.compilation_scale = 1500000;
	set.cells[0].quality.push_back(square(50, 0, 1, 4, true)); // C, with a hole in the middle
	set.cells[1].meta.dsnm = "GB5HARB.000";
	set.cells[1].meta.compilation_scale = 12000;
	set.cells[1].quality.push_back(square(50.1, 0.1, 0.1, 2, false)); // A2, a harbour
	QualityArea degenerate;
	degenerate.geometry.kind = GeometryKind::kArea;
	degenerate.geometry.parts.push_back({{{50, 0}, {51, 1}}, false}); // two points: left out
	set.cells[1].quality.push_back(degenerate);
	ChartQuality q;
	q.build(set);
	EXPECT_EQ(q.at(50.05, 0.05).cell, 0); // the overview only
	EXPECT_EQ(catzocText(q.at(50.05, 0.05).catzoc), "C");
	EXPECT_EQ(q.at(50.15, 0.15).cell, 1); // both: the harbour cell wins
	EXPECT_EQ(catzocText(q.at(50.15, 0.15).catzoc), "A2");
	EXPECT_EQ(q.at(50.5, 0.5).cell, -1); // in the hole
	EXPECT_EQ(q.at(52, 0.5).cell, -1);
	EXPECT_EQ(cellName(q.cells()[1]), "GB5HARB");
	EXPECT_EQ(catzocText(6), "U");
	EXPECT_EQ(catzocText(0), "");
	EXPECT_EQ(catzocText(7), "");
	EXPECT_EQ(isoDate("2020062"), "2020062");
	EXPECT_EQ(isoDate("2020x626"), "2020x626");
}

} // namespace
} // namespace bb::chart
