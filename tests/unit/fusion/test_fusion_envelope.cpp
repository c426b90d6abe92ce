// SPDX-License-Identifier: MIT
// Cells of the operating envelope (config/scenarios/envelope/cells.yaml)
// that once broke the filter, each run once through the box's replay path
// (the full table over seeds is `make envelope`, docs/FUSION.md), and the
// cells file itself.
#include "fusion_sim_util.h"

#include <bb/eval/envelope.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using bb::eval::EnvelopeCell;
using bb::eval::EnvelopeSpec;
using bb::eval::FusionReplayResult;

const std::string kCells = std::string(BB_SOURCE_DIR) + "/config/scenarios/envelope/cells.yaml";
const std::string kLeverArm = std::string(BB_SOURCE_DIR) + "/config/scenarios/envelope/lever-arm.yaml";

EnvelopeCell cell(const std::string &name, const std::string &file = kCells)
{
	EnvelopeSpec spec;
	std::vector<std::string> errors;
	EXPECT_EQ(bb::eval::loadEnvelope(file, &spec, &errors), 0) << (errors.empty() ? "" : errors[0]);
	for (const EnvelopeCell &c : spec.cells)
		if (c.name == name)
			return c;
	ADD_FAILURE() << "no cell " << name;
	return {};
}

FusionReplayResult run(const EnvelopeCell &c, int seed_index = 0)
{
	FusionReplayResult r;
	std::string why;
	const std::string tmp = "/tmp/bb-test-envelope-" + std::to_string(getpid()) + ".mcap";
	EXPECT_EQ(bb::eval::runEnvelopeCell(c, seed_index, tmp, &r, &why), 0) << why;
	return r;
}

double maxAbsAfter(const FusionReplayResult &r, double from_s, double bb::eval::FusionErrorSample::*m)
{
	double v = 0;
	for (const auto &x : r.series)
		if (x.t_s >= from_s)
			v = std::max(v, std::fabs(x.*m));
	return v;
}

// Share of samples from from_s on whose error is outside 3 sigma.
double outside3Sigma(const FusionReplayResult &r, double from_s, double bb::eval::FusionErrorSample::*err,
		     double bb::eval::FusionErrorSample::*sig)
{
	size_t n = 0, out = 0;
	for (const auto &x : r.series)
		if (x.t_s >= from_s) {
			n++;
			out += std::fabs(x.*err) > 3 * (x.*sig);
		}
	return n ? (double)out / n : 1.0;
}

// Each attitude axis outside 3 sigma in at most 1 % of the samples from 10 s on.
void expectHonestAttitude(const FusionReplayResult &r)
{
	ASSERT_GT(r.series.size(), 2000u);
	using S = bb::eval::FusionErrorSample;
	EXPECT_LE(outside3Sigma(r, 10, &S::err_roll_deg, &S::sig_roll_deg), 0.01);
	EXPECT_LE(outside3Sigma(r, 10, &S::err_pitch_deg, &S::sig_pitch_deg), 0.01);
	EXPECT_LE(outside3Sigma(r, 10, &S::err_heading_deg, &S::sig_heading_deg), 0.01);
}

// The antenna 60 m forward of and 24 m above the IMU, a straight line in
// calm water: nothing makes roll observable beyond the accelerometers. The
// position taken from the first fix was not correlated with the attitude
// through the lever arm, so the next fixes "measured" roll to 0.3 degrees;
// it was 0.9 degrees off, outside 3 sigma in 24 % of samples (this seed).
TEST(Envelope, LeverArmInventsNoAttitude)
{
	const FusionReplayResult r = run(cell("lever-base", kLeverArm));
	expectHonestAttitude(r);
}

// Rolling 10 degrees in 6 s (10.5 degrees/s at the zero crossing): the
// mechanization integrated each sample period with the end reading, half a
// period late, and the roll error followed the roll rate at 2.5 ms times it,
// outside 3 sigma in 68 % of samples (this seed).
TEST(Envelope, SeawayRollIsHonest)
{
	const FusionReplayResult r = run(cell("roll10-6s"));
	expectHonestAttitude(r);
}

