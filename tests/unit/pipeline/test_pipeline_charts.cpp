// SPDX-License-Identifier: MIT
// The chart in use through the pipeline (Pipeline::setCharts): the sample
// voyage sails east out of a hand-made cell's M_QUAL area (ZOC A2) whose
// east edge she crosses after about 12 s; the state panel names the cell and
// its zone while she is in it, says she is outside the coverage after,
// changes once (no flicker from the lookup's 20 m step), and before the
// filter has a position names the first cell without a zone. And the
// frame's UTC, from the fixes, goes to the flares of the scenario's lights.
#include <bb/chart/chart_loader.h>
#include <bb/pipeline/pipeline.h>

#include "voyage_util.h"

#include <gtest/gtest.h>

#include <unistd.h>

using namespace bb;

namespace {

std::string panelText(const overlay::DrawList &dl)
{
	for (const overlay::Text &t : dl.texts)
		if (t.utf8.find("att ") != std::string::npos)
			return t.utf8;
	return "";
}

} // namespace

TEST(PipelineCharts, PanelNamesTheCellAndItsZoneAtOwnShip)
{
	chart::ChartSet set;
	set.cells.resize(1);
	chart::Cell &c = set.cells[0];
	c.meta.dsnm = "BR5PARA.000";
	c.meta.edition = "3";
	c.meta.update = "1";
	c.meta.issue_date = "20261201";
	c.meta.compilation_scale = 12000;
	chart::QualityArea q;
	q.catzoc = 2;
	q.geometry.kind = chart::GeometryKind::kArea;
	const double east = -(48 + 25.775 / 60); // the ship passes it at about t = 12 s
	q.geometry.parts.push_back({{{-25.6, -48.6}, {-25.6, east}, {-25.4, east}, {-25.4, -48.6}, {-25.6, -48.6}}, false});
	c.quality.push_back(q);

	const std::string out = simulateSampleVoyage("charts", 15, {});
	VoyageReplay v;
	ASSERT_TRUE(v.open(out));
	StubRenderer *r = v.r;
	pipeline::Pipeline &p = *v.p;
	p.setCharts(set);
	int inside = 0, outside = 0, unlocated = 0, changes = 0, other = 0, lit_labels = 0;
	std::string last;
	EXPECT_EQ(v.run([&](uint64_t) {
		const std::string panel = panelText(r->lists.back());
		const bool located = panel.rfind("position unknown", 0) != 0;
		if (panel.find("\nchart BR5PARA ed 3 upd 1 2026-12-01 \xc2\xb7 ZOC A2") != std::string::npos)
			inside++;
		else if (panel.find("\nown ship outside chart coverage") != std::string::npos)
			outside++;
		else if (!located && panel.find("\nchart BR5PARA ed 3 upd 1 2026-12-01") != std::string::npos)
			unlocated++;
		else
			other++;
		const std::string line = panel.substr(panel.rfind('\n') + 1);
		if (located && line != last && !last.empty())
			changes++;
		if (located)
			last = line;
		for (const overlay::Text &t : r->lists.back().texts)
			lit_labels += t.utf8.find("\nFl(2) R 6s") != std::string::npos;
	}), 0);
	unlink(out.c_str());
	std::printf("%d frames inside, %d outside, %d without a position\n", inside, outside, unlocated);
	EXPECT_EQ(other, 0);
	EXPECT_GT(unlocated, 0);
	EXPECT_GT(inside, 30);
	EXPECT_GT(outside, 30);
	EXPECT_EQ(changes, 1);
	EXPECT_GT(lit_labels, 0); // CANAL 3's character, from the scenario through the recorded config
}
