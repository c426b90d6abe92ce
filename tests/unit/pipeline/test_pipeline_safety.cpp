// SPDX-License-Identifier: MIT
// AIS safety text end to end (docs/OVERLAY.md, "AIS safety text"): the
// simulator broadcasts a type 14 from a target of the sample voyage, the
// recording goes through the production path (recorded config,
// RecordingRouter, the AIS sampler, Pipeline), and the overlay raises the
// alert banner with the sender's MMSI and name, the text and its age; a
// second broadcast of the same text refreshes the line. And the table's
// count of AIS aids the chart does not have.
#include "voyage_util.h"

#include <bb/nav/safety_messages.h>
#include <bb/nav/target_table.h>

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

using namespace bb;

namespace {

const overlay::Text *banner(const overlay::DrawList &dl)
{
	for (const overlay::Text &t : dl.texts)
		if (t.utf8.rfind("AIS SAFETY", 0) == 0)
			return &t;
	return nullptr;
}

} // namespace

TEST(PipelineSafetyText, BroadcastFromTheSimulatorIsRaisedOnScreen)
{
	// GIVEN the sample voyage, 25 s, NORDIC STAR broadcasting a warning at
	// 12 s and again at 18 s
	const std::string out = simulateSampleVoyage("safety", 25, [](sim::Scenario &s) {
		for (sim::Target &t : s.targets)
			if (t.name == "NORDIC STAR")
				t.safety_texts = {{12.0, "BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION"},
						  {18.0, "BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION"}};
	});
	VoyageReplay v;
	ASSERT_TRUE(v.open(out));
	StubRenderer *r = v.r;
	pipeline::Pipeline &p = *v.p;
	uint64_t t_first_ns = 0, t_last_ns = 0;
	std::string first, last;
	int before = 0, frames = 0;
	EXPECT_EQ(v.run([&](uint64_t t_ns) {
		frames++;
		ASSERT_FALSE(r->lists.empty());
		const overlay::Text *b = banner(r->lists.back());
		const std::string text = b ? b->utf8 : "";
		r->lists.clear(); // the lists of 25 s of frames are not kept
		if (!b) {
			if (t_first_ns == 0)
				before++;
			else
				ADD_FAILURE() << "the banner went away at a frame while the text is in force";
			return;
		}
		if (t_first_ns == 0) {
			t_first_ns = t_ns;
			first = text;
		}
		t_last_ns = t_ns;
		last = text;
	}), 0);
	unlink(out.c_str());
	// THEN the banner appears from the first frame after 12 s and stays
	ASSERT_NE(t_first_ns, 0u) << "no banner in " << frames << " frames";
	EXPECT_GT(before, 50);
	EXPECT_EQ(first, "AIS SAFETY 710001234 NORDIC STAR: BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION  (0 s ago)");
	// AND the repeat at 18 s is the same line, young again: at 25 s it is
	// 6 or 7 s old, not 13
	EXPECT_TRUE(last == "AIS SAFETY 710001234 NORDIC STAR: BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION  (6 s ago)" ||
		    last == "AIS SAFETY 710001234 NORDIC STAR: BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION  (7 s ago)")
		<< last;
	EXPECT_GT(t_last_ns - t_first_ns, 11000000000ull);
	const nav::SafetyListCounters &c = p.safetyTexts().counters();
	EXPECT_EQ(c.received, 2u);
	EXPECT_EQ(c.refreshed, 1u);
	EXPECT_EQ(p.safetyTexts().active().size(), 1u);
	// The voyage's AIS aids (all heard within 10 s): CANAL 2 and 5 merged
	// with their charted aids, the virtual wreck not on the chart.
	EXPECT_EQ(p.targets().counters().aids_matched, 2u);
	EXPECT_EQ(p.targets().counters().aids_uncharted, 1u);
}