// IMU set 2 (1e-4 rad/s/rtHz: 1.4e-3 rad/s per sample at 200 Hz) with the
// antenna 60 m from the IMU: the lever arm's velocity was read from one gyro
// sample, whose noise was then in both the innovation and H, and pitch came
// out 0.3-0.4 degrees low on every seed, (err/sigma)^2 about 7 on average
// (a consistent filter: 1). Now from the rate around the fix's time.
TEST(Envelope, LeverArmVelocityKeepsPitchHonest)
{
	const EnvelopeCell c = cell("imu-set2");
	double z2 = 0;
	size_t n = 0;
	for (int seed = 0; seed < 4; seed++) {
		const FusionReplayResult r = run(c, seed);
		for (const auto &x : r.series)
			if (x.t_s >= 60) {
				z2 += (x.err_pitch_deg / x.sig_pitch_deg) * (x.err_pitch_deg / x.sig_pitch_deg);
				n++;
			}
	}
	ASSERT_GT(n, 5000u);
	EXPECT_LE(z2 / n, 2.0);
}

// A 3 s IMU gap (and one of 0.5 s): the filter integrates across it with
// readings interpolated between the samples on either side, and the ship
// rolled meanwhile. Without the covariance growing by the ship's recent
// motion (MotionSpread) the roll came out 0.4 degrees off with a sigma of
// 0.004: outside 3 sigma in 36 % of samples over 10 seeds.
TEST(Envelope, ImuGapGrowsTheCovariance)
{
	const FusionReplayResult r = run(cell("imu-gaps"));
	expectHonestAttitude(r);
}

// A heading sensor frozen for 30 s in a turn: the freeze was looked for in
// the filter's heading, which the frozen readings it fused held back; it
// went undetected and the heading ended 2.4 degrees off with a sigma of
// 0.05 (heading outside 3 sigma in 49 % of samples over 10 seeds); then,
// waiting the full 2 s of freeze_s at 10 Hz, 1.3 % over 30 seeds.
TEST(Envelope, HeadingFrozenInATurnIsDetected)
{
	const FusionReplayResult r = run(cell("heading-frozen"));
	EXPECT_GT(r.status.heading.frozen, 200u);
	expectHonestAttitude(r);
}

// The receiver jumps 60 m east for 20 s: rejected for 10 s, then the filter
// resets to it. It used to reset with the receiver's own 1 m sigma, 56 m off
// (position NEES 325 over 10 seeds); the reset position is now as uncertain
// as the disagreement. Still not honest afterwards (docs/FUSION.md, 6a): the
// GNSS error state is Gauss-Markov, a held jump is not, and its sigma
// shrinks to 3.6 m within 8 s while the error stays 56 m.
TEST(Envelope, AJumpedReceiverIsSuspectNotFollowed)
{
	// 60 m east for 20 s: once reset to after reset_after_s (position NEES
	// 325, then 20.7 with the disagreement in the reset's covariance); now
	// the fixes part from the inertial coast, GNSS is SUSPECT, nothing is
	// reset to, and the position stays the inertial one, honestly.
	const FusionReplayResult r = run(cell("gnss-jump"));
	EXPECT_GE(r.status.gnss_suspect_events, 1u);
	EXPECT_EQ(r.status.gnss_resets, 0u);
	double e_max = 0, nees = 0;
	size_t n = 0;
	for (const auto &x : r.series)
		if (x.t_s >= 100 && x.t_s < 160) {
			e_max = std::max(e_max, std::hypot(x.err_n_m, x.err_e_m));
			nees += x.nees_pos;
			n++;
		}
	ASSERT_GT(n, 500u);
	// This seed's receiver is 1.1 m off with 0.8 m of sigma before the
	// jump already (NEES 4.6 at 100 s); over 6 seeds the cell's mean is 3.8.
	EXPECT_LT(e_max, 6.0);
	EXPECT_LE(nees / n, 12.0);
}

TEST(Envelope, ASpooferWalkingTheFixIsCaught)
{
	// 1 m/s north, built up over 20 s, position and velocity consistent:
	// every fix passes the filter's own gate; the coast catches the walk
	// within seconds and the filter goes on inertially, inside its 3 sigma,
	// instead of tilting to follow (roll 69 % outside 3 sigma before).
	const FusionReplayResult r = run(cell("gnss-drift-1mps"));
	EXPECT_GE(r.status.gnss_suspect_events, 1u);
	EXPECT_LT(outside3Sigma(r, 60, &bb::eval::FusionErrorSample::err_n_m, &bb::eval::FusionErrorSample::sig_n_m), 0.01);
	EXPECT_LT(outside3Sigma(r, 60, &bb::eval::FusionErrorSample::err_roll_deg, &bb::eval::FusionErrorSample::sig_roll_deg),
		  0.05);
	EXPECT_LT(maxAbsAfter(r, 80, &bb::eval::FusionErrorSample::err_roll_deg), 0.1);
}

