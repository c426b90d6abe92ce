// SPDX-License-Identifier: MIT
// bb_vision_marks without the renderer: association (gate, colour,
// swapped and ambiguous pairs), the template tracker on synthetic frames
// (following a moving mark, no template update while it is occluded), and
// bad arguments.
#include <bb/vision/marks.h>
#include <bb/vision/template_tracker.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cerrno>
#include <cmath>
#include <random>

using namespace bb::vision;

namespace {

MarkDetection det(float u, float v, MarkColour c, float sigma = 1)
{
	MarkDetection d;
	d.u_px = u;
	d.v_px = v;
	d.colour = c;
	d.sigma_px = sigma;
	return d;
}

MarkTarget target(int id, float u, float v, MarkColour c, float sigma_px = 5)
{
	MarkTarget t;
	t.id = id;
	t.u_px = u;
	t.v_px = v;
	t.colour = c;
	t.cov_px2[0] = t.cov_px2[2] = sigma_px * sigma_px;
	t.cov_px2[1] = 0;
	return t;
}

int pairedDetection(const AssociationResult &r, int id)
{
	for (const MarkPair &p : r.pairs)
		if (p.target_id == id)
			return p.detection;
	return -1;
}

// A rough sea: a blue-grey with deterministic noise; a red mark drawn on it.
cv::Mat seaFrame(int frame, cv::Point2f mark, bool occluded)
{
	cv::Mat img(240, 320, CV_8UC3);
	std::mt19937 rng(100 + frame);
	std::uniform_int_distribution<int> noise(-12, 12);
	for (int y = 0; y < img.rows; y++)
		for (int x = 0; x < img.cols; x++) {
			const int n = noise(rng);
			img.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uint8_t>(40 + n), cv::saturate_cast<uint8_t>(75 + n),
							   cv::saturate_cast<uint8_t>(95 + n));
		}
	// A can with a white band, so the template has structure.
	const cv::Rect body((int)std::lround(mark.x) - 6, (int)std::lround(mark.y) - 9, 12, 18);
	cv::rectangle(img, body, cv::Scalar(200, 20, 15), cv::FILLED);
	cv::rectangle(img, cv::Rect(body.x, body.y + 6, 12, 4), cv::Scalar(220, 220, 215), cv::FILLED);
	if (occluded) // a grey mast passing in front, right to left, 2 px a frame
		cv::rectangle(img, cv::Rect(body.x + 14 - 2 * (frame - 14), body.y - 6, 4, 30), cv::Scalar(90, 90, 95),
			      cv::FILLED);
	return img;
}

} // namespace

TEST(MarksAssociate, NearestInGateWithColour)
{
	const std::vector<MarkDetection> d = {det(100, 50, MarkColour::kRed), det(300, 52, MarkColour::kGreen),
					      det(600, 40, MarkColour::kYellow)};
	const std::vector<MarkTarget> t = {target(7, 102, 51, MarkColour::kRed), target(8, 298, 50, MarkColour::kGreen)};
	AssociationResult r;
	ASSERT_EQ(associate(d, t, {}, &r), 0);
	EXPECT_EQ(pairedDetection(r, 7), 0);
	EXPECT_EQ(pairedDetection(r, 8), 1);
	ASSERT_EQ(r.unassociated.size(), 1u);
	EXPECT_EQ(r.unassociated[0], 2);
	EXPECT_EQ(r.ambiguous, 0);
}

TEST(MarksAssociate, SwappedPredictionsFollowTheColours)
{
	// The pose is off so that each prediction is closer to the other
	// mark's detection: colour keeps the ids right.
	const std::vector<MarkDetection> d = {det(100, 50, MarkColour::kRed), det(112, 50, MarkColour::kGreen)};
	const std::vector<MarkTarget> t = {target(1, 110, 50, MarkColour::kRed, 6),
					   target(2, 102, 50, MarkColour::kGreen, 6)};
	AssociationResult r;
	ASSERT_EQ(associate(d, t, {}, &r), 0);
	EXPECT_EQ(pairedDetection(r, 1), 0);
	EXPECT_EQ(pairedDetection(r, 2), 1);
	// Without colours the same geometry pairs them the wrong way round,
	// which is what the colour rule is for.
	std::vector<MarkTarget> blind = t;
	for (MarkTarget &x : blind)
		x.colour = MarkColour::kUnknown;
	std::vector<MarkDetection> grey = d;
	for (MarkDetection &x : grey)
		x.colour = MarkColour::kUnknown;
	ASSERT_EQ(associate(grey, blind, {}, &r), 0);
	EXPECT_EQ(pairedDetection(r, 1), 1);
	EXPECT_EQ(pairedDetection(r, 2), 0);
}

