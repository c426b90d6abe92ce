// SPDX-License-Identifier: MIT
// bridgebox calibrate intrinsics|extrinsics: the camera's calibration into
// the installation YAML (docs/VISION.md "Calibration"). The computing is
// bb_vision_calib's; this file reads the images, recordings and points
// files the command line names, prints, and hands the values to
// writeCameraKeys().
#include "calibrate_yaml.h"
#include "cli.h"

#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/config/yaml_document.h>
#include <bb/log/channels.h>
#include <bb/log/recording_scan.h>
#include <bb/vision/calib_extrinsics.h>
#include <bb/vision/calib_intrinsics.h>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <getopt.h>
#include <sys/stat.h>

namespace bb::app {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

struct Image {
	std::string name;
	cv::Mat grey;
	std::string unreadable; // why, when grey is empty
};

std::string baseName(const std::string &p)
{
	const size_t s = p.rfind('/');
	return s == std::string::npos ? p : p.substr(s + 1);
}

Image readImage(const std::string &path)
{
	Image im{baseName(path), {}, {}};
	struct stat st;
	if (stat(path.c_str(), &st) != 0)
		im.unreadable = std::strerror(errno);
	else if (!S_ISREG(st.st_mode))
		im.unreadable = "not a regular file";
	else if (st.st_size > 64 << 20)
		im.unreadable = "larger than 64 MiB";
	else if ((im.grey = cv::imread(path, cv::IMREAD_GRAYSCALE)).empty())
		im.unreadable = "not an image OpenCV can decode";
	return im;
}

// Every Nth camera frame of a recording (by frame sequence), as grey images.
int readRecording(const std::string &path, unsigned every, std::vector<Image> *out)
{
	mcap::Reader reader;
	if (mcap::openRecording(reader, path, "calibrate intrinsics") < 0)
		return -1;
	capture::FrameDecoder decoder;
	mcap::Message m;
	while (reader.next(&m) > 0) {
		const auto ch = reader.channels().find(m.channel_id);
		if (ch == reader.channels().end() || ch->second.message_encoding != rec::kFrameEncoding)
			continue;
		capture::Frame f;
		if (capture::frameFromMessage(m.data.data(), m.data.size(), &f) != 0 || f.frame.sequence % every)
			continue;
		Image im;
		im.name = "frame " + std::to_string(f.frame.sequence) + " (" + ch->second.topic + ")";
		capture::RgbImage rgb;
		if (decoder.toRgb(f, &rgb) != 0) {
			im.unreadable = "frame does not decode";
		} else {
			const cv::Mat view(int(rgb.height_px), int(rgb.width_px), CV_8UC3, rgb.rgb.data());
			cv::cvtColor(view, im.grey, cv::COLOR_RGB2GRAY);
		}
		out->push_back(std::move(im));
	}
	mcap::printDamage(stderr, reader);
	return 0;
}

bool parseBoard(const char *s, vision::BoardSize *b)
{
	char x = 0, end = 0;
	return std::sscanf(s, "%d%c%d%c", &b->cols, &x, &b->rows, &end) == 3 && (x == 'x' || x == 'X') &&
	       b->cols >= 2 && b->rows >= 2 && b->cols <= 100 && b->rows <= 100;
}

bool parsePositive(const char *s, double max, double *out)
{
	char *end = nullptr;
	const double v = std::strtod(s, &end);
	if (end == s || *end || !(v > 0) || v > max)
		return false;
	*out = v;
	return true;
}

void printCoverage(const vision::IntrinsicsResult &r, int grid, size_t views)
{
	std::printf("coverage: corners of the %zu accepted views in a %dx%d grid of the %dx%d image:\n", views, grid,
		    grid, r.image_size.width, r.image_size.height);
	for (int row = 0; row < grid; row++) {
		std::printf(" ");
		for (int c = 0; c < grid; c++)
			std::printf(" %6d", r.cell_corners[size_t(row * grid + c)]);
		std::printf("\n");
	}
	std::printf("tilts: about the horizontal axis %+.1f..%+.1f deg, about the vertical axis %+.1f..%+.1f deg, "
		    "largest angle between two views %.1f deg\n",
		    r.tilt_x_min_deg, r.tilt_x_max_deg, r.tilt_y_min_deg, r.tilt_y_max_deg, r.spread_deg);
}

int cmdIntrinsics(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox calibrate intrinsics --board COLSxROWS --square-m SIZE [--out FILE]\n"
		"                                      (IMAGE... | --recording FILE.mcap [--every N])\n\n"
		"The camera's intrinsics from views of a chessboard: COLSxROWS inner corners as\n"
		"OpenCV counts them (a board of 10x7 squares is 9x6), SIZE the side of a square\n"
		"in metres. Prints per image whether the board was found (or why not: unreadable,\n"
		"too dark, blurred), per view its reprojection error and board tilt, the outlier\n"
		"views dropped (> 2 x the median and > 0.5 px), which cells of a 3x3 grid of the\n"
		"image no corner reached and which tilts are missing. Refused (exit 1, no file\n"
		"changed) with fewer than 3 accepted views, a grid cell without a corner, or\n"
		"views that all face the same way (within 10 deg).\n"
		"--out FILE: a bridgebox.yaml; installation.camera.image_size_px, intrinsics_px\n"
		"and distortion are set in it (every other byte kept; a new file when it does\n"
		"not exist), checked with the config loader, shown as a diff, written atomically.\n"
		"--recording: the camera frames of a recording instead of images, every Nth.\n"
		"On success the last three lines are:\n"
		"  fx fy cx cy: FX FY CX CY        (px, %.3f)\n"
		"  distortion: K1 K2 P1 P2 K3      (%.6f)\n"
		"  rms_px: RMS                     (%.4f)\n"
		"Exit status: 0 calibrated, 1 refused or not written, 2 bad usage or input file.\n";
	static const option opts[] = {
		{"board", required_argument, nullptr, 'b'},     {"square-m", required_argument, nullptr, 's'},
		{"out", required_argument, nullptr, 'o'},       {"recording", required_argument, nullptr, 'r'},
		{"every", required_argument, nullptr, 'e'},     {"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	vision::BoardSize board;
	double square_m = 0, every = 1;
	std::string out, recording;
	bool have_board = false;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "b:s:o:r:e:h", opts, nullptr)) != -1) {
		if (c == 'b' && (have_board = parseBoard(optarg, &board)))
			continue;
		if (c == 's' && parsePositive(optarg, 10.0, &square_m))
			continue;
		if (c == 'e' && parsePositive(optarg, 1e6, &every) && every == std::floor(every))
			continue;
		if (c == 'o')
			out = optarg;
		else if (c == 'r')
			recording = optarg;
		else
			return usage(kUsage, c == 'h');
	}
	if (!have_board || !(square_m > 0) || (recording.empty() == (optind == argc)))
		return usage(kUsage, false);

