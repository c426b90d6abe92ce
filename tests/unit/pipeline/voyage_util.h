// SPDX-License-Identifier: MIT
// What the pipeline tests and the golden trace share: a stub renderer that
// keeps the draw lists, a short simulated sample voyage, and its replay
// through the production path (recorded config, RecordingRouter,
// Pipeline::input) with blank frames at the camera's truth times.
#pragma once

#include <bb/config/config.h>
#include <bb/ingest/recording_router.h>
#include <bb/log/mcap_reader.h>
#include <bb/pipeline/pipeline.h>
#include <bb/pipeline/replay.h>
#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>
#include <bb/sim/truth.h>

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace bb {

class StubRenderer : public pipeline::FrameRenderer
{
public:
	int render(const uint8_t *, int w, int h, const overlay::DrawList &list, std::vector<uint8_t> *out) override
	{
		lists.push_back(list);
		if (out)
			out->assign((size_t)w * h * 3, 0);
		return 0;
	}
	overlay::Vec2 measure(const std::string &s, float size, bool) override
	{
		return {0.55f * size * (float)s.size(), 1.25f * size};
	}
	std::vector<overlay::DrawList> lists;
};

inline std::string readText(const std::string &path)
{
	std::ifstream f(path);
	std::stringstream ss;
	ss << f.rdbuf();
	return ss.str();
}


// The sample voyage for duration_s, changed by `edit`, without frames
// (the simulator still writes its camera truth) into a temporary file.
inline std::string simulateSampleVoyage(const char *name, double duration_s, const std::function<void(sim::Scenario &)> &edit)
{
	const std::string yaml = readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/sample-voyage.yaml");
	sim::Scenario s;
	std::vector<ConfigError> errors;
	EXPECT_EQ(sim::loadScenarioString(yaml, name, s, errors), 0);
	if (edit)
		edit(s);
	const std::string out = "/tmp/bb-pipeline-" + std::string(name) + "-" + std::to_string(getpid()) + ".mcap";
	sim::SimOptions o;
	o.out_path = out;
	o.scenario_text = yaml;
	o.render = false;
	o.duration_s = duration_s;
	sim::SimStats st;
	std::ostringstream log;
	EXPECT_EQ(sim::runSimulation(s, o, &st, log), 0) << log.str();
	return out;
}

// A simulated recording through the production path (the recorded
// config, the one RecordingRouter, Pipeline::input); the simulator wrote
// no pictures, so at each of the camera's truth records the test draws a
// blank frame at that time, as a box without a camera does on its clock.
struct Voyage {
	Config cfg;

	bool open(mcap::Reader &reader)
	{
		std::string why;
		EXPECT_EQ(ingest::recordedConfig(reader.metadata(), &cfg, &why), 0) << why;
		return true;
	}
	// each(t_ns) after every blank frame drawn; fed(t_ns) after every
	// input fed, at its time.
	int run(mcap::Reader &reader, pipeline::Pipeline &p, const std::function<void(uint64_t)> &each,
		const std::function<void(uint64_t)> &fed = {})
	{
		ingest::RecordingRouter router(cfg);
		pipeline::ReplayHooks hooks;
		hooks.after = [&](const mcap::Message &m, const ingest::RawInput *in) {
			if (in) {
				if (fed)
					fed(in->t_ns);
				return;
			}
			const auto ch = reader.channels().find(m.channel_id);
			if (ch == reader.channels().end() || ch->second.topic.rfind("/truth/camera/", 0) != 0)
				return;
			sim::TruthCamera c{};
			if (!sim::unpackTruth(m.data.data(), m.data.size(), 0, &c))
				return;
			ingest::RawInput blank;
			blank.kind = ingest::InputKind::kBlankFrame;
			blank.t_ns = c.t_mono_ns;
			EXPECT_EQ(p.input(blank), 0);
			each(c.t_mono_ns);
		};
		const int ret = pipeline::replayRecording(reader, p, router, hooks);
		p.flush();
		return ret;
	}
};

// A simulated recording ready for the box's path: open, its recorded
// config read, and a pipeline drawing into a stub renderer (r).
struct VoyageReplay {
	mcap::Reader reader;
	Voyage voyage;
	StubRenderer *r = nullptr;
	std::unique_ptr<pipeline::Pipeline> p;

	bool open(const std::string &path)
	{
		if (reader.open(path) != 0 || !voyage.open(reader))
			return false;
		auto stub = std::make_unique<StubRenderer>();
		r = stub.get();
		p = std::make_unique<pipeline::Pipeline>(voyage.cfg, std::move(stub));
		return true;
	}
	int run(const std::function<void(uint64_t)> &each) { return voyage.run(reader, *p, each); }
};

} // namespace bb
