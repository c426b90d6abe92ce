// SPDX-License-Identifier: MIT
// bridgebox vision-eval marks: the mark detector and the association on the
// simulator's frames against its truth (docs/VISION.md, "Marks").
//
// Scenes are built directly (no voyage): a camera 15 m above the sea, the
// IALA marks of every colour scheme at ranges 50 m - 3 km, a close pair of
// red cans, ships and a coast, under clear, haze, low sun and night, over
// seeds (sea state, sun, positions) and three instants (waves, flashes).
#include <bb/eval/doc_section.h>
#include <bb/eval/vision_eval.h>

#include <bb/sim/aid_appearance.h>
#include <bb/sim/frame_renderer.h>
#include <bb/sim/world_scene.h>
#include <bb/vision/marks.h>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <getopt.h>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace bb::eval {

namespace {

using sim::Aid;
using sim::Visibility;
using vision::MarkColour;
using vision::MarkDetection;

constexpr double kRangeBins_m[] = {50, 150, 400, 1000, 2000, 3000.01};
constexpr int kBins = 5;
constexpr int kConditions = 4;
const char *const kConditionNames[kConditions] = {"clear", "haze 2.5 km", "low sun", "night"};
constexpr double kCameraHeight_m = 15;

struct MarkKind {
	sim::IalaCategory category;
	MarkColour colour;
	const char *light; // its light character
};

const MarkKind kKinds[] = {
	{sim::IalaCategory::kPort, MarkColour::kRed, "Fl R 4s"},
	{sim::IalaCategory::kStarboard, MarkColour::kGreen, "Fl G 4s"},
	{sim::IalaCategory::kNorth, MarkColour::kBlackYellow, "Q"},
	{sim::IalaCategory::kEast, MarkColour::kBlackYellow, "F W"},
	{sim::IalaCategory::kSouth, MarkColour::kBlackYellow, "Q(6)+LFl 15s"},
	{sim::IalaCategory::kWest, MarkColour::kBlackYellow, "F W"},
	{sim::IalaCategory::kIsolatedDanger, MarkColour::kBlackRed, "Fl(2) 5s"},
	{sim::IalaCategory::kSafeWater, MarkColour::kRedWhite, "Iso W 4s"},
	{sim::IalaCategory::kSpecial, MarkColour::kYellow, "F Y"},
};

struct Placed {
	Aid aid;
	MarkColour colour;
	bool pair = false; // one of the close pair
};

struct Frame {
	sim::Scene scene;
	std::vector<Placed> marks;
};

Eigen::Vector3d seaPoint(const sim::Environment &env, double east_m, double north_m)
{
	const double r = env.earth_radius_m;
	return {east_m, north_m, -(r + env.origin_height_m) + std::sqrt(r * r - east_m * east_m - north_m * north_m)};
}

// The camera: 1280 x 720, 60 degrees across, looking north, 1 degree down.
sim::CameraModel evalCamera()
{
	sim::CameraModel c;
	c.fx = c.fy = 640 / std::tan(30 * M_PI / 180);
	c.cx = 639.5;
	c.cy = 359.5;
	return c;
}

sim::CameraPose evalPose(double pitch_rad)
{
	sim::CameraPose pose;
	const double sp = std::sin(pitch_rad), cp = std::cos(pitch_rad);
	const Eigen::Vector3d z(0, cp, -sp), x(1, 0, 0);
	pose.R_w_c.col(0) = x;
	pose.R_w_c.col(1) = z.cross(x);
	pose.R_w_c.col(2) = z;
	pose.p_w_wc = Eigen::Vector3d(0, 0, kCameraHeight_m);
	return pose;
}

Frame buildScene(int condition, int seed)
{
	std::mt19937_64 rng(0x6d61726b73ull + 7919ull * seed + condition);
	std::uniform_real_distribution<double> uni(0, 1);
	Frame f;
	sim::Scene &s = f.scene;
	s.camera = evalCamera();
	s.env.condition = (Visibility)condition;
	s.env.seed = 1 + seed;
	s.env.wave_height_m = (float)(0.2 + 1.6 * uni(rng));
	s.env.wave_direction_rad = 2 * M_PI * uni(rng);
	s.env.visibility_m = condition == 1 ? 2500 : 20000;
	const double sun_az = condition == 2 ? (uni(rng) - 0.5) * 0.6 : M_PI + (uni(rng) - 0.5) * 2.5;
	const double sun_el = condition == 2 ? 0.07 : 0.4 + 0.6 * uni(rng);
	s.env.sun_dir_w = Eigen::Vector3d(std::sin(sun_az) * std::cos(sun_el), std::cos(sun_az) * std::cos(sun_el),
					  std::sin(sun_el));
	s.pose = evalPose(0.01 + 0.02 * uni(rng));
	// Every kind once, at a log-uniform range, within +-25 degrees.
	uint32_t id = 1;
	for (const MarkKind &k : kKinds) {
		sim::AidSpec spec;
		spec.category = k.category;
		spec.light_character = k.light;
		const double range = 50 * std::pow(3000 / 50.0, uni(rng));
		const double brg = (uni(rng) - 0.5) * 50 * M_PI / 180;
		Placed p{sim::aidAppearance(spec, id++, seaPoint(s.env, range * std::sin(brg), range * std::cos(brg))), k.colour};
		f.marks.push_back(p);
	}
	// A close pair of red cans 8 m apart at 300 - 900 m (association).
	{
		sim::AidSpec spec;
		spec.light_character = "Fl R 3s";
		const double range = 300 + 600 * uni(rng), e = (uni(rng) - 0.5) * 400;
		for (double de : {-4.0, 4.0}) {
			Placed p{sim::aidAppearance(spec, id++, seaPoint(s.env, e + de, range)), MarkColour::kRed, true};
			f.marks.push_back(p);
		}
	}
	for (const Placed &p : f.marks)
		s.aids.push_back(p.aid);
	// Two ships and a coast.
	for (int k = 0; k < 2; k++) {
		sim::Ship ship;
		ship.id = 1001 + k;
		const double range = 600 + 2400 * uni(rng), brg = (uni(rng) - 0.5) * 0.9;
		ship.p_w_m = seaPoint(s.env, range * std::sin(brg), range * std::cos(brg));
		ship.heading_rad = 2 * M_PI * uni(rng);
		ship.length_m = (float)(40 + 160 * uni(rng));
		s.ships.push_back(ship);
	}
	sim::Shore coast;
	const double coast_n = 3500 + 1500 * uni(rng);
	for (double e = -4000; e <= 4000; e += 500)
		coast.p_w_m.push_back(seaPoint(s.env, e, coast_n + 300 * std::sin(e / 900 + seed)));
	coast.height_m = (float)(10 + 30 * uni(rng));
	s.shores.push_back(coast);
	return f;
}

bool lightOn(const sim::Light &l, double t_s)
{
	double period = 0;
	for (float d : l.on_off_s)
		period += d;
	if (period <= 0)
		return true;
	double t = std::fmod(t_s + l.phase_s, period);
	for (size_t i = 0; i < l.on_off_s.size(); i++, t -= l.on_off_s[i - 1])
		if (t < l.on_off_s[i])
			return i % 2 == 0;
	return false;
}

cv::Point2d project(const sim::Scene &s, const Eigen::Vector3d &p_w)
{
	const Eigen::Vector3d c = s.pose.R_w_c.transpose() * (p_w - s.pose.p_w_wc);
	const cv::Matx33d K(s.camera.fx, 0, s.camera.cx, 0, s.camera.fy, s.camera.cy, 0, 0, 1);
	std::vector<cv::Point2d> out;
	cv::projectPoints(std::vector<cv::Point3d>{{c.x(), c.y(), c.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K,
			  std::vector<double>(s.camera.dist.begin(), s.camera.dist.end()), out);
	return out[0];
}

int rangeBin(double r_m)
{
	for (int b = 0; b < kBins; b++)
		if (r_m >= kRangeBins_m[b] && r_m < kRangeBins_m[b + 1])
			return b;
	return -1;
}

struct Figures {
	int eligible[kBins] = {0}, hit[kBins] = {0};
	int frames = 0, false_alarms = 0, fa_on_ships = 0;
	int hits = 0, colour_ok = 0, beyond_3sigma = 0;
	double err2 = 0, err_max = 0;
	double sigma_sum = 0;
	int pairs = 0, wrong_id = 0, ambiguous = 0, pair_targets = 0, pair_right = 0;
};

void evalFrame(int condition, const Frame &f, const sim::Image &img, const sim::IdImage &ids, std::mt19937_64 &rng,
	       Figures *fig)
{
	const sim::Scene &s = f.scene;
	const bool night = condition == 3;
	const std::vector<sim::TruthObject> truth = sim::WorldScene().objectTruth(s, ids.id.data(), ids.width, ids.height);
	std::vector<MarkDetection> det;
	vision::detectMarks(img.rgb.data(), img.width, img.height, {}, {}, &det);
	fig->frames++;

	// Where each mark should be seen: its body, or at night its light
	// when on and bright enough to be drawn.
	struct Want {
		cv::Point2d uv;
		double range_m;
		bool eligible;
	};
	std::vector<Want> want(f.marks.size());
	for (size_t i = 0; i < f.marks.size(); i++) {
		const sim::TruthObject &t = truth[i];
		const Aid &a = f.marks[i].aid;
		want[i] = {{t.u_px, t.v_px}, t.range_m, t.in_view && t.unoccluded && t.rendered_px > 0};
		if (night) {
			const Eigen::Vector3d up = (a.p_w_m - Eigen::Vector3d(0, 0, -s.env.earth_radius_m)).normalized();
			const double d = t.range_m;
			const double b = (a.light.range_m / d) * (a.light.range_m / d) * std::exp(-3.9 * d / s.env.visibility_m);
			want[i].uv = project(s, a.p_w_m + up * a.light.height_m);
			want[i].eligible = t.in_view && a.light.present && lightOn(a.light, s.env.time_s) && b >= 0.1;
		}
	}
	// Each detection to the nearest mark whose want it is near.
	std::vector<int> of_det(det.size(), -1);
	std::vector<int> det_of(f.marks.size(), -1);
	for (size_t j = 0; j < det.size(); j++) {
		const MarkDetection &d = det[j];
		const double tol = std::max(3.0, 0.5 * std::max(d.box_px.width, d.box_px.height) + 1.5);
		double best = tol;
		for (size_t i = 0; i < f.marks.size(); i++) {
			const double e = std::hypot(d.u_px - want[i].uv.x, d.v_px - want[i].uv.y);
			if (e <= best && det_of[i] < 0)
				best = e, of_det[j] = (int)i;
		}
		if (of_det[j] >= 0)
			det_of[of_det[j]] = (int)j;
	}
	for (size_t i = 0; i < f.marks.size(); i++) {
		const int b = rangeBin(want[i].range_m);
		if (!want[i].eligible || b < 0)
			continue;
		fig->eligible[b]++;
		if (det_of[i] < 0)
			continue;
		fig->hit[b]++;
		const MarkDetection &d = det[det_of[i]];
		const double du = d.u_px - want[i].uv.x, dv = d.v_px - want[i].uv.y;
		const double e = std::hypot(du, dv);
		fig->hits++;
		fig->err2 += e * e;
		fig->err_max = std::max(fig->err_max, e);
		fig->sigma_sum += d.sigma_px;
		fig->beyond_3sigma += std::abs(du) > 3 * d.sigma_px || std::abs(dv) > 3 * d.sigma_px;
		fig->colour_ok += night || d.colour == f.marks[i].colour;
	}
	// A ship's box in the id image, grown up by its height (masts and
	// their lights stand above the hull and superstructure).
	std::map<uint32_t, cv::Rect> ship_box;
	for (int y = 0; y < ids.height; y++)
		for (int x = 0; x < ids.width; x++) {
			const uint32_t id = ids.id[(size_t)y * ids.width + x];
			if (id > 1000 && id < 2000)
				ship_box[id] |= cv::Rect(x, y, 1, 1);
		}
	for (size_t j = 0; j < det.size(); j++) {
		if (of_det[j] >= 0)
			continue;
		fig->false_alarms++;
		bool on_ship = false;
		for (const auto &[id, b] : ship_box) {
			const cv::Rect grown(b.x - 3, b.y - b.height - 3, b.width + 6, 2 * b.height + 6);
			on_ship |= grown.contains(cv::Point((int)std::lround(det[j].u_px), (int)std::lround(det[j].v_px)));
		}
		fig->fa_on_ships += on_ship;
	}

	// Association: the charted marks predicted through a pose that is
	// off by a common few pixels (the filter's error) plus a pixel each.
	std::normal_distribution<double> n01(0, 1);
	const double cu = 4 * n01(rng), cv_ = 4 * n01(rng);
	std::vector<vision::MarkTarget> targets;
	for (size_t i = 0; i < f.marks.size(); i++) {
		if (!truth[i].in_view)
			continue;
		vision::MarkTarget t;
		t.id = (int)i;
		t.u_px = (float)(want[i].uv.x + cu + n01(rng));
		t.v_px = (float)(want[i].uv.y + cv_ + n01(rng));
		t.cov_px2[0] = t.cov_px2[2] = 17; // 4^2 + 1
		t.colour = f.marks[i].colour;
		t.range_m = (float)want[i].range_m;
		targets.push_back(t);
	}
	vision::AssociationResult r;
	vision::associate(det, targets, {}, &r);
	fig->ambiguous += r.ambiguous;
	for (const vision::MarkPair &p : r.pairs) {
		fig->pairs++;
		const bool right = of_det[p.detection] == p.target_id;
		fig->wrong_id += !right;
		if (f.marks[p.target_id].pair)
			fig->pair_right += right;
	}
	for (const vision::MarkTarget &t : targets)
		fig->pair_targets += f.marks[t.id].pair && want[t.id].eligible;
}

std::string pct(int a, int b)
{
	if (b == 0)
		return "-";
	char s[32];
	std::snprintf(s, sizeof s, "%.0f %% (%d)", 100.0 * a / b, b);
	return s;
}

std::string markdown(const Figures *fig, int seeds, int instants)
{
	std::ostringstream o;
	char b[256];
	o << "Detection rate per range bin (eligible: in view, unoccluded, with body pixels; at night: the light on and\n"
	     "drawn), in brackets the number of eligible cases; false alarms: detections near no mark (in brackets:\n"
	     "on a ship, its hull, superstructure or navigation lights); centre error against the truth (body\n"
	     "centroid; at night the light's projection).\n\n";
	o << "| condition | 50-150 m | 150-400 m | 400 m-1 km | 1-2 km | 2-3 km | false alarms / frame (on ships) | "
	     "centre RMS / max px | beyond 3 sigma | mean sigma px | colour right |\n";
	o << "|---|---|---|---|---|---|---|---|---|---|---|\n";
	for (int c = 0; c < kConditions; c++) {
		const Figures &f = fig[c];
		o << "| " << kConditionNames[c];
		for (int k = 0; k < kBins; k++)
			o << " | " << pct(f.hit[k], f.eligible[k]);
		std::snprintf(b, sizeof b, " | %.2f (%.2f) | %.2f / %.1f | %s | %.2f | %s |\n",
			      f.frames ? (double)f.false_alarms / f.frames : 0.0,
			      f.frames ? (double)f.fa_on_ships / f.frames : 0.0, f.hits ? std::sqrt(f.err2 / f.hits) : 0.0,
			      f.err_max, pct(f.beyond_3sigma, f.hits).c_str(), f.hits ? f.sigma_sum / f.hits : 0.0,
			      c == 3 ? "(lights)" : pct(f.colour_ok, f.hits).c_str());
		o << b;
	}
	o << "\nAssociation to the charted marks predicted with a common 4 px (1 sigma) pose error, gate chi2 9.21:\n\n";
	o << "| condition | pairs | wrong id | ambiguous (left out) | close pair (8 m apart) associated right |\n";
	o << "|---|---|---|---|---|\n";
	for (int c = 0; c < kConditions; c++) {
		const Figures &f = fig[c];
		std::snprintf(b, sizeof b, "| %s | %d | %d | %d | %s |\n", kConditionNames[c], f.pairs, f.wrong_id,
			      f.ambiguous, pct(f.pair_right, f.pair_targets).c_str());
		o << b;
	}
	std::snprintf(b, sizeof b,
		      "\n%d seeds x %d instants x %d conditions, %d marks each (`bridgebox vision-eval marks --seeds %d`).\n",
		      seeds, instants, kConditions, (int)(std::size(kKinds) + 2), seeds);
	o << b;
	return o.str();
}

int updateBetweenMarkers(const std::string &path, const std::string &table)
{
	const std::string begin = "<!-- vision-eval marks begin -->\n", end = "<!-- vision-eval marks end -->";
	std::string doc;
	if (!readDocument(path, &doc) || !replaceMarkedSection(&doc, begin, end, table)) {
		std::fprintf(stderr, "vision-eval marks: %s: no %s ... %s section\n", path.c_str(),
			     "<!-- vision-eval marks begin -->", end.c_str());
		return -EINVAL;
	}
	if (!writeDocumentAtomically(path, doc)) {
		std::fprintf(stderr, "vision-eval marks: cannot write %s\n", path.c_str());
		return -EIO;
	}
	return 0;
}

const char kUsage[] =
	"usage: bridgebox vision-eval marks [--seeds N] [--update FILE]\n\n"
	"Render scenes of IALA marks (every colour scheme, 50 m - 3 km, a close pair, ships, a coast) under clear,\n"
	"haze, low sun and night with the simulator's renderer, run the mark detector and the association, and\n"
	"print the figures against the truth as markdown.\n\n"
	"  --seeds N      seeds per condition (default 10; 3 instants each)\n"
	"  --update FILE  write the tables between <!-- vision-eval marks begin --> and\n"
	"                 <!-- vision-eval marks end --> of FILE instead of printing them\n";

} // namespace

int visionEvalMarks(int argc, char **argv)
{
	static const option opts[] = {
		{"seeds", required_argument, nullptr, 's'},
		{"update", required_argument, nullptr, 'u'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	int seeds = 10, c;
	std::string update;
	optind = 1;
	while ((c = getopt_long(argc, argv, "s:u:h", opts, nullptr)) != -1) {
		switch (c) {
		case 's':
			seeds = std::atoi(optarg);
			if (seeds < 1 || seeds > 1000) {
				std::fprintf(stderr, "vision-eval marks: --seeds: 1 .. 1000\n");
				return 2;
			}
			break;
		case 'u':
			update = optarg;
			break;
		default:
			std::fputs(kUsage, c == 'h' ? stdout : stderr);
			return c == 'h' ? 0 : 2;
		}
	}
	if (optind != argc) {
		std::fputs(kUsage, stderr);
		return 2;
	}
	sim::FrameRenderer renderer;
	int ret = renderer.init(evalCamera());
	if (ret < 0) {
		std::fprintf(stderr, "vision-eval marks: renderer: %s\n", std::strerror(-ret));
		return 1;
	}
	const double instants_s[] = {0, 1.3, 2.6};
	Figures fig[kConditions];
	std::mt19937_64 rng(42);
	for (int cond = 0; cond < kConditions; cond++)
		for (int seed = 0; seed < seeds; seed++) {
			Frame f = buildScene(cond, seed);
			for (double t : instants_s) {
				f.scene.env.time_s = t;
				sim::Image img;
				sim::IdImage ids;
				if ((ret = renderer.render(f.scene, &img, &ids)) < 0) {
					std::fprintf(stderr, "vision-eval marks: render: %s\n", std::strerror(-ret));
					return 1;
				}
				evalFrame(cond, f, img, ids, rng, &fig[cond]);
			}
			std::fprintf(stderr, "\r%s seed %d   ", kConditionNames[cond], seed);
		}
	std::fprintf(stderr, "\n");
	const std::string md = markdown(fig, seeds, (int)std::size(instants_s));
	if (update.empty()) {
		std::fputs(md.c_str(), stdout);
		return 0;
	}
	if (updateBetweenMarkers(update, md) < 0)
		return 1;
	std::printf("%s: vision-eval marks tables written\n", update.c_str());
	return 0;
}

} // namespace bb::eval