// Marine aiding: a 90 s GNSS outage at 10 kn on the set-2 IMU drifts to
// 206 m inertial-only (gnss-outage-90s, worst of 30 seeds). With a speed
// log (1 % scale error), a current of 1.5 kn across the track that GNSS and
// the log estimate beforehand, and the hull's speed across its heading
// taken as zero, it must end within 15 m (the target) and inside
// 3 sigma. (Without the current state, the 0.77 m/s across the track would
// be read as the hull slipping: 69 m in 90 s.)
TEST(Envelope, SpeedLogBoundsAGnssOutage)
{
	const EnvelopeCell c = cell("gnss-outage-90s-log");
	for (int seed = 0; seed < 3; seed++) {
		const FusionReplayResult r = run(c, seed);
		EXPECT_GT(r.status.water.fused, 200u) << "seed " << seed;
		EXPECT_EQ(r.status.water.rejected, 0u) << "seed " << seed;
		bool seen = false;
		for (const auto &x : r.series)
			if (std::fabs(x.t_s - 150.0) < 0.05) {
				seen = true;
				const double e = std::hypot(x.err_n_m, x.err_e_m), sig = std::hypot(x.sig_n_m, x.sig_e_m);
				EXPECT_LT(e, 15.0) << "seed " << seed;
				EXPECT_LT(e, 3 * sig) << "seed " << seed;
			}
		EXPECT_TRUE(seen);
		expectHonestAttitude(r);
	}
}

// A gyrocompass's ROT observes the gyro bias about the vertical between its
// 1 Hz headings: on the set-2 IMU the heading is 0.166 degrees RMS without
// it and 0.134 with it (30 seeds, docs/FUSION.md 5b). One seed each way:
// ROT fused, none rejected, the heading honest and no worse.
TEST(Envelope, RateOfTurnSharpensASlowGyrocompass)
{
	const FusionReplayResult with = run(cell("gyro-hdt-1hz-rot")), without = run(cell("gyro-hdt-1hz-set2"));
	EXPECT_GT(with.status.rot.fused, 200u);
	EXPECT_EQ(with.status.rot.rejected, 0u);
	EXPECT_EQ(without.status.rot.received, 0u);
	expectHonestAttitude(with);
	auto rms = [](const FusionReplayResult &r) {
		double s = 0;
		size_t n = 0;
		for (const auto &x : r.series)
			if (x.t_s >= 60) {
				s += x.err_heading_deg * x.err_heading_deg;
				n++;
			}
		return std::sqrt(s / std::max<size_t>(n, 1));
	};
	std::printf("heading RMS after 60 s: %.3f deg with ROT, %.3f without\n", rms(with), rms(without));
	EXPECT_LT(rms(with), rms(without));
}

// NMEA 0183's standard line: a 1 Hz epoch of five sentences takes 0.6 s
// at 4800 Bd. With the fixed 400 ms horizon every fix was late and the
// filter ran inertial-only, 9 km off after 10 minutes.
TEST(Envelope, GnssAt4800BdOneHertzIsFused)
{
	const FusionReplayResult r = run(cell("gnss-1hz-4800"));
	const uint64_t valid = r.status.gnss.received - r.status.gnss.invalid;
	ASSERT_GT(valid, 200u);
	EXPECT_GE((double)r.status.gnss.fused / valid, 0.99) << r.status.gnss.fused << " of " << valid;
	EXPECT_EQ(r.status.gnss.late, 0u);
	EXPECT_LT(maxAbsAfter(r, 30, &bb::eval::FusionErrorSample::err_n_m), 5.0);
	EXPECT_LT(maxAbsAfter(r, 30, &bb::eval::FusionErrorSample::err_e_m), 5.0);
}

// An IMU tilted 30 degrees about x and 20 about z in the ship. The filter
// started with the chip-to-body rotation transposed, which is the same
// matrix only for chips along the ship's axes: this one began 60 degrees
// off in roll and never recovered.
TEST(Envelope, TiltedImuAligns)
{
	const FusionReplayResult r = run(cell("imu-tilted"));
	ASSERT_FALSE(r.series.empty());
	EXPECT_LT(maxAbsAfter(r, 5, &bb::eval::FusionErrorSample::err_roll_deg), 2.0);
	EXPECT_LT(maxAbsAfter(r, 5, &bb::eval::FusionErrorSample::err_pitch_deg), 2.0);
	EXPECT_LT(maxAbsAfter(r, 30, &bb::eval::FusionErrorSample::err_heading_deg), 1.0);
	// Before: 3 of 1200 fixes fused, the rest rejected.
	EXPECT_GE((double)r.status.gnss.fused / (r.status.gnss.received - r.status.gnss.invalid), 0.98);
}

