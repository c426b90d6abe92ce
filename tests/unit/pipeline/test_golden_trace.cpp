// SPDX-License-Identifier: MIT
// The complete text golden of what the box computes on a short
// deterministic voyage (the sample voyage's first 30 s, simulated in the
// test): the fusion output every 100 ms (pose, velocity, attitude, biases
// and their sigmas, 4 significant digits) and the composed draw list of
// the first frame of every 5 s (0.1 px). Any change to the filter, the overlay or the
// input path that moves a number shows up here as a diff to review.
//
// The compare is by token: words must be equal, numbers may differ by two
// units of the golden's last printed digit, so that x86-64 and aarch64
// (which contracts a*b+c into FMA) agree while a real change does not pass.
// Regenerate only with `make update-golden` (BB_UPDATE_GOLDEN=1), then
// review `git diff tests/replay/golden/pipeline_trace.txt` before committing.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion.h>

#include "voyage_util.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace bb;

namespace {

const char *kGolden = BB_SOURCE_DIR "/tests/replay/golden/pipeline_trace.txt";

// 4 significant digits, trailing zeros kept (they say the precision); a
// value below 5e-5 in the units printed is 0 (noise around zero is not a
// digit of the trace).
std::string sig4(double x)
{
	char b[32];
	if (!std::isfinite(x))
		return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
	if (std::fabs(x) < 5e-5)
		return "0.000";
	std::snprintf(b, sizeof b, "%#.4g", x);
	return b;
}

std::string px(float v)
{
	char b[32];
	std::snprintf(b, sizeof b, "%.1f", (double)v);
	return std::string(b) == "-0.0" ? "0.0" : b;
}

std::string rgba(const overlay::Rgba &c)
{
	char b[64];
	std::snprintf(b, sizeof b, "rgba=%.3f,%.3f,%.3f,%.3f", c.r, c.g, c.b, c.a);
	return b;
}

std::string points(const std::vector<overlay::Vec2> &p)
{
	std::string s;
	for (const overlay::Vec2 &v : p)
		s += " " + px(v.x) + " " + px(v.y);
	return s;
}

// Ship position in metres north, east, down of the first valid pose.
struct Origin {
	bool set = false;
	Eigen::Vector3d p_e_m;
	Eigen::Matrix3d R_e_n;
};

void tracePose(std::ostream &o, uint64_t t0_ns, uint64_t t_ns, const fusion::Fusion &f, Origin *origin)
{
	const fusion::PoseEstimate e = f.poseAt(t_ns);
	char t[32];
	std::snprintf(t, sizeof t, "%.1f", (double)(t_ns - t0_ns) / 1e9);
	o << "pose t=" << t << " " << fusion::modeName(e.mode);
	if (!e.valid) {
		o << " invalid\n";
		return;
	}
	if (!origin->set) {
		const Geodetic g = ecefToGeodetic(e.p_e_es_m);
		origin->R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
		origin->p_e_m = e.p_e_es_m;
		origin->set = true;
	}
	const Eigen::Vector3d ned = origin->R_e_n.transpose() * (e.p_e_es_m - origin->p_e_m);
	const Eigen::Vector3d v_n = origin->R_e_n.transpose() * e.v_e_es_m_s;
	o << " ned_m " << sig4(ned.x()) << " " << sig4(ned.y()) << " " << sig4(ned.z());
	o << " v_ned_m_s " << sig4(v_n.x()) << " " << sig4(v_n.y()) << " " << sig4(v_n.z());
	o << " rph_deg " << sig4(e.roll_deg) << " " << sig4(e.pitch_deg) << " " << sig4(e.heading_deg);
	o << " s_att_deg " << sig4(e.sigma_att_ned_deg.x()) << " " << sig4(e.sigma_att_ned_deg.y()) << " "
	  << sig4(e.sigma_att_ned_deg.z());
	o << " s_pos_m " << sig4(e.sigma_pos_ned_m.x()) << " " << sig4(e.sigma_pos_ned_m.y()) << " "
	  << sig4(e.sigma_pos_ned_m.z());
	// The filter's bias estimates (chip axes) and their sigmas, at its
	// own (delayed) time: mg and deg/h, the units of a datasheet.
	const fusion::NavState &x = f.state();
	const fusion::Covariance &P = f.covariance();
	const double mg = 1000.0 / 9.80665, dph = 180.0 / M_PI * 3600.0;
	o << " b_a_mg";
	for (int k = 0; k < 3; k++)
		o << " " << sig4(x.b_a_m_s2(k) * mg);
	o << " b_g_dph";
	for (int k = 0; k < 3; k++)
		o << " " << sig4(x.b_g_rad_s(k) * dph);
	o << " s_b_a_mg";
	for (int k = 0; k < 3; k++)
		o << " " << sig4(std::sqrt(std::max(P(fusion::kBa + k, fusion::kBa + k), 0.0)) * mg);
	o << " s_b_g_dph";
	for (int k = 0; k < 3; k++)
		o << " " << sig4(std::sqrt(std::max(P(fusion::kBg + k, fusion::kBg + k), 0.0)) * dph);
	o << "\n";
}

void traceDrawList(std::ostream &o, uint64_t t0_ns, uint64_t t_ns, const overlay::DrawList &l)
{
	char t[32];
	std::snprintf(t, sizeof t, "%.3f", (double)(t_ns - t0_ns) / 1e9);
	o << "frame t=" << t << " insets " << l.insets.size() << " fills " << l.fills.size() << " lines "
	  << l.lines.size() << " texts " << l.texts.size() << "\n";
	for (const overlay::Inset &i : l.insets)
		o << "  inset src " << px(i.src_x) << " " << px(i.src_y) << " " << px(i.src_w) << " " << px(i.src_h)
		  << " dst " << px(i.dst_x) << " " << px(i.dst_y) << " " << px(i.dst_w) << " " << px(i.dst_h) << " "
		  << rgba(i.border) << " w=" << px(i.border_px) << "\n";
	for (const overlay::Polygon &p : l.fills)
		o << "  fill " << rgba(p.colour) << " n=" << p.points.size() << points(p.points) << "\n";
	for (const overlay::Polyline &p : l.lines)
		o << "  line " << rgba(p.colour) << " w=" << px(p.width_px) << (p.closed ? " closed" : " open")
		  << " n=" << p.points.size() << points(p.points) << "\n";
	for (const overlay::Text &x : l.texts) {
		std::string s = x.utf8;
		for (char &c : s)
			if (c == '\n')
				c = '|';
		o << "  text \"" << s << "\" at " << px(x.pos.x) << " " << px(x.pos.y) << " anchor=" << (int)x.anchor
		  << " size=" << px(x.size_px) << " " << rgba(x.colour) << " bg " << rgba(x.background)
		  << (x.bold ? " bold" : "") << "\n";
	}
}

std::string makeTrace()
{
	const std::string rec = simulateSampleVoyage("golden", 30, {});
	mcap::Reader reader;
	EXPECT_EQ(reader.open(rec), 0);
	Voyage voyage;
	voyage.open(reader);
	auto stub = std::make_unique<StubRenderer>();
	StubRenderer *r = stub.get();
	pipeline::Pipeline p(voyage.cfg, std::move(stub));
	std::ostringstream o;
	o << "# bridgebox golden trace: config/scenarios/sample-voyage.yaml, first 30 s, through the\n"
	     "# recorded config, RecordingRouter and Pipeline::input (tests/unit/pipeline/test_golden_trace.cpp)\n";
	uint64_t t0 = 0, next_pose = 0;
	Origin origin;
	uint64_t next_list = 0;
	// Poses on the input clock: every 100 ms boundary the inputs have passed.
	auto onInput = [&](uint64_t t_ns) {
		if (t0 == 0) {
			t0 = t_ns - t_ns % 100000000u;
			next_pose = t0 + 100000000u;
		}
		while (t_ns >= next_pose) {
			tracePose(o, t0, next_pose, p.fusion(), &origin);
			next_pose += 100000000u;
		}
	};
	EXPECT_EQ(voyage.run(reader, p, [&](uint64_t t_ns) {
		onInput(t_ns);
		if (t_ns >= next_list && !r->lists.empty()) {
			traceDrawList(o, t0, t_ns, r->lists.back());
			next_list = t0 + ((t_ns - t0) / 5000000000u + 1) * 5000000000u;
		}
		r->lists.clear();
	}, onInput), 0);
	unlink(rec.c_str());
	return o.str();
}

// Two units of the last digit the golden printed ("12.34" -> 0.02,
// "1.234e-03" -> 2e-6), never below 1e-4.
double tolerance(const std::string &g)
{
	const size_t e = g.find_first_of("eE");
	const std::string mant = g.substr(0, e);
	const size_t dot = mant.find('.');
	const int decimals = dot == std::string::npos ? 0 : (int)(mant.size() - dot - 1);
	const int exp10 = e == std::string::npos ? 0 : std::atoi(g.c_str() + e + 1);
	return std::max(2.0 * std::pow(10.0, exp10 - decimals), 1e-4);
}

bool isNumber(const std::string &s, double *v)
{
	char *end = nullptr;
	*v = std::strtod(s.c_str(), &end);
	return !s.empty() && end == s.c_str() + s.size();
}

// Token compare, line by line; "" when they agree, else the first
// disagreement with its line number.
std::string compareTraces(const std::string &golden, const std::string &actual)
{
	std::istringstream g(golden), a(actual);
	std::string gl, al;
	for (int line = 1;; line++) {
		const bool gok = (bool)std::getline(g, gl), aok = (bool)std::getline(a, al);
		if (!gok && !aok)
			return "";
		if (gok != aok)
			return "line " + std::to_string(line) + ": " + (gok ? "missing: " + gl : "extra: " + al);
		std::istringstream gt(gl), at(al);
		std::string x, y;
		while (true) {
			const bool gx = (bool)(gt >> x), ay = (bool)(at >> y);
			if (!gx && !ay)
				break;
			double vx, vy;
			const bool same = gx && ay &&
					  (x == y || (isNumber(x, &vx) && isNumber(y, &vy) && std::fabs(vx - vy) <= tolerance(x)));
			if (!same)
				return "line " + std::to_string(line) + ": '" + (gx ? x : "") + "' became '" + (ay ? y : "") +
				       "'\n  golden: " + gl + "\n  actual: " + al;
		}
	}
}

} // namespace

