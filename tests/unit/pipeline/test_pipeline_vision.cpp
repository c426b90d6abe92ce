// SPDX-License-Identifier: MIT
// Vision's results into the pipeline (docs/VISION.md, "Into the filter and
// the overlay"): detections where the charted aids are drawn are
// associated, snap their symbols in that frame only and reach the filter;
// a detection of the wrong colour, or one that two aids want alike, does
// not.
#include "voyage_util.h"

#include <bb/nav/target_table.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace bb;

namespace {

constexpr uint32_t kAidBit = 0x40000000u;

struct Fixture {
	VoyageReplay v;
	std::string path;
	uint64_t t_ns = 0; // the frame the test works on
	std::map<uint32_t, overlay::Vec2> centres; // aids drawn in it

	// A virtual AIS aid is drawn (a diamond) but nothing is there to see.
	bool isVirtual(uint32_t overlay_id) const
	{
		for (const nav::Target &t : v.p->targets().targets())
			if ((kAidBit | t.id) == overlay_id)
				return t.virtual_aid;
		return false;
	}

	bool start()
	{
		path = simulateSampleVoyage("vision", 40, {});
		if (v.reader.open(path) != 0 || !v.voyage.open(v.reader))
			return false;
		v.voyage.cfg.vision.enabled = true;
		v.voyage.cfg.fusion.camera.enabled = true;
		// A camera calibrated to 0.1 degree: the 2 degree default gates
		// 40 px wide, where this channel's aids are ambiguous until the
		// filter has learnt the mounting.
		v.voyage.cfg.fusion.camera.mount_sigma_deg = 0.1;
		auto stub = std::make_unique<StubRenderer>();
		v.r = stub.get();
		v.p = std::make_unique<pipeline::Pipeline>(v.voyage.cfg, std::move(stub));
		// The last frame with at least two aids drawn (the filter's
		// history keeps a few seconds: the frame must be recent).
		v.run([&](uint64_t t) {
			std::map<uint32_t, overlay::Vec2> c;
			for (const auto &[id, uv] : v.p->lastOverlay().centres)
				if ((id & kAidBit) && !isVirtual(id))
					c[id] = uv;
			// Aids 60 px or more from every other one: a detection on
			// each is unambiguous.
			std::map<uint32_t, overlay::Vec2> lone;
			for (const auto &[id, uv] : c) {
				bool alone = true;
				for (const auto &[id2, uv2] : c)
					if (id2 != id && std::hypot(uv.x - uv2.x, uv.y - uv2.y) < 60)
						alone = false;
				if (alone)
					lone[id] = uv;
			}
			if (lone.size() >= 2) {
				centres = lone;
				t_ns = t;
			}
		});
		unlink(path.c_str());
		return !centres.empty();
	}
};

} // namespace

TEST(PipelineVision, DetectionsOnTheAidsAreAssociatedSnappedAndFused)
{
	Fixture f;
	ASSERT_TRUE(f.start());
	pipeline::VisionResult r;
	r.t_ns = f.t_ns;
	for (const auto &[id, uv] : f.centres) {
		pipeline::VisionDetection d;
		d.u_px = uv.x + 2.0;
		d.v_px = uv.y - 1.0;
		d.sigma_px = 1.0;
		r.detections.push_back(d);
	}
	const uint64_t received = f.v.p->fusion().status().camera_marks.received;
	ASSERT_EQ(f.v.p->visionInput(r), 0);
	const pipeline::VisionStats &st = f.v.p->visionStats();
	EXPECT_EQ(st.associated, f.centres.size()) << "ambiguous " << st.ambiguous << ", near none " << st.unassociated;
	EXPECT_EQ(st.marks_fused, f.centres.size());
	EXPECT_EQ(f.v.p->fusion().status().camera_marks.received, received + f.centres.size());
	// The same frame drawn again: every aid where it was seen.
	ASSERT_EQ(f.v.p->blankFrame(f.t_ns), 0);
	int snapped = 0;
	for (const auto &[id, uv] : f.v.p->lastOverlay().centres) {
		const auto c = f.centres.find(id);
		if (c == f.centres.end())
			continue;
		EXPECT_NEAR(uv.x, c->second.x + 2.0, 1e-3) << id;
		EXPECT_NEAR(uv.y, c->second.y - 1.0, 1e-3) << id;
		snapped++;
	}
	EXPECT_EQ(snapped, (int)f.centres.size());
	// A later frame without vision: drawn from the pose again.
	ASSERT_EQ(f.v.p->blankFrame(f.t_ns + 66666667), 0);
	for (const auto &[id, uv] : f.v.p->lastOverlay().centres)
		if (f.centres.count(id))
			EXPECT_GT(std::hypot(uv.x - (f.centres[id].x + 2.0), uv.y - (f.centres[id].y - 1.0)), 0.05) << id;
}

TEST(PipelineVision, WrongColourAndAmbiguousPairsAreLeft)
{
	Fixture f;
	ASSERT_TRUE(f.start());
	const auto &[id, uv] = *f.centres.begin();
	// Which colour the aid is not: the sample voyage's aids are lateral
	// marks, red or green; a black-red detection is neither.
	pipeline::VisionResult wrong;
	wrong.t_ns = f.t_ns;
	pipeline::VisionDetection d;
	d.u_px = uv.x;
	d.v_px = uv.y;
	d.colour = pipeline::MarkColour::kBlackRed;
	wrong.detections.push_back(d);
	ASSERT_EQ(f.v.p->visionInput(wrong), 0);
	EXPECT_EQ(f.v.p->visionStats().associated, 0u);
	// Two detections of unknown colour either side of the aid, alike:
	// ambiguous, nothing associated, nothing fused.
	pipeline::VisionResult two;
	two.t_ns = f.t_ns;
	d.colour = pipeline::MarkColour::kUnknown;
	d.u_px = uv.x - 1.5;
	two.detections.push_back(d);
	d.u_px = uv.x + 1.5;
	two.detections.push_back(d);
	const uint64_t received = f.v.p->fusion().status().camera_marks.received;
	ASSERT_EQ(f.v.p->visionInput(two), 0);
	EXPECT_EQ(f.v.p->visionStats().associated, 0u);
	EXPECT_GE(f.v.p->visionStats().ambiguous, 1u);
	EXPECT_EQ(f.v.p->fusion().status().camera_marks.received, received);
}