	std::vector<Image> images;
	if (!recording.empty()) {
		if (readRecording(recording, unsigned(every), &images) < 0)
			return kExitBadInput;
	} else {
		for (int i = optind; i < argc; i++)
			images.push_back(readImage(argv[i]));
	}
	std::printf("calibrate intrinsics: board %dx%d inner corners, square %g m, %zu image%s\n", board.cols,
		    board.rows, square_m, images.size(), images.size() == 1 ? "" : "s");
	std::printf("images:\n");
	std::vector<std::vector<cv::Point2f>> views;
	std::vector<std::string> names;
	cv::Size size;
	for (const Image &im : images) {
		if (im.grey.empty()) {
			std::printf("  %s: unreadable: %s\n", im.name.c_str(), im.unreadable.c_str());
			continue;
		}
		if (!views.empty() && im.grey.size() != size) {
			std::printf("  %s: skipped: %dx%d, not the %dx%d of the first image with a board\n",
				    im.name.c_str(), im.grey.cols, im.grey.rows, size.width, size.height);
			continue;
		}
		const vision::BoardView v = vision::detectBoard(im.grey, board);
		if (!v.found) {
			std::printf("  %s: no board: %s\n", im.name.c_str(), v.reason.c_str());
			continue;
		}
		std::printf("  %s: board found (%s detector), mean grey %.0f, variance of the Laplacian %.0f\n",
			    im.name.c_str(), v.method.c_str(), v.quality.mean_grey, v.quality.laplacian_var);
		size = im.grey.size();
		views.push_back(v.corners_px);
		names.push_back(im.name);
	}
	vision::IntrinsicsOptions opt;
	vision::IntrinsicsResult r;
	if (views.empty()) {
		std::fprintf(stderr, "bridgebox calibrate intrinsics: refused: no %dx%d board found in any image "
				     "(nothing written)\n", board.cols, board.rows);
		return kExitFailure;
	}
	vision::calibrateIntrinsics(views, size, board, square_m, opt, &r);
	if (r.views.size() >= size_t(opt.min_views)) {
		std::printf("views (reprojection RMS px; board tilt deg: total, about the horizontal axis, the "
			    "vertical axis):\n");
		std::string dropped;
		for (const vision::ViewReport &v : r.views) {
			if (v.outlier) {
				std::printf("  %-24s %6.3f  outlier (> %.0f x the median %.3f and > %.1f px): dropped\n",
					    names[v.index].c_str(), v.rms_px, opt.outlier_factor, r.median_view_rms_px,
					    opt.outlier_min_px);
				dropped += (dropped.empty() ? "" : ", ") + names[v.index];
			} else {
				std::printf("  %-24s %6.3f  tilt %5.1f  %+6.1f  %+6.1f\n", names[v.index].c_str(), v.rms_px,
					    v.tilt_deg, v.tilt_x_deg, v.tilt_y_deg);
			}
		}
		if (r.recalibrated)
			std::printf("outliers: %s; calibrated again without them\n", dropped.c_str());
		if (!r.cell_corners.empty())
			printCoverage(r, opt.grid, size_t(std::count_if(r.views.begin(), r.views.end(),
									 [](const auto &v) { return !v.outlier; })));
	}
	for (const std::string &h : r.hints)
		std::printf("missing: %s\n", h.c_str());
	if (!r.accepted()) {
		for (const std::string &why : r.refusals)
			std::fprintf(stderr, "bridgebox calibrate intrinsics: refused: %s\n", why.c_str());
		std::fprintf(stderr, "bridgebox calibrate intrinsics: nothing written; take more views and run again\n");
		return kExitFailure;
	}
	std::printf("sigma (1-sigma of the estimate): fx %.2f fy %.2f cx %.2f cy %.2f px\n", r.sigma_px[0],
		    r.sigma_px[1], r.sigma_px[2], r.sigma_px[3]);
	if (!out.empty()) {
		const double wh[2] = {double(size.width), double(size.height)};
		std::vector<double> k, d;
		const std::vector<vision::YamlEdit> edits = {
			{"image_size_px", yamlList(wh, 2, "%.0f"), {}},
			{"intrinsics_px", yamlList(r.intrinsics_px.data(), 4, "%.3f", &k), {}},
			{"distortion", yamlList(r.distortion.data(), 5, "%.6f", &d), {}},
		};
		const int rc = writeCameraKeys("calibrate intrinsics", out, edits, [&](const Config &cfg) {
			const CameraInstallation &cam = cfg.installation.camera;
			return cam.image_size_px[0] == size.width && cam.image_size_px[1] == size.height &&
			       std::equal(k.begin(), k.end(), cam.intrinsics_px.begin()) &&
			       std::equal(d.begin(), d.end(), cam.distortion.begin());
		});
		if (rc != kExitOk)
			return rc;
		std::printf("next: bridgebox calibrate extrinsics --config %s --points POINTS.csv "
			    "(the camera's mounting from known ship points, docs/VISION.md)\n", out.c_str());
	} else {
		std::printf("next: run again with --out bridgebox.yaml to write the calibration\n");
	}
	std::printf("fx fy cx cy: %.3f %.3f %.3f %.3f\n", r.intrinsics_px[0], r.intrinsics_px[1], r.intrinsics_px[2],
		    r.intrinsics_px[3]);
	std::printf("distortion: %.6f %.6f %.6f %.6f %.6f\n", r.distortion[0], r.distortion[1], r.distortion[2],
		    r.distortion[3], r.distortion[4]);
	std::printf("rms_px: %.4f\n", r.rms_px);
	return kExitOk;
}