TEST(GoldenTrace, CompareIsTolerantOfTheLastDigitOnly)
{
	EXPECT_EQ(compareTraces("pose 12.34 a", "pose 12.35 a"), "");
	EXPECT_EQ(compareTraces("pose 12.34 a", "pose 12.36 a"), "");
	EXPECT_NE(compareTraces("pose 12.34 a", "pose 12.37 a"), "");
	EXPECT_NE(compareTraces("pose 12.34 a", "pose 12.34 b"), "");
	EXPECT_NE(compareTraces("pose 1.234e+03", "pose 1.238e+03"), "");
	EXPECT_EQ(compareTraces("pose 1.234e+03", "pose 1.236e+03"), "");
	EXPECT_EQ(compareTraces("pose 1.234e-06", "pose -5.000e-05"), ""); // below the 1e-4 floor
	EXPECT_NE(compareTraces("a\nb", "a"), "");
	EXPECT_NE(compareTraces("a 1.0", "a 1.0 2.0"), "");
}

TEST(GoldenTrace, SampleVoyageMatchesTheCommittedTrace)
{
	const std::string actual = makeTrace();
	ASSERT_GT(actual.size(), 1000u);
	if (const char *u = std::getenv("BB_UPDATE_GOLDEN"); u && std::string(u) == "1") {
		std::ofstream(kGolden) << actual;
		std::printf("wrote %s: review git diff before committing\n", kGolden);
		return;
	}
	const std::string golden = readText(kGolden);
	ASSERT_FALSE(golden.empty()) << kGolden << " missing: make update-golden, review, commit";
	const std::string diff = compareTraces(golden, actual);
	if (!diff.empty()) {
		const std::string out = std::string(BB_BINARY_DIR) + "/pipeline_trace.actual.txt";
		std::ofstream(out) << actual;
		FAIL() << diff << "\nthe whole trace is in " << out
		       << "; if the change is meant: make update-golden, review the diff, commit with a reason";
	}
}