// Buoys float: they are drawn on the estimated sea surface, so the GNSS
// height error (metres) cancels between camera and sea. On the sample
// voyage they were 8.5 px RMS, 25 px max when drawn from ellipsoidal
// heights; the target is 4 / 12, and the 2 km point 2 px.
TEST(Envelope, SampleVoyageBuoysRegister)
{
	const std::string yaml = bb::test::readText(std::string(BB_SOURCE_DIR) + "/config/scenarios/sample-voyage.yaml");
	const FusionReplayResult r = bb::test::runVoyageYaml(yaml, "sample-voyage");
	std::vector<double> px, px2;
	for (const auto &g : r.registration)
		if (g.t_s >= 60)
			px.push_back(g.err_px);
	for (const auto &x : r.series)
		if (x.t_s >= 60 && std::isfinite(x.pix_2km))
			px2.push_back(x.pix_2km);
	ASSERT_GT(px.size(), 1000u);
	const bb::eval::ErrorStats b = bb::eval::errorStats(px), k = bb::eval::errorStats(px2);
	std::printf("buoys in view after 60 s: %.2f px RMS, %.2f max (%zu); 2 km: %.2f RMS, %.2f max\n", b.rms, b.max,
		    b.n, k.rms, k.max);
	EXPECT_LE(b.rms, 4.0);
	EXPECT_LE(b.max, 12.0);
	EXPECT_LE(k.rms, 2.0);
}

std::string writeTemp(const std::string &name, const std::string &text)
{
	const std::string p = "/tmp/bb-test-envelope-" + std::to_string(getpid()) + "-" + name;
	std::ofstream(p) << text;
	return p;
}

TEST(EnvelopeCells, MapsMergeListsReplace)
{
	const std::string base = writeTemp("base.yaml", "version: 1\nname: b\nimu: {noise: set1, odr_hz: 200}\n"
							"gnss: {outages: [{start_s: 1, duration_s: 2}]}\n");
	const std::string cells = writeTemp("cells.yaml", "base: " + base.substr(base.rfind('/') + 1) +
							      "\nseeds: 3\ncells:\n  - name: a\n    what: x\n"
							      "    scenario: {imu: {noise: set2}, gnss: {outages: []}}\n");
	EnvelopeSpec spec;
	std::vector<std::string> errors;
	ASSERT_EQ(bb::eval::loadEnvelope(cells, &spec, &errors), 0) << (errors.empty() ? "" : errors[0]);
	ASSERT_EQ(spec.cells.size(), 1u);
	EXPECT_EQ(spec.seeds, 3);
	const std::string &y = spec.cells[0].scenario_yaml;
	EXPECT_NE(y.find("noise: set2"), std::string::npos) << y;
	EXPECT_NE(y.find("odr_hz: 200"), std::string::npos) << y; // kept from the base
	EXPECT_EQ(y.find("start_s"), std::string::npos) << y;     // the list was replaced
	EXPECT_NE(y.find("name: a"), std::string::npos) << y;
	unlink(base.c_str());
	unlink(cells.c_str());
}

TEST(EnvelopeCells, ErrorsNameFileAndLine)
{
	const std::string cells = writeTemp("bad.yaml", "base: nowhere.yaml\ncells:\n  - what: no name\n");
	EnvelopeSpec spec;
	std::vector<std::string> errors;
	EXPECT_EQ(bb::eval::loadEnvelope(cells, &spec, &errors), -EINVAL);
	ASSERT_FALSE(errors.empty());
	EXPECT_NE(errors[0].find("nowhere.yaml"), std::string::npos) << errors[0];
	unlink(cells.c_str());
}

TEST(EnvelopeCells, NeesBoundsOfTenRuns)
{
	// chi-square(30) / 10: 16.79 / 10 and 46.98 / 10.
	double lo, hi;
	bb::eval::neesBounds(3, 10, &lo, &hi);
	EXPECT_NEAR(lo, 1.679, 0.01);
	EXPECT_NEAR(hi, 4.698, 0.01);
}

} // namespace
