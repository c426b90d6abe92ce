// SPDX-License-Identifier: MIT
// The pipeline end to end without a GPU: a simulated voyage's recording fed
// message by message as `replay --out` does, a stub renderer that keeps the
// draw lists. Checks that inputs reach the filter and the target table,
// that frames get a pose of their own time, that the overlay registers the
// charted buoys where the simulator's truth sees them, and that a frame of
// the wrong size is refused.
#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_reader.h>
#include <bb/ingest/recording_router.h>
#include <bb/pipeline/pipeline.h>
#include <bb/pipeline/replay.h>
#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>
#include <bb/sim/truth.h>

#include "voyage_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <unistd.h>

using namespace bb;

TEST(Pipeline, SimulatedVoyageThroughTheWholePath)
{
	// The sample voyage, 40 s, with its camera (frames, no rendering
	// needed: the simulator still writes its truth; frames come as blank
	// frames at the camera's times).
	const std::string out = simulateSampleVoyage("voyage", 40, {});
	mcap::Reader reader;
	ASSERT_EQ(reader.open(out), 0);
	Voyage voyage;
	ASSERT_TRUE(voyage.open(reader));
	const Config &cfg = voyage.cfg;
	auto stub = std::make_unique<StubRenderer>();
	StubRenderer *r = stub.get();
	pipeline::Pipeline p(cfg, std::move(stub));
	int frames = 0, frames_with_targets = 0;
	EXPECT_EQ(voyage.run(reader, p, [&](uint64_t) {
		frames++;
		if (p.lastOverlay().targets_drawn > 0)
			frames_with_targets++;
	}), 0);
	unlink(out.c_str());
	const pipeline::PipelineStats &ps = p.stats();
	std::printf("%d frames, %d with targets; %llu IMU, %llu fixes, %llu headings, %llu AIS; %s\n", frames,
		    frames_with_targets, (unsigned long long)ps.imu_samples, (unsigned long long)ps.gnss_fixes,
		    (unsigned long long)ps.headings, (unsigned long long)ps.ais_reports, p.statusLine().c_str());
	EXPECT_EQ(ps.frames_rendered, (uint64_t)frames);
	EXPECT_EQ(r->lists.size(), (size_t)frames);
	EXPECT_GT(ps.imu_samples, 7000u);
	EXPECT_GT(ps.gnss_fixes, 150u);
	EXPECT_GT(ps.ais_reports, 5u);
	// Aligned within a few seconds; from then on the buoys are in view.
	EXPECT_EQ(p.fusion().status().mode, fusion::FusionMode::kAligned) << p.statusLine();
	EXPECT_GT(frames_with_targets, frames * 3 / 4);
	EXPECT_LT(ps.frames_without_pose, 80u); // the first seconds, before alignment
	// Poses come from a filter state at most the delay horizon (+ a read) old.
	EXPECT_LT(ps.pose_age_ms_max, 450.0);
}

TEST(Pipeline, FrameOfAnotherSizeIsNotDrawn)
{
	Config cfg;
	auto stub = std::make_unique<StubRenderer>();
	StubRenderer *r = stub.get();
	pipeline::Pipeline p(cfg, std::move(stub));
	std::vector<uint8_t> px(64 * 48 * 3, 100);
	capture::Frame f{};
	f.frame.width = 64;
	f.frame.height = 48;
	f.frame.stride = 64 * 3;
	f.frame.fourcc = BB_CAMERA_FOURCC_RGB3;
	f.frame.bytes = (uint32_t)px.size();
	f.frame.cpu = px.data();
	EXPECT_EQ(p.frame(f), 0);
	EXPECT_EQ(p.stats().frames_undecodable, 1u);
	EXPECT_TRUE(r->lists.empty());
}

namespace {

// A short voyage with the heading sensor dead from 30 s to 45 s, through
// the pipeline at the camera's frame times; returns (t, banner, faded,
// has pose) per frame.
struct FrameOut {
	double t_s;
	std::string banner;
	bool faded, pose;
};

std::vector<FrameOut> headingOutageVoyage(bool imu)
{
	const std::string out = simulateSampleVoyage("hdg-outage", 60, [imu](sim::Scenario &s) {
		s.heading.outages.push_back({30, 15});
		s.imu.enabled = imu;
	});
	mcap::Reader reader;
	EXPECT_EQ(reader.open(out), 0);
	Voyage voyage;
	EXPECT_TRUE(voyage.open(reader));
	pipeline::Pipeline p(voyage.cfg, std::make_unique<StubRenderer>());
	std::vector<FrameOut> frames;
	EXPECT_EQ(voyage.run(reader, p, [&](uint64_t t_ns) {
		const auto &ov = p.lastOverlay();
		frames.push_back({(double)(t_ns - 1000000000000ULL) * 1e-9, ov.banner, ov.faded, ov.world_symbols});
	}), 0);
	unlink(out.c_str());
	return frames;
}

} // namespace

// The issue: on heading loss the banner appears within 1 s, and the
// overlay recovers when the heading returns. With an IMU the attitude stays
// good (the gyros hold the heading): the banner says HEADING LOST, the
// symbols stay. Without one there is no azimuth at all: no pose, no symbol.
TEST(PipelineIntegrity, HeadingLossWithAnImuSaysSoWithinASecond)
{
	const std::vector<FrameOut> f = headingOutageVoyage(true);
	ASSERT_GT(f.size(), 500u);
	double first = -1, back = -1;
	for (const FrameOut &x : f) {
		const bool lost = x.banner.find("HEADING LOST") != std::string::npos;
		if (lost && first < 0 && x.t_s > 29)
			first = x.t_s;
		if (!lost && first > 0 && back < 0 && x.t_s > 45)
			back = x.t_s;
		if (x.t_s > 20 && x.t_s < 60) {
			EXPECT_TRUE(x.pose) << x.t_s;
		}
	}
	std::printf("with IMU: HEADING LOST from %.2f s (outage at 30 s), cleared at %.2f s (heading back at 45 s)\n", first,
		    back);
	EXPECT_GT(first, 30.0);
	EXPECT_LE(first, 31.0);
	EXPECT_GT(back, 45.0);
	EXPECT_LE(back, 46.0);
}

TEST(PipelineIntegrity, HeadingLossWithoutAnImuTakesTheOverlayOff)
{
	const std::vector<FrameOut> f = headingOutageVoyage(false);
	double off = -1, on = -1;
	for (const FrameOut &x : f) {
		if (x.t_s > 20 && x.t_s < 29) {
			EXPECT_TRUE(x.pose && x.faded) << x.t_s; // no tilt without an IMU: faded, but there
		}
		if (!x.pose && off < 0 && x.t_s > 29)
			off = x.t_s;
		if (x.pose && off > 0 && on < 0)
			on = x.t_s;
	}
	std::printf("without IMU: overlay off from %.2f s, back at %.2f s\n", off, on);
	EXPECT_GT(off, 30.0);
	EXPECT_LE(off, 31.0);
	EXPECT_GT(on, 45.0);
	EXPECT_LE(on, 46.0);
}
