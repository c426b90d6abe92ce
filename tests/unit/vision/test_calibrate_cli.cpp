// SPDX-License-Identifier: MIT
// `bridgebox calibrate` end to end: against OpenCV's reference calibration
// of its sample chessboards (Debian's opencv-doc), the YAML it writes and
// keeps, and refusals that leave the installation file untouched.
#include "synth_views.h"

#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_writer.h>

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

namespace bb::vision::test {
namespace {

struct CliRun {
	int status = -1;
	std::string out, err;
	// The last @n lines of stdout.
	std::vector<std::string> lastLines(size_t n) const
	{
		std::vector<std::string> lines;
		std::istringstream s(out);
		for (std::string l; std::getline(s, l);)
			lines.push_back(l);
		if (lines.size() > n)
			lines.erase(lines.begin(), lines.end() - long(n));
		return lines;
	}
};

// bridgebox-box ARGS (the box program has the command too), under the
// emulator in the cross build.
inline CliRun runBridgebox(const Scratch &s, const std::string &args)
{
	CliRun r;
	const std::string cmd = std::string(BB_EMULATOR) + " " + BB_BRIDGEBOX_BIN + " " + args + " >" + (s / "stdout") +
				" 2>" + (s / "stderr");
	const int st = std::system(cmd.c_str());
	r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
	r.out = slurp(s / "stdout");
	r.err = slurp(s / "stderr");
	return r;
}

const std::string kDocData = "/usr/share/doc/opencv-doc/examples/data";

std::string referenceImages()
{
	std::string s;
	for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) // the set has no left10
		s += " " + kDocData + "/left" + (i < 10 ? "0" : "") + std::to_string(i) + ".jpg";
	return s;
}

std::vector<double> numbersAfter(const std::string &line, const std::string &label)
{
	std::vector<double> v;
	if (line.rfind(label, 0) != 0)
		return v;
	std::istringstream s(line.substr(label.size()));
	for (double x; s >> x;)
		v.push_back(x);
	return v;
}

TEST(CalibrateCli, MatchesOpenCvsReferenceCalibration)
{
	// CI installs opencv-doc (deploy/packages/host.txt): a missing file is a
	// failure, never a skip.
	struct stat st;
	ASSERT_EQ(stat((kDocData + "/left_intrinsics.yml").c_str(), &st), 0)
		<< kDocData << "/left_intrinsics.yml is missing: install Debian's opencv-doc "
		<< "(apt-get install opencv-doc; tools/install-deps.sh does)";
	cv::FileStorage fs(kDocData + "/left_intrinsics.yml", cv::FileStorage::READ);
	cv::Mat K;
	fs["camera_matrix"] >> K;
	ASSERT_EQ(K.rows, 3);

	Scratch s;
	const std::string yaml = s / "bridgebox.yaml";
	const std::string args = "calibrate intrinsics --board 9x6 --square-m 0.025 --out " + yaml + referenceImages();
	const CliRun r = runBridgebox(s, args);
	ASSERT_EQ(r.status, 0) << r.out << r.err;
	const std::vector<std::string> last = r.lastLines(3);
	const std::vector<double> k = numbersAfter(last[0], "fx fy cx cy: ");
	const std::vector<double> d = numbersAfter(last[1], "distortion: ");
	const std::vector<double> rms = numbersAfter(last[2], "rms_px: ");
	ASSERT_EQ(k.size(), 4u) << r.out;
	ASSERT_EQ(d.size(), 5u) << r.out;
	ASSERT_EQ(rms.size(), 1u) << r.out;
	// The reference is OpenCV's calibration sample on the same 13 views
	// (flags 2, CALIB_FIX_ASPECT_RATIO: fx = fy = 535.9), its corners
	// refined in an 11 px half window, which on left02 (tilted 41 deg)
	// reaches the neighbouring corners: 1.18 px for that view in its own
	// record, 0.39 px overall. Without left02 that method gives f 1.8 px
	// and cy 1.9 px lower; its formal 1-sigma is 1.4 px, ours 0.6 px. 5 px
	// (0.9 % of f) is that bias plus 3 sigma of the two.
	EXPECT_NEAR(k[0], K.at<double>(0, 0), 5.0);
	EXPECT_NEAR(k[1], K.at<double>(1, 1), 5.0);
	EXPECT_NEAR(k[2], K.at<double>(0, 2), 5.0);
	EXPECT_NEAR(k[3], K.at<double>(1, 2), 5.0);
	EXPECT_LT(rms[0], 0.5);
	// left02 refined in a window that fits its corners is no outlier here.
	EXPECT_NE(r.out.find("  left02.jpg                0.1"), std::string::npos) << r.out;
	EXPECT_EQ(r.out.find("outlier"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("\n+    intrinsics_px: ["), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("next: bridgebox calibrate extrinsics --config " + yaml), std::string::npos);

	// The file is a valid configuration holding what was printed.
	Config cfg;
	std::vector<ConfigError> errors;
	ASSERT_EQ(loadConfigFile(yaml, cfg, errors), 0) << (errors.empty() ? "" : errors[0].format());
	const CameraInstallation &cam = cfg.installation.camera;
	EXPECT_EQ(cam.image_size_px[0], 640);
	EXPECT_EQ(cam.image_size_px[1], 480);
	for (int i = 0; i < 4; i++)
		EXPECT_NEAR(cam.intrinsics_px[size_t(i)], k[size_t(i)], 1e-9);
	for (int i = 0; i < 5; i++)
		EXPECT_NEAR(cam.distortion[size_t(i)], d[size_t(i)], 1e-9);

	// A second run changes nothing and says so.
	const std::string before = slurp(yaml);
	const CliRun again = runBridgebox(s, args);
	ASSERT_EQ(again.status, 0) << again.err;
	EXPECT_NE(again.out.find(yaml + ": unchanged"), std::string::npos) << again.out;
	EXPECT_EQ(again.out.find("\n@@ "), std::string::npos) << again.out;
	EXPECT_EQ(slurp(yaml), before);
	EXPECT_EQ(again.lastLines(3), last);
}

// The views drawn as PNG files in @s: their paths, space-separated.
std::string writeViews(const Scratch &s, const std::vector<BoardPose> &poses, const std::string &prefix)
{
	std::string paths;
	for (size_t i = 0; i < poses.size(); i++) {
		const std::string f = s / (prefix + std::to_string(i) + ".png");
		EXPECT_TRUE(cv::imwrite(f, drawPose(SynthCamera(), poses[i])));
		paths += " " + f;
	}
	return paths;
}

TEST(CalibrateCli, AnExistingFileKeepsEveryOtherByte)
{
	Scratch s;
	const std::string yaml = s / "bridgebox.yaml";
	const std::string original = slurp(std::string(BB_SOURCE_DIR) + "/config/default.yaml");
	spit(yaml, original);
	const std::string images = writeViews(s, coveringPoses(), "view");
	const CliRun r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --out " + yaml + images);
	ASSERT_EQ(r.status, 0) << r.out << r.err;
	const std::string now = slurp(yaml);
	// Line by line: three lines differ, the rest (comments too) are as they were.
	std::istringstream a(original), b(now);
	std::string la, lb;
	std::vector<std::string> changed;
	while (std::getline(a, la) && std::getline(b, lb))
		if (la != lb)
			changed.push_back(lb);
	EXPECT_FALSE(std::getline(b, lb)) << "lines were added";
	ASSERT_EQ(changed.size(), 3u) << now;
	EXPECT_EQ(changed[0], "    image_size_px: [640, 480]");
	EXPECT_EQ(changed[1].rfind("    intrinsics_px: [", 0), 0u);
	EXPECT_NE(changed[1].find("]  # placeholder: calibrate"), std::string::npos) << changed[1];
	EXPECT_EQ(changed[2].rfind("    distortion: [", 0), 0u);
	// The diff shown is of these lines.
	EXPECT_NE(r.out.find("\n-    image_size_px: [1920, 1080]\n-    intrinsics_px: [1000, 1000, 960, 540]  # placeholder: "
			     "calibrate\n-    distortion: [0, 0, 0, 0, 0]\n+    image_size_px: [640, 480]\n"),
		  std::string::npos)
		<< r.out;
}

TEST(CalibrateCli, RefusalsLeaveTheFileUntouched)
{
	Scratch s;
	const std::string yaml = s / "bridgebox.yaml";
	const std::string original = slurp(std::string(BB_SOURCE_DIR) + "/config/default.yaml");
	spit(yaml, original);
	const SynthCamera cam;
	const std::string corner = writeViews(s, cornerPoses(), "corner");
	CliRun r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --out " + yaml + corner);
	EXPECT_EQ(r.status, 1) << r.out << r.err;
	EXPECT_NE(r.err.find("refused: no corner reached the bottom-right cell (x 426-640, y 320-480 px): hold the board there"),
		  std::string::npos)
		<< r.err;
	EXPECT_EQ(slurp(yaml), original);

	// Unreadable, dark and boardless images: each says why; nothing found, exit 1.
	spit(s / "text.jpg", "not a picture");
	ASSERT_TRUE(cv::imwrite(s / "dark.png", cv::Mat(cam.size, CV_8UC1, cv::Scalar(6))));
	r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --out " + yaml + " " + (s / "text.jpg") +
				    " " + (s / "dark.png") + " " + (s / "missing.png"));
	EXPECT_EQ(r.status, 1) << r.out << r.err;
	EXPECT_NE(r.out.find("text.jpg: unreadable: not an image OpenCV can decode"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("missing.png: unreadable: No such file or directory"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("dark.png: no board: too dark (mean grey 6 of 255, below 35)"), std::string::npos) << r.out;
	EXPECT_NE(r.err.find("refused: no 9x6 board found in any image"), std::string::npos) << r.err;
	EXPECT_EQ(slurp(yaml), original);

	// A file the loader refuses is not touched either.
	spit(yaml, "version: 2\n");
	r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --out " + yaml + corner);
	EXPECT_EQ(r.status, 1); // refused before the file is looked at
	EXPECT_EQ(slurp(yaml), "version: 2\n");

	// Bad usage.
	EXPECT_EQ(runBridgebox(s, "calibrate intrinsics --board 9 --square-m 0.03 x.png").status, 2);
	EXPECT_EQ(runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m -1 x.png").status, 2);
	EXPECT_EQ(runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03").status, 2);
	EXPECT_EQ(runBridgebox(s, "calibrate").status, 2);
}

TEST(CalibrateCli, FramesOfARecording)
{
	// The covering views as MJPG frames of a recording's camera (as a
	// camera that sends JPEG records them), plus two frames without a
	// board; --every 1 takes all of them.
	Scratch s;
	const std::string rec_path = s / "calib.mcap";
	{
		mcap::Writer w;
		ASSERT_EQ(w.open(rec_path, mcap::WriterOptions()), 0);
		const int ch = w.addChannel(rec::cameraTopic("bow"), rec::kFrameEncoding, 0, {{"input", "bow"}});
		ASSERT_GT(ch, 0);
		capture::FrameEncoder enc;
		std::vector<cv::Mat> views;
		for (const BoardPose &p : coveringPoses())
			views.push_back(drawPose(SynthCamera(), p));
		views.push_back(cv::Mat(views[0].size(), CV_8UC1, cv::Scalar(128)));
		for (size_t i = 0; i < views.size(); i++) {
			std::vector<uint8_t> jpeg, msg;
			ASSERT_TRUE(cv::imencode(".jpg", views[i], jpeg, {cv::IMWRITE_JPEG_QUALITY, 95}));
			capture::Frame f{};
			f.frame.hdr.t_meas_ns = 1000000000ull * (i + 1);
			f.frame.width = uint32_t(views[i].cols);
			f.frame.height = uint32_t(views[i].rows);
			f.frame.fourcc = BB_CAMERA_FOURCC_MJPG;
			f.frame.sequence = uint32_t(i);
			f.frame.hdr.seq = uint32_t(i);
			f.frame.bytes = uint32_t(jpeg.size());
			f.frame.dmabuf_fd = -1;
			f.frame.cpu = jpeg.data();
			ASSERT_EQ(enc.encode(f, &msg), 0);
			ASSERT_EQ(w.write(uint16_t(ch), f.frame.hdr.t_meas_ns, f.frame.hdr.t_meas_ns, msg.data(), msg.size()), 0);
		}
		ASSERT_EQ(w.close(), 0);
	}
	const std::string yaml = s / "bridgebox.yaml";
	CliRun r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --out " + yaml + " --recording " +
					   rec_path);
	ASSERT_EQ(r.status, 0) << r.out << r.err;
	EXPECT_NE(r.out.find("11 images"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("frame 0 (/camera/bow/frames): board found"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("frame 10 (/camera/bow/frames): no board: blurred"), std::string::npos) << r.out;
	const std::vector<double> k = numbersAfter(r.lastLines(3)[0], "fx fy cx cy: ");
	ASSERT_EQ(k.size(), 4u);
	EXPECT_NEAR(k[0], 600, 3);
	EXPECT_NEAR(k[2], 320, 3);
	// Every 4th frame: 0, 4, 8 - three views, refused for coverage or not,
	// but only those three are read.
	r = runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --recording " + rec_path + " --every 4");
	EXPECT_NE(r.out.find("3 images"), std::string::npos) << r.out;
	EXPECT_EQ(runBridgebox(s, "calibrate intrinsics --board 9x6 --square-m 0.03 --recording " + (s / "none.mcap"))
			  .status,
		  2);
}

// Container blocks ahead of a camera 1 deg to port and 5 deg down, with
// 0.5 px of noise on their pixels, through the command.
std::string pointsCsv(bool good)
{
	const cv::Matx33d K(1000, 0, 960, 0, 1000, 540, 0, 0, 1);
	const double yaw = 1 * CV_PI / 180, pitch = 5 * CV_PI / 180;
	const cv::Matx33d Rz(std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1);
	const cv::Matx33d Ry(std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch));
	const cv::Matx33d fwd(0, 0, 1, -1, 0, 0, 0, -1, 0);
	const cv::Matx33d R_c_s = (Rz * Ry * fwd).t();
	const cv::Vec3d cam(30, 0.5, 34);
	cv::RNG rng(14);
	std::string csv = "group,name,x_s_m,y_s_m,z_s_m,u_px,v_px\n";
	int b = 0;
	for (const cv::Vec3d &o : {cv::Vec3d(60, -12, 20), cv::Vec3d(80, 2, 20), cv::Vec3d(100, -9, 20)}) {
		int k = 0;
		for (double x : {0.0, 12.2})
			for (double y : {0.0, 7.3})
				for (double z : {0.0, 5.2}) {
					const cv::Vec3d p = o + cv::Vec3d(x, y, z);
					const cv::Vec3d q = R_c_s * (p - cam);
					double u = K(0, 0) * q[0] / q[2] + K(0, 2) + rng.gaussian(0.5);
					const double v = K(1, 1) * q[1] / q[2] + K(1, 2) + rng.gaussian(0.5);
					if (!good)
						u = 900 + 3 * k; // nonsense pixels
					char line[160];
					std::snprintf(line, sizeof line, "bay-%d,c%d,%.3f,%.3f,%.3f,%.2f,%.2f\n", 10 + 4 * b, k++,
						      p[0], p[1], p[2], u, v);
					csv += line;
				}
		b++;
	}
	return csv + "short,a,1,2,3,4,5\nshort,b,1,2,4,4,5\n";
}

TEST(CalibrateCli, ExtrinsicsWriteTheMounting)
{
	Scratch s;
	const std::string yaml = s / "bridgebox.yaml";
	std::string text = slurp(std::string(BB_SOURCE_DIR) + "/config/default.yaml");
	spit(yaml, text);
	spit(s / "points.csv", pointsCsv(true));
	const CliRun r = runBridgebox(s, "calibrate extrinsics --config " + yaml + " --points " + (s / "points.csv"));
	ASSERT_EQ(r.status, 0) << r.out << r.err;
	EXPECT_NE(r.out.find("short                  2  skipped: 2 points: at least 4 are needed"), std::string::npos)
		<< r.out;
	EXPECT_NE(r.out.find("deg to port of ahead"), std::string::npos);
	Config cfg;
	std::vector<ConfigError> errors;
	ASSERT_EQ(loadConfigFile(yaml, cfg, errors), 0);
	const auto &R = cfg.installation.camera.R_s_c;
	// The optical axis (third column) 1 deg to port, 5 deg down.
	EXPECT_NEAR(std::atan2(R[5], R[2]) * 180 / CV_PI, 1.0, 0.1);
	EXPECT_NEAR(std::asin(R[8]) * 180 / CV_PI, -5.0, 0.1);
	EXPECT_NEAR(cfg.installation.camera.p_s_sc_m[2], 34, 0.3);
	// The block R_s_c of default.yaml stays a block with its comment.
	EXPECT_NE(slurp(yaml).find("    R_s_c:                                  # looking straight ahead\n      - ["),
		  std::string::npos);

	// Nothing usable: exit 1, file untouched.
	const std::string before = slurp(yaml);
	spit(s / "bad.csv", pointsCsv(false));
	const CliRun bad = runBridgebox(s, "calibrate extrinsics --config " + yaml + " --points " + (s / "bad.csv"));
	EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
	EXPECT_NE(bad.out.find("bay-10"), std::string::npos);
	EXPECT_NE(bad.err.find("refused: no usable group of points (nothing written)"), std::string::npos) << bad.err;
	EXPECT_EQ(slurp(yaml), before);
	// A bad points file is a bad input file.
	spit(s / "junk.csv", "a,b,c\n");
	EXPECT_EQ(runBridgebox(s, "calibrate extrinsics --config " + yaml + " --points " + (s / "junk.csv")).status, 2);
	EXPECT_EQ(slurp(yaml), before);
}

} // namespace
} // namespace bb::vision::test
