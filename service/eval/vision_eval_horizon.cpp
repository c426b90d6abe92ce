// SPDX-License-Identifier: MIT
// bridgebox vision-eval horizon: the horizon detector (bb/vision/horizon.h)
// on frames of the simulator's camera under each visual condition, camera
// attitude and height drawn per frame, with and without lens distortion,
// open sea and a view with a coast, ships and buoys; the table of
// docs/VISION.md.
#include <bb/eval/vision_eval.h>

#include <bb/core/camera_model.h>
#include <bb/eval/doc_section.h>
#include <bb/sim/frame_renderer.h>
#include <bb/vision/horizon.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <getopt.h>
#include <sstream>
#include <string>
#include <vector>

namespace bb::eval {

namespace {

using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180;

// Uniform draws that are the same on every platform (std's distributions
// are implementation-defined).
struct Draw {
	uint64_t s;
	double uniform(double lo, double hi)
	{
		s = s * 6364136223846793005ull + 1442695040888963407ull;
		return lo + (hi - lo) * double(s >> 11) * 0x1.0p-53;
	}
	double normal()
	{
		const double u1 = uniform(1e-12, 1), u2 = uniform(0, 1);
		return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
	}
};

Vector3d onSea(double r_m, double east_m, double north_m)
{
	return {east_m, north_m, -r_m + std::sqrt(r_m * r_m - east_m * east_m - north_m * north_m)};
}

// East, north of a point at a range and true bearing from the origin.
Vector3d seaAt(double r_m, double range_m, double bearing_rad)
{
	return onSea(r_m, range_m * std::sin(bearing_rad), range_m * std::cos(bearing_rad));
}

} // namespace

sim::CameraModel horizonEvalCamera(bool distorted)
{
	sim::CameraModel c;
	c.width_px = 1280;
	c.height_px = 720;
	c.fx = c.fy = 640 / std::tan(30 * kDeg);
	c.cx = 639.5;
	c.cy = 359.5;
	if (distorted)
		c.dist = {-0.25, 0.08, 0.0004, -0.0003, 0};
	return c;
}

sim::Scene horizonEvalScene(const HorizonShot &shot)
{
	sim::Scene s;
	s.camera = horizonEvalCamera(shot.distorted);
	sim::Environment &env = s.env;
	env.condition = shot.condition;
	env.visibility_m = (float)shot.visibility_m;
	env.wave_height_m = (float)shot.wave_height_m;
	env.wave_direction_rad = (float)shot.wave_direction_rad;
	env.seed = shot.seed;
	env.time_s = shot.seed % 97;
	const double ce = std::cos(shot.sun_elevation_rad);
	env.sun_dir_w = Vector3d(ce * std::sin(shot.sun_azimuth_rad), ce * std::cos(shot.sun_azimuth_rad),
				 std::sin(shot.sun_elevation_rad));
	// Level camera looking north (x east, y down, z north), turned to the
	// heading, pitched down about its x axis, rolled about its z axis.
	Eigen::Matrix3d level;
	level << 1, 0, 0, 0, 0, 1, 0, -1, 0;
	s.pose.R_w_c = Eigen::AngleAxisd(-shot.heading_rad, Vector3d::UnitZ()).toRotationMatrix() * level *
		       Eigen::AngleAxisd(-shot.pitch_rad, Vector3d::UnitX()).toRotationMatrix() *
		       Eigen::AngleAxisd(-shot.roll_rad, Vector3d::UnitZ()).toRotationMatrix();
	s.pose.p_w_wc = Vector3d(0, 0, shot.height_m);
	if (!shot.clutter)
		return s;

	Draw d{shot.seed * 7919ull + 17};
	const double r = env.earth_radius_m;
	// A coast over 25 degrees of one side of the view, 3-8 km off, low hills.
	const double side = d.uniform(0, 1) < 0.5 ? -1 : 1, range = d.uniform(3000, 8000);
	sim::Shore coast;
	for (double a = 4; a <= 29; a += 0.5)
		coast.p_w_m.push_back(seaAt(r, range * (1 + 0.05 * std::sin(a * 0.7)), shot.heading_rad + side * a * kDeg));
	coast.height_m = (float)d.uniform(15, 60);
	s.shores.push_back(coast);
	for (uint32_t i = 0; i < 2; i++) {
		sim::Ship ship;
		ship.id = 1000 + i;
		ship.p_w_m = seaAt(r, d.uniform(1200, 4000), shot.heading_rad + d.uniform(-25, 25) * kDeg);
		ship.heading_rad = d.uniform(0, 2 * M_PI);
		ship.length_m = (float)d.uniform(60, 180);
		ship.beam_m = ship.length_m / 6;
		ship.freeboard_m = (float)d.uniform(4, 10);
		ship.superstructure_offset_m = -ship.length_m / 3;
		s.ships.push_back(ship);
	}
	for (uint32_t i = 0; i < 3; i++) {
		sim::Aid aid;
		aid.id = 1 + i;
		aid.p_w_m = seaAt(r, d.uniform(300, 1500), shot.heading_rad + d.uniform(-25, 25) * kDeg);
		aid.bands = {{sim::Rgb{0.58f, 0.012f, 0.012f}, 1.0f}};
		s.aids.push_back(aid);
	}
	return s;
}

namespace {

struct Condition {
	const char *name;
	sim::Visibility vis;
	double visibility_m;
};

const Condition kConditions[] = {
	{"clear", sim::Visibility::kClear, 20000},
	{"haze 8 km", sim::Visibility::kHaze, 8000},
	{"haze 2.5 km", sim::Visibility::kHaze, 2500},
	{"low sun", sim::Visibility::kLowSun, 15000},
	{"night", sim::Visibility::kNight, 15000},
};

struct Cell {
	int frames = 0, found = 0, falses = 0, beyond = 0, found_prior = 0, false_prior = 0;
	double sp2 = 0, sr2 = 0, pmax = 0, rmax = 0, sp2_prior = 0, sr2_prior = 0;
	std::vector<double> sig_p, sig_r;
	double detect_ms = 0;
	void add(const Cell &o)
	{
		frames += o.frames, found += o.found, falses += o.falses, beyond += o.beyond;
		found_prior += o.found_prior, false_prior += o.false_prior;
		sp2 += o.sp2, sr2 += o.sr2, sp2_prior += o.sp2_prior, sr2_prior += o.sr2_prior;
		pmax = std::max(pmax, o.pmax), rmax = std::max(rmax, o.rmax);
		sig_p.insert(sig_p.end(), o.sig_p.begin(), o.sig_p.end());
		sig_r.insert(sig_r.end(), o.sig_r.begin(), o.sig_r.end());
		detect_ms += o.detect_ms;
	}
};

double median(std::vector<double> v)
{
	if (v.empty())
		return 0;
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	return v[v.size() / 2];
}

// Errors of a result against the truth; true when it is a false detection.
bool score(const vision::HorizonResult &r, const Vector3d &down_true, double *ep, double *er)
{
	const double p = std::asin(down_true.z()), q = std::atan2(-down_true.x(), down_true.y());
	*ep = r.pitch_rad - p;
	*er = std::remainder(r.roll_rad - q, 2 * M_PI);
	return std::abs(*ep) > 3 * r.sigma_pitch_rad || std::abs(*er) > 3 * r.sigma_roll_rad ||
	       std::abs(*ep) > 0.5 * kDeg || std::abs(*er) > 0.5 * kDeg;
}

std::string row(const char *cond, const char *lens, const char *scene, const Cell &c, double fy)
{
	char b[600];
	const double n = std::max(1, c.found), np = std::max(1, c.found_prior);
	const double prms = std::sqrt(c.sp2 / n), rrms = std::sqrt(c.sr2 / n);
	std::snprintf(b, sizeof b,
		      "| %s | %s | %s | %d | %.0f | %.1f | %.3f / %.3f | %.3f / %.3f | %.2f | %.2f | %.1f | %.3f / %.3f "
		      "| %.0f | %.1f | %.3f / %.3f | %.2f |\n",
		      cond, lens, scene, c.frames, 100.0 * c.found / std::max(1, c.frames),
		      100.0 * c.falses / std::max(1, c.frames), prms / kDeg, c.pmax / kDeg, rrms / kDeg, c.rmax / kDeg,
		      prms * fy, rrms * 640, 100.0 * c.beyond / (2 * n), median(c.sig_p) / kDeg, median(c.sig_r) / kDeg,
		      100.0 * c.found_prior / std::max(1, c.frames), 100.0 * c.false_prior / std::max(1, c.frames),
		      std::sqrt(c.sp2_prior / np) / kDeg, std::sqrt(c.sr2_prior / np) / kDeg,
		      c.detect_ms / std::max(1, c.frames));
	return b;
}

int updateSection(const std::string &path, const std::string &table)
{
	const std::string b = "<!-- vision-eval horizon begin -->\n", e = "<!-- vision-eval horizon end -->";
	std::string s;
	if (!readDocument(path, &s))
		s = "# Vision\n";
	if (!replaceMarkedSection(&s, b, e, table)) {
		s += "\n## The horizon\n\n" + b + e + "\n";
		replaceMarkedSection(&s, b, e, table);
	}
	if (!writeDocumentAtomically(path, s)) {
		std::fprintf(stderr, "bridgebox vision-eval horizon: cannot write %s\n", path.c_str());
		return -EIO;
	}
	return 0;
}

const char kUsage[] =
	"usage: bridgebox vision-eval horizon [--seeds N] [--update FILE]\n\n"
	"Render frames of the simulator's camera (1280x720, 60 degrees) under clear, haze (8 and 2.5 km),\n"
	"low sun and night, with and without lens distortion, open sea and a view with a coast, ships and\n"
	"buoys; camera roll +-10 deg, pitch +-5 deg, height 10-40 m, heading, sun and sea drawn per frame.\n"
	"Run the horizon detector without and with a prior (truth tilted by 0.3 deg 1-sigma, sigma 0.5 deg)\n"
	"and print the markdown table against the truth.\n\n"
	"  --seeds N      frames per cell (default 10)\n"
	"  --update FILE  write the table between <!-- vision-eval horizon begin --> and\n"
	"                 <!-- vision-eval horizon end --> in FILE (created with its section if absent)\n";

} // namespace

int visionEvalHorizon(int argc, char **argv)
{
	static const option opts[] = {
		{"seeds", required_argument, nullptr, 's'},
		{"update", required_argument, nullptr, 'u'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	int seeds = 10;
	std::string update;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "s:u:h", opts, nullptr)) != -1) {
		switch (c) {
		case 's':
			seeds = std::atoi(optarg);
			if (seeds < 1 || seeds > 1000) {
				std::fprintf(stderr, "bridgebox vision-eval horizon: --seeds: 1 .. 1000\n");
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

	const auto t0 = std::chrono::steady_clock::now();
	const size_t n_cond = std::size(kConditions);
	std::vector<Cell> cells(n_cond * 4); // condition x lens x scene
	std::string gl;
	const vision::HorizonParams params;
	for (int lens = 0; lens < 2; lens++) {
		const sim::CameraModel sc = horizonEvalCamera(lens == 1);
		const CameraModel cam(sc.width_px, sc.height_px, sc.fx, sc.fy, sc.cx, sc.cy, sc.dist);
		sim::FrameRenderer renderer;
		int ret = renderer.init(sc);
		if (ret < 0) {
			std::fprintf(stderr, "bridgebox vision-eval horizon: renderer: %s\n", std::strerror(-ret));
			return 1;
		}
		gl = renderer.glRenderer();
		for (size_t ci = 0; ci < n_cond; ci++) {
			for (int clutter = 0; clutter < 2; clutter++) {
				Cell &cell = cells[(ci * 2 + lens) * 2 + clutter];
				for (int k = 0; k < seeds; k++) {
					Draw d{((uint64_t)k * 131 + ci * 17 + lens * 7 + clutter) * 0x9E3779B97F4A7C15ull + 1};
					HorizonShot shot;
					shot.condition = kConditions[ci].vis;
					shot.visibility_m = kConditions[ci].visibility_m;
					shot.distorted = lens == 1;
					shot.clutter = clutter == 1;
					shot.seed = 1 + k;
					shot.height_m = d.uniform(10, 40);
					shot.heading_rad = d.uniform(0, 2 * M_PI);
					shot.pitch_rad = d.uniform(-5, 5) * kDeg;
					shot.roll_rad = d.uniform(-10, 10) * kDeg;
					shot.wave_height_m = d.uniform(0.3, 1.5);
					shot.wave_direction_rad = d.uniform(0, 2 * M_PI);
					if (shot.condition == sim::Visibility::kLowSun) {
						shot.sun_elevation_rad = 4 * kDeg;
						shot.sun_azimuth_rad = shot.heading_rad + d.uniform(-20, 20) * kDeg;
					} else {
						shot.sun_elevation_rad = d.uniform(20, 60) * kDeg;
						shot.sun_azimuth_rad = d.uniform(0, 2 * M_PI);
					}
					const sim::Scene scene = horizonEvalScene(shot);
					sim::Image img;
					if ((ret = renderer.render(scene, &img, nullptr)) < 0) {
						std::fprintf(stderr, "bridgebox vision-eval horizon: render: %s\n",
							     std::strerror(-ret));
						return 1;
					}
					const Vector3d down = scene.pose.R_w_c.transpose() * Vector3d(0, 0, -1);
					vision::HorizonResult r;
					const auto d0 = std::chrono::steady_clock::now();
					vision::detectHorizon(img.rgb.data(), img.width, img.height, cam, shot.height_m,
							      nullptr, params, &r);
					cell.detect_ms += std::chrono::duration<double, std::milli>(
								  std::chrono::steady_clock::now() - d0)
								  .count();
					cell.frames++;
					double ep, er;
					if (r.found) {
						cell.found++;
						cell.falses += score(r, down, &ep, &er);
						cell.sp2 += ep * ep;
						cell.sr2 += er * er;
						cell.pmax = std::max(cell.pmax, std::abs(ep));
						cell.rmax = std::max(cell.rmax, std::abs(er));
						cell.beyond += (std::abs(ep) > 3 * r.sigma_pitch_rad) +
							       (std::abs(er) > 3 * r.sigma_roll_rad);
						cell.sig_p.push_back(r.sigma_pitch_rad);
						cell.sig_r.push_back(r.sigma_roll_rad);
					}
					// With the fused attitude's prior: the truth off by
					// 0.3 deg 1-sigma per axis, claimed 0.5 deg.
					vision::HorizonPrior prior;
					prior.down_c = (Eigen::AngleAxisd(0.3 * kDeg * d.normal(), Vector3d::UnitX()) *
							Eigen::AngleAxisd(0.3 * kDeg * d.normal(), Vector3d::UnitZ()) * down)
							       .normalized();
					prior.sigma_rad = 0.5 * kDeg;
					vision::detectHorizon(img.rgb.data(), img.width, img.height, cam, shot.height_m, &prior,
							      params, &r);
					if (r.found) {
						cell.found_prior++;
						cell.false_prior += score(r, down, &ep, &er);
						cell.sp2_prior += ep * ep;
						cell.sr2_prior += er * er;
					}
				}
				std::fprintf(stderr, "\r%s, %s, %s: %d frames   ", kConditions[ci].name,
					     lens ? "distorted" : "pinhole", clutter ? "coast+ships" : "open sea", seeds);
			}
		}
	}
	std::fprintf(stderr, "\n");
	const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

	const double fy = horizonEvalCamera(false).fy;
	std::string md;
	char b[400];
	std::snprintf(b, sizeof b,
		      "`bridgebox vision-eval horizon --seeds %d`: %d frames per cell, 1280x720, 60 deg across, "
		      "%s, %.0f s wall.\n\n",
		      seeds, seeds, gl.c_str(), wall_s);
	md += b;
	md += "| condition | lens | scene | frames | found % | false % | pitch RMS / max deg | roll RMS / max deg "
	      "| pitch RMS px | roll RMS px at the edge | > 3 sigma % | median sigma pitch / roll deg "
	      "| prior: found % | prior: false % | prior: pitch / roll RMS deg | detect ms |\n";
	md += "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
	for (size_t ci = 0; ci < n_cond; ci++) {
		Cell all;
		for (int lens = 0; lens < 2; lens++) {
			for (int clutter = 0; clutter < 2; clutter++) {
				const Cell &c = cells[(ci * 2 + lens) * 2 + clutter];
				all.add(c);
				md += row(kConditions[ci].name, lens ? "distorted" : "pinhole",
					  clutter ? "coast, ships" : "open sea", c, fy);
			}
		}
		std::string name = std::string("**") + kConditions[ci].name + "**";
		md += row(name.c_str(), "all", "all", all, fy);
	}
	md += "\nfalse: found, but off by more than 3 sigma or 0.5 deg on either axis (share of all frames); "
	      "> 3 sigma: share of the found frames' pitch and roll errors beyond 3 of their sigma (0.27 % for a "
	      "normal); px: the pitch error at the image centre, the roll error at the image edge (640 px out).\n";
	if (!update.empty()) {
		if (updateSection(update, md) < 0)
			return 1;
		std::printf("%s: horizon table written\n", update.c_str());
	} else {
		std::fputs(md.c_str(), stdout);
	}
	return 0;
}

} // namespace bb::eval