TEST(MarksAssociate, TwoTargetsInOneGateAreAmbiguous)
{
	// Two red marks predicted 3 px apart, one detection between them.
	const std::vector<MarkDetection> d = {det(101.5f, 50, MarkColour::kRed)};
	const std::vector<MarkTarget> t = {target(1, 100, 50, MarkColour::kRed), target(2, 103, 50, MarkColour::kRed)};
	AssociationResult r;
	ASSERT_EQ(associate(d, t, {}, &r), 0);
	EXPECT_TRUE(r.pairs.empty());
	EXPECT_EQ(r.ambiguous, 2);
	EXPECT_TRUE(r.unassociated.empty()); // near charted marks: no new object
	// Well apart it is decided.
	const std::vector<MarkTarget> far = {target(1, 100, 50, MarkColour::kRed), target(2, 125, 50, MarkColour::kRed)};
	ASSERT_EQ(associate(d, far, {}, &r), 0);
	EXPECT_EQ(pairedDetection(r, 1), 0);
	EXPECT_EQ(r.ambiguous, 0);
}

TEST(MarksAssociate, GateAndBadCovariance)
{
	const std::vector<MarkDetection> d = {det(140, 50, MarkColour::kRed)};
	std::vector<MarkTarget> t = {target(1, 100, 50, MarkColour::kRed, 5)}; // 8 sigma away
	AssociationResult r;
	ASSERT_EQ(associate(d, t, {}, &r), 0);
	EXPECT_TRUE(r.pairs.empty());
	EXPECT_EQ(r.unassociated.size(), 1u);
	t[0].cov_px2[1] = 30; // uv^2 > uu vv
	EXPECT_EQ(associate(d, t, {}, &r), -EINVAL);
	t[0].cov_px2[1] = 0;
	t[0].cov_px2[0] = NAN;
	EXPECT_EQ(associate(d, t, {}, &r), -EINVAL);
	t[0].cov_px2[0] = 25;
	EXPECT_EQ(associate(d, t, {}, nullptr), -EINVAL);
	AssociationParams bad;
	bad.gate_chi2 = -1;
	EXPECT_EQ(associate(d, t, bad, &r), -EINVAL);
}

TEST(MarksAssociate, LightsMatchAnyColour)
{
	MarkDetection l = det(100, 50, MarkColour::kWhite);
	l.light = true;
	EXPECT_TRUE(coloursCompatible(MarkColour::kBlackYellow, l));
	EXPECT_FALSE(coloursCompatible(MarkColour::kGreen, det(0, 0, MarkColour::kRed)));
	EXPECT_TRUE(coloursCompatible(MarkColour::kBlackYellow, det(0, 0, MarkColour::kYellow)));
}

TEST(MarksTracker, FollowsAMovingMarkAndKeepsItsTemplateWhenOccluded)
{
	TrackerParams p;
	p.grabcut_every = 1;
	p.lost_after = 12; // the occluder stays 9 frames
	TemplateTracker tr(p);
	auto at = [](int f) { return cv::Point2f(60 + 4.0f * f, 80 + 1.5f * f); };
	cv::Mat f0 = seaFrame(0, at(0), false);
	const cv::Rect box((int)std::lround(at(0).x) - 8, (int)std::lround(at(0).y) - 11, 16, 22);
	ASSERT_EQ(tr.start(f0.data, f0.cols, f0.rows, box), 0);
	int updates_clear = 0, updates_occluded = 0, found_occluded = 0, grabcuts = 0;
	double worst = 0;
	for (int f = 1; f <= 30; f++) {
		const bool occluded = f >= 14 && f <= 22;
		const bool over_body = f >= 16 && f <= 22; // the mast overlaps the can itself
		cv::Mat img = seaFrame(f, at(f), occluded);
		// The prediction: the last position plus the last motion (a
		// constant-velocity guess, 2 px off), as the filter would give.
		const float pred[2] = {at(f).x + 2, at(f).y - 1};
		TrackStep s;
		ASSERT_EQ(tr.update(img.data, img.cols, img.rows, pred, &s), 0) << f;
		grabcuts += s.grabcut_ran;
		if (over_body) {
			// Still found (the guard, not the score threshold, must keep
			// the mast out of the template).
			found_occluded += s.found && s.grabcut_ran;
			updates_occluded += s.template_updated;
			continue;
		}
		ASSERT_TRUE(s.found) << "frame " << f << " score " << s.score;
		updates_clear += s.template_updated;
		worst = std::max(worst, (double)std::hypot(s.u_px - at(f).x, s.v_px - at(f).y));
	}
	EXPECT_LT(worst, 1.5);
	EXPECT_GT(grabcuts, 10);
	EXPECT_GE(updates_clear, 1);
	EXPECT_GE(found_occluded, 4);
	EXPECT_EQ(updates_occluded, 0);
	EXPECT_FALSE(tr.lost());
}

