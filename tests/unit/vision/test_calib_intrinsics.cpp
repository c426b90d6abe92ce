// SPDX-License-Identifier: MIT
// bb_vision_calib's intrinsics on chessboards drawn through a known camera:
// the camera is recovered, a set in one corner of the image is refused with
// the cell named, and images without a board say why.
#include "synth_views.h"

#include <bb/vision/calib_intrinsics.h>

#include <opencv2/imgproc.hpp>

namespace bb::vision::test {
namespace {

std::vector<std::vector<cv::Point2f>> detectAll(const SynthCamera &cam, const std::vector<BoardPose> &poses)
{
	std::vector<std::vector<cv::Point2f>> views;
	for (const BoardPose &p : poses) {
		const BoardView v = detectBoard(drawPose(cam, p), {kCols, kRows});
		EXPECT_TRUE(v.found) << v.reason;
		if (v.found)
			views.push_back(v.corners_px);
	}
	return views;
}

TEST(CalibIntrinsics, RecoversTheDrawingCamera)
{
	const SynthCamera cam;
	const auto views = detectAll(cam, coveringPoses());
	ASSERT_EQ(views.size(), coveringPoses().size());
	IntrinsicsResult r;
	ASSERT_EQ(calibrateIntrinsics(views, cam.size, {kCols, kRows}, kSquare_m, IntrinsicsOptions(), &r), 0);
	EXPECT_TRUE(r.accepted()) << (r.refusals.empty() ? "" : r.refusals[0]);
	EXPECT_LT(r.rms_px, 0.3);
	// The drawing is exact to the anti-aliasing (1/16 px vertices, straight
	// edges between 8 points a side): 0.3 % of f, 1.5 px of the centre.
	EXPECT_NEAR(r.intrinsics_px[0], 600, 1.8);
	EXPECT_NEAR(r.intrinsics_px[1], 600, 1.8);
	EXPECT_NEAR(r.intrinsics_px[2], 320, 1.5);
	EXPECT_NEAR(r.intrinsics_px[3], 240, 1.5);
	EXPECT_NEAR(r.distortion[0], -0.2, 0.02);
	EXPECT_NEAR(r.distortion[1], 0.05, 0.1);
	for (const int n : r.cell_corners)
		EXPECT_GT(n, 0);
	EXPECT_FALSE(r.recalibrated);
	EXPECT_GT(r.spread_deg, 40);
	EXPECT_TRUE(r.hints.empty());
	// Tilts as drawn: +-35 deg about each axis (Rx Ry: the y tilt is seen
	// through the x tilt, 1 deg more).
	EXPECT_NEAR(r.tilt_x_max_deg, 35, 1.5);
	EXPECT_NEAR(r.tilt_x_min_deg, -35, 1.5);
	EXPECT_NEAR(r.tilt_y_max_deg, 35, 1.5);
	EXPECT_NEAR(r.tilt_y_min_deg, -35, 1.5);
	for (const ViewReport &v : r.views)
		EXPECT_LT(v.rms_px, 0.25) << v.index;
}

TEST(CalibIntrinsics, ACornerOfTheImageOnlyIsRefusedWithTheCellsNamed)
{
	const SynthCamera cam;
	const auto views = detectAll(cam, cornerPoses());
	ASSERT_EQ(views.size(), 4u);
	IntrinsicsResult r;
	ASSERT_EQ(calibrateIntrinsics(views, cam.size, {kCols, kRows}, kSquare_m, IntrinsicsOptions(), &r), 0);
	ASSERT_FALSE(r.accepted());
	std::string all;
	for (const std::string &s : r.refusals)
		all += s + "\n";
	EXPECT_NE(all.find("no corner reached the bottom-right cell"), std::string::npos) << all;
	EXPECT_NE(all.find("no corner reached the bottom-left cell (x 0-213, y 320-480 px)"), std::string::npos) << all;
	EXPECT_EQ(all.find("top-left cell"), std::string::npos) << all;
	EXPECT_GT(r.cell_corners[0], 0);
}

TEST(CalibIntrinsics, ParallelViewsAreRefused)
{
	const SynthCamera cam;
	std::vector<BoardPose> flat = coveringPoses();
	for (BoardPose &p : flat)
		p.tilt_x_deg = p.tilt_y_deg = 0;
	IntrinsicsResult r;
	ASSERT_EQ(calibrateIntrinsics(detectAll(cam, flat), cam.size, {kCols, kRows}, kSquare_m, IntrinsicsOptions(),
				      &r),
		  0);
	ASSERT_FALSE(r.accepted());
	EXPECT_NE(r.refusals.back().find("faces the same way"), std::string::npos) << r.refusals.back();
	ASSERT_EQ(r.hints.size(), 2u);
	EXPECT_NE(r.hints[0].find("no view tilted > 20 deg about the horizontal axis"), std::string::npos);
}

TEST(CalibIntrinsics, AnOutlierViewIsNamedAndDropped)
{
	const SynthCamera cam;
	auto views = detectAll(cam, coveringPoses());
	ASSERT_FALSE(views.empty());
	for (size_t i = 0; i < views[3].size(); i += 2)
		views[3][i] += cv::Point2f(2.5f, -2.0f); // a smeared view
	IntrinsicsResult r;
	ASSERT_EQ(calibrateIntrinsics(views, cam.size, {kCols, kRows}, kSquare_m, IntrinsicsOptions(), &r), 0);
	EXPECT_TRUE(r.views[3].outlier);
	for (size_t i = 0; i < r.views.size(); i++)
		EXPECT_EQ(r.views[i].outlier, i == 3) << i;
	EXPECT_TRUE(r.recalibrated);
	EXPECT_TRUE(r.accepted());
	EXPECT_LT(r.rms_px, 0.3);
}

TEST(CalibIntrinsics, TooFewViewsAndBadArguments)
{
	const SynthCamera cam;
	const auto views = detectAll(cam, {coveringPoses()[0], coveringPoses()[1]});
	IntrinsicsResult r;
	ASSERT_EQ(calibrateIntrinsics(views, cam.size, {kCols, kRows}, kSquare_m, IntrinsicsOptions(), &r), 0);
	ASSERT_FALSE(r.accepted());
	EXPECT_EQ(r.refusals[0], "2 views with a board: at least 3 are needed");
	EXPECT_EQ(calibrateIntrinsics(views, cam.size, {8, 6}, kSquare_m, IntrinsicsOptions(), &r), -EINVAL);
	EXPECT_EQ(calibrateIntrinsics(views, cam.size, {kCols, kRows}, 0, IntrinsicsOptions(), &r), -EINVAL);
}

TEST(CalibIntrinsics, ImagesWithoutABoardSayWhy)
{
	const SynthCamera cam;
	const cv::Mat sharp = drawPose(cam, coveringPoses()[4]);
	cv::Mat dark = sharp * 0.0, blurred, noise(cam.size, CV_8UC1);
	cv::randu(noise, 0, 255);
	cv::GaussianBlur(noise, blurred, cv::Size(0, 0), 12);
	dark += cv::Scalar(8);
	const BoardView d = detectBoard(dark, {kCols, kRows});
	EXPECT_FALSE(d.found);
	EXPECT_EQ(d.reason.rfind("too dark (mean grey 8 of 255, below 35)", 0), 0u) << d.reason;
	const BoardView b = detectBoard(blurred, {kCols, kRows});
	EXPECT_FALSE(b.found);
	EXPECT_EQ(b.reason.rfind("blurred (variance of the Laplacian", 0), 0u) << b.reason;
	const BoardView n = detectBoard(noise, {kCols, kRows});
	EXPECT_FALSE(n.found);
	EXPECT_NE(n.reason.find("no 9x6 board"), std::string::npos) << n.reason;
	// The board drawn is 9x6: asking for 8x6 finds none.
	EXPECT_FALSE(detectBoard(sharp, {8, 6}).found);
	EXPECT_TRUE(detectBoard(sharp, {kCols, kRows}).found);
	EXPECT_FALSE(detectBoard(cv::Mat(), {kCols, kRows}).found);
	EXPECT_FALSE(detectBoard(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {kCols, kRows}).found);
	EXPECT_FALSE(detectBoard(cv::Mat(100, 100, CV_8UC3, cv::Scalar(0)), {kCols, kRows}).found);
}

} // namespace
} // namespace bb::vision::test
