// SPDX-License-Identifier: MIT
// Simulated voyages for the fusion tests: a scenario in, the filter's errors
// against the truth out (the same path as `bridgebox replay --report`).
#pragma once

#include <bb/eval/fusion_eval.h>
#include <bb/log/mcap_reader.h>

#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace bb::test {

inline std::string readText(const std::string &path)
{
	std::ifstream f(path);
	std::stringstream ss;
	ss << f.rdbuf();
	return ss.str();
}

// A voyage at Paranagua as config/scenarios/paranagua-sim.yaml (set 1),
// without cameras; `extra` is spliced into the sensor sections by key.
struct VoyageSpec {
	int seed = 6;
	double duration_s = 300;
	std::string imu_noise = "set1";
	bool imu_enabled = true;
	double gnss_sigma_m = 1.0, gnss_velocity_sigma_m_s = 0.1;
	double heading_sigma_deg = 1.0, heading_rate_hz = 10;
	std::string route = "    - {east_m: -200, north_m: 592.3, speed_kn: 12}\n"
			    "    - {east_m: 4200, north_m: 592.3, speed_kn: 12}\n";
	std::string imu_extra, gnss_extra, heading_extra;
};

inline std::string voyageYaml(const VoyageSpec &v)
{
	std::ostringstream y;
	y << "version: 1\nname: fusion-test\nseed: " << v.seed << "\nduration_s: " << v.duration_s
	  << "\nstart_utc: \"2021-09-15T14:00:00Z\"\norigin: [-25.4927988057, -48.4887732250436, 0.0]\n"
	  << "own_ship:\n  length_m: 330\n  beam_m: 58\n  draft_m: 13.3\n  route:\n"
	  << v.route
	  << "  motion:\n    roll_deg: [{amplitude: 0.8, period_s: 16}]\n"
	     "    pitch_deg: [{amplitude: 0.3, period_s: 10, phase_deg: 60}]\n"
	     "    heave_m: [{amplitude: 0.3, period_s: 11}]\n    yaw_deg: [{amplitude: 0.2, period_s: 20}]\n"
	  << "imu:\n  enabled: " << (v.imu_enabled ? "true" : "false") << "\n  noise: " << v.imu_noise
	  << "\n  odr_hz: 200\n  p_s_si_m: [42.0, -25.5, 57.51]\n"
	  << v.imu_extra << "gnss:\n  rate_hz: 5\n  horizontal_sigma_m: " << v.gnss_sigma_m
	  << "\n  velocity_sigma_m_s: " << v.gnss_velocity_sigma_m_s << "\n  p_s_sa_m: [42.0, -25.5, 57.51]\n"
	  << v.gnss_extra << "heading:\n  sentence: hdt\n  talker: HE\n  rate_hz: " << v.heading_rate_hz
	  << "\n  sigma_deg: " << v.heading_sigma_deg << "\n"
	  << v.heading_extra << "ais:\n  enabled: false\n";
	return y.str();
}

// seed >= 0 replaces the scenario's seed (another noise realisation).
inline eval::FusionReplayResult runVoyageYaml(const std::string &yaml, const std::string &name, int seed = -1)
{
	sim::Scenario s;
	std::vector<ConfigError> errors;
	EXPECT_EQ(sim::loadScenarioString(yaml, name, s, errors), 0) << (errors.empty() ? "" : errors[0].format());
	if (seed >= 0)
		s.seed = (uint64_t)seed;
	const std::string out = (::testing::TempDir().empty() ? std::string("/tmp/") : ::testing::TempDir()) +
				"bb-fusion-" + name + "-" + std::to_string(getpid()) + ".mcap";
	sim::SimOptions o;
	o.out_path = out;
	o.scenario_text = yaml;
	o.scenario_path = name;
	o.render = false;
	sim::SimStats st;
	std::ostringstream log;
	EXPECT_EQ(sim::runSimulation(s, o, &st, log), 0) << log.str();
	mcap::Reader reader;
	eval::FusionReplayResult r;
	if (reader.open(out) < 0) {
		ADD_FAILURE() << "cannot open " << out;
		return r;
	}
	// The box's own path: the recording through the Pipeline.
	std::string why;
	EXPECT_EQ(eval::evaluateRecording(reader, &r, &why), 0) << why;
	unlink(out.c_str());
	return r;
}

inline eval::FusionReplayResult runVoyage(const VoyageSpec &v, const std::string &name)
{
	return runVoyageYaml(voyageYaml(v), name);
}

// Values of f over the samples with from_s <= t < to_s (finite ones).
inline std::vector<double> values(const eval::FusionReplayResult &r, double from_s, double to_s,
				  const std::function<double(const eval::FusionErrorSample &)> &f)
{
	std::vector<double> v;
	for (const eval::FusionErrorSample &x : r.series)
		if (x.t_s >= from_s && x.t_s < to_s && std::isfinite(f(x)))
			v.push_back(f(x));
	return v;
}

inline double rms(const std::vector<double> &v)
{
	return eval::errorStats(v).rms;
}

inline double maxAbs(const std::vector<double> &v)
{
	return eval::errorStats(v).max;
}

inline double horiz(const eval::FusionErrorSample &x) { return std::hypot(x.err_n_m, x.err_e_m); }

} // namespace bb::test