TEST(MarksTracker, LostAfterBadFrames)
{
	TrackerParams p;
	p.lost_after = 3;
	TemplateTracker tr(p);
	cv::Mat f0 = seaFrame(0, {100, 100}, false);
	ASSERT_EQ(tr.start(f0.data, f0.cols, f0.rows, cv::Rect(92, 89, 16, 22)), 0);
	cv::Mat empty(f0.size(), CV_8UC3, cv::Scalar(40, 75, 95));
	TrackStep s;
	for (int i = 0; i < 3; i++)
		ASSERT_EQ(tr.update(empty.data, empty.cols, empty.rows, nullptr, &s), 0);
	EXPECT_TRUE(tr.lost());
	EXPECT_EQ(tr.update(f0.data, f0.cols, f0.rows, nullptr, &s), -ENODATA);
}

TEST(MarksBadArguments, Einval)
{
	std::vector<uint8_t> img(64 * 48 * 3, 50);
	std::vector<MarkDetection> out;
	EXPECT_EQ(detectMarks(nullptr, 64, 48, {}, {}, &out), -EINVAL);
	EXPECT_EQ(detectMarks(img.data(), 64, 48, {}, {}, nullptr), -EINVAL);
	EXPECT_EQ(detectMarks(img.data(), 8, 48, {}, {}, &out), -EINVAL);
	EXPECT_EQ(detectMarks(img.data(), 64, 100000, {}, {}, &out), -EINVAL);
	MarkSearch band;
	band.row_begin = 10, band.row_end = 60; // beyond the image
	EXPECT_EQ(detectMarks(img.data(), 64, 48, band, {}, &out), -EINVAL);
	MarkSearch roi;
	roi.rois.push_back({10, 10, 0});
	EXPECT_EQ(detectMarks(img.data(), 64, 48, roi, {}, &out), -EINVAL);
	roi.rois[0] = {NAN, 10, 5};
	EXPECT_EQ(detectMarks(img.data(), 64, 48, roi, {}, &out), -EINVAL);
	MarkParams p;
	p.bg_median_cells = 4;
	EXPECT_EQ(detectMarks(img.data(), 64, 48, {}, p, &out), -EINVAL);
	// A flat image is a valid input with nothing in it.
	EXPECT_EQ(detectMarks(img.data(), 64, 48, {}, {}, &out), 0);

	TemplateTracker tr;
	TrackStep s;
	EXPECT_EQ(tr.update(img.data(), 64, 48, nullptr, &s), -ENODATA);
	EXPECT_EQ(tr.start(nullptr, 64, 48, cv::Rect(1, 1, 8, 8)), -EINVAL);
	EXPECT_EQ(tr.start(img.data(), 64, 48, cv::Rect(60, 1, 8, 8)), -EINVAL); // outside
	EXPECT_EQ(tr.start(img.data(), 64, 48, cv::Rect(1, 1, 2, 8)), -EINVAL);
	ASSERT_EQ(tr.start(img.data(), 64, 48, cv::Rect(1, 1, 8, 8)), 0);
	EXPECT_EQ(tr.update(img.data(), 64, 40, nullptr, &s), -EINVAL); // another size
	const float bad[2] = {NAN, 3};
	EXPECT_EQ(tr.update(img.data(), 64, 48, bad, &s), -EINVAL);
	EXPECT_EQ(tr.update(img.data(), 64, 48, nullptr, nullptr), -EINVAL);
}

TEST(MarksDetect, GarbageDoesNotCrash)
{
	// Random bytes, random bands and ROIs: any return, no crash (ASan).
	std::mt19937 rng(5);
	std::vector<uint8_t> img(96 * 64 * 3);
	for (int k = 0; k < 30; k++) {
		for (uint8_t &b : img)
			b = (uint8_t)rng();
		MarkSearch s;
		s.row_begin = (int)(rng() % 64);
		s.row_end = (int)(rng() % 70);
		s.rois.push_back({(float)(rng() % 300) - 100.0f, (float)(rng() % 300) - 100.0f, 1.0f + rng() % 50});
		std::vector<MarkDetection> out;
		const int n = detectMarks(img.data(), 96, 64, s, {}, &out);
		if (n >= 0)
			EXPECT_EQ((size_t)n, out.size());
		else
			EXPECT_EQ(n, -EINVAL);
	}
}