int cmdExtrinsics(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox calibrate extrinsics --config FILE --points FILE.csv [--out FILE]\n\n"
		"The camera's mounting (installation.camera.R_s_c, p_s_sc_m) from known points of\n"
		"the ship (x forward, y to port, z up from the keel at the aft perpendicular) and\n"
		"their pixels in one camera image: one line per point,\n"
		"  group,name,x_s_m,y_s_m,z_s_m,u_px,v_px\n"
		"('#' comments; a group is e.g. one container block). Each group of at least 4\n"
		"points that are not collinear gives a pose (solvePnP with the intrinsics and\n"
		"distortion of --config); a degenerate group (collinear, coplanar with two poses\n"
		"that fit, behind the camera, reprojection RMS > 3 px) is named and skipped.\n"
		"The groups' rotations are averaged as rotations, positions by their mean; each\n"
		"group's RMS and deviation from the mean and the mean's 1-sigma are printed.\n"
		"The result is written into --out (default: the --config file) as `calibrate\n"
		"intrinsics` writes: diff, loader check, atomic. Exit status: 0 written, 1 no\n"
		"usable group or not written, 2 bad usage or input file.\n";
	static const option opts[] = {
		{"config", required_argument, nullptr, 'c'},
		{"points", required_argument, nullptr, 'p'},
		{"out", required_argument, nullptr, 'o'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	std::string config, points, out;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "c:p:o:h", opts, nullptr)) != -1) {
		if (c == 'c')
			config = optarg;
		else if (c == 'p')
			points = optarg;
		else if (c == 'o')
			out = optarg;
		else
			return usage(kUsage, c == 'h');
	}
	if (config.empty() || points.empty() || optind != argc)
		return usage(kUsage, false);
	if (out.empty())
		out = config;
	const char *cmd = "calibrate extrinsics";
	Config cfg;
	std::vector<ConfigError> errors;
	std::string text;
	if (loadConfigFile(config, cfg, errors) != 0 || cfg::readTextFile(points, &text, errors) != 0) {
		for (const ConfigError &e : errors)
			std::fprintf(stderr, "bridgebox %s: %s\n", cmd, e.format().c_str());
		return kExitBadInput;
	}
	std::vector<vision::PointGroup> groups;
	std::vector<std::string> perr;
	if (vision::parsePointsCsv(text, points, &groups, &perr) != 0) {
		for (const std::string &e : perr)
			std::fprintf(stderr, "bridgebox %s: %s\n", cmd, e.c_str());
		return kExitBadInput;
	}
	const CameraInstallation &cam = cfg.installation.camera;
	vision::CameraIntrinsics intr;
	intr.intrinsics_px = cam.intrinsics_px;
	intr.distortion = cam.distortion;
	vision::ExtrinsicsResult r;
	vision::estimateExtrinsics(groups, intr, vision::ExtrinsicsOptions(), &r);
	std::printf("calibrate extrinsics: %zu group%s from %s, intrinsics [%.2f %.2f %.2f %.2f] from %s\n",
		    groups.size(), groups.size() == 1 ? "" : "s", points.c_str(), cam.intrinsics_px[0],
		    cam.intrinsics_px[1], cam.intrinsics_px[2], cam.intrinsics_px[3], config.c_str());
	std::printf("groups (points, reprojection RMS px, deviation from the mean: deg, m):\n");
	for (const vision::GroupPose &g : r.groups)
		if (g.used)
			std::printf("  %-20s %3zu  %6.2f  %6.3f  %7.3f\n", g.name.c_str(), g.points, g.rms_px, g.dev_deg,
				    g.dev_m);
		else
			std::printf("  %-20s %3zu  skipped: %s\n", g.name.c_str(), g.points, g.reason.c_str());
	if (!r.used) {
		std::fprintf(stderr, "bridgebox %s: refused: no usable group of points (nothing written)\n", cmd);
		return kExitFailure;
	}
	const Eigen::Matrix3d &R = r.R_s_c;
	// Looking straight ahead (installation.camera.R_s_c's default): how far
	// the mounting is from it, and where the optical axis points.
	const Eigen::Matrix3d R_fwd = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
	const Eigen::Vector3d axis_s = R.col(2);
	std::printf("R_s_c: [[%.6f, %.6f, %.6f], [%.6f, %.6f, %.6f], [%.6f, %.6f, %.6f]]\n", R(0, 0), R(0, 1),
		    R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
	const double az_deg = std::atan2(axis_s.y(), axis_s.x()) * kRadToDeg;
	const double el_deg = std::asin(std::clamp(axis_s.z(), -1.0, 1.0)) * kRadToDeg;
	std::printf("optical axis in s: [%.4f, %.4f, %.4f]: %.2f deg to %s of ahead, %.2f deg %s the horizontal;"
		    " %.2f deg from looking straight ahead\n",
		    axis_s.x(), axis_s.y(), axis_s.z(), std::fabs(az_deg), az_deg >= 0 ? "port" : "starboard",
		    std::fabs(el_deg), el_deg >= 0 ? "above" : "below",
		    Eigen::AngleAxisd(R * R_fwd.transpose()).angle() * kRadToDeg);
	std::printf("p_s_sc_m: [%.3f, %.3f, %.3f]\n", r.p_s_sc_m.x(), r.p_s_sc_m.y(), r.p_s_sc_m.z());
	std::printf("sigma (1-sigma of the mean, from %s): rotation about x %.3f y %.3f z %.3f deg, "
		    "position x %.3f y %.3f z %.3f m\n",
		    r.sigma_from.c_str(), r.sigma_rot_deg.x(), r.sigma_rot_deg.y(), r.sigma_rot_deg.z(),
		    r.sigma_p_m.x(), r.sigma_p_m.y(), r.sigma_p_m.z());
	std::vector<std::string> rows;
	std::vector<double> rr, pr;
	for (int i = 0; i < 3; i++) {
		const double row[3] = {R(i, 0), R(i, 1), R(i, 2)};
		rows.push_back(yamlList(row, 3, "%.6f", &rr));
	}
	std::string flow = "[" + rows[0] + ", " + rows[1] + ", " + rows[2] + "]";
	const double p[3] = {r.p_s_sc_m.x(), r.p_s_sc_m.y(), r.p_s_sc_m.z()};
	std::vector<vision::YamlEdit> edits = {{"p_s_sc_m", yamlList(p, 3, "%.3f", &pr), {}},
					       {"R_s_c", flow, rows}};
	// A new --out file gets the intrinsics the mounting was computed with.
	struct stat st;
	if (stat(out.c_str(), &st) != 0) {
		const double wh[2] = {double(cam.image_size_px[0]), double(cam.image_size_px[1])};
		edits.insert(edits.begin(), {{"image_size_px", yamlList(wh, 2, "%.0f"), {}},
					     {"intrinsics_px", yamlList(cam.intrinsics_px.data(), 4, "%.17g"), {}},
					     {"distortion", yamlList(cam.distortion.data(), 5, "%.17g"), {}}});
	}
	const int rc = writeCameraKeys(cmd, out, edits, [&](const Config &n) {
		const CameraInstallation &c2 = n.installation.camera;
		return std::equal(rr.begin(), rr.end(), c2.R_s_c.begin()) &&
		       std::equal(pr.begin(), pr.end(), c2.p_s_sc_m.begin());
	});
	if (rc != kExitOk)
		return rc;
	std::printf("next: check the mounting under way: the horizon and near marks in `bridgebox run` or "
		    "`bridgebox replay --out DIR` should sit on the picture's; a roll or pitch error shows on the "
		    "horizon first\n");
	return kExitOk;
}

} // namespace

int cmdCalibrate(int argc, char **argv)
{
	static const char kUsage[] =
		"usage: bridgebox calibrate intrinsics --board COLSxROWS --square-m SIZE --out FILE IMAGE...\n"
		"       bridgebox calibrate extrinsics --config FILE --points FILE.csv [--out FILE]\n\n"
		"Calibrate the camera into the installation YAML: first its intrinsics from\n"
		"chessboard views, then its mounting from known ship points (docs/VISION.md).\n"
		"`bridgebox calibrate intrinsics --help` and `... extrinsics --help` say more.\n";
	if (argc >= 2 && !std::strcmp(argv[1], "intrinsics"))
		return cmdIntrinsics(argc - 1, argv + 1);
	if (argc >= 2 && !std::strcmp(argv[1], "extrinsics"))
		return cmdExtrinsics(argc - 1, argv + 1);
	return usage(kUsage, wantsHelp(argc, argv));
}

} // namespace bb::app
