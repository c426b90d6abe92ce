// SPDX-License-Identifier: MIT
// The horizon detector on frames drawn here, independently of its code:
// a pixel is sea by the share of its 4x4 sub-samples whose rays (the
// pinhole formula, or cv::undistortPoints with distortion) have
// d . r > sin(dip), so the line sits exactly where the geometry puts it,
// antialiased. Checked: the
// angles within a tolerance and within 3 of the detector's own sigma; a
// shore over half the horizon does not pull the fit; black and grey frames
// are "not found" with a reason; bad arguments; the prior's band.
#include <bb/vision/horizon.h>

#include <opencv2/calib3d.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

namespace {

using bb::CameraModel;
using bb::vision::HorizonParams;
using bb::vision::HorizonPrior;
using bb::vision::HorizonResult;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180;
constexpr int kW = 640, kH = 360;

CameraModel camera(std::array<double, 5> dist = {0, 0, 0, 0, 0})
{
	const double f = 0.5 * kW / std::tan(30 * kDeg); // 60 degrees across
	return CameraModel(kW, kH, f, f, 0.5 * kW - 0.5, 0.5 * kH - 0.5, dist);
}

// Local down in camera axes for a camera pitched down by pitch and rolled
// (starboard down) by roll: the definitions of HorizonResult inverted.
Vector3d downFor(double pitch_rad, double roll_rad)
{
	return Vector3d(-std::sin(roll_rad) * std::cos(pitch_rad), std::cos(roll_rad) * std::cos(pitch_rad),
			std::sin(pitch_rad));
}

// What lies along a ray, as an sRGB colour; `elev` is the sine of the
// elevation above the local horizontal, `az` the tangent of the angle to
// the right of the optical axis.
using Look = std::function<cv::Vec3f(const Vector3d &r, double elev_rad, double az_rad, bool sea)>;

cv::Vec3f defaultLook(const Vector3d &, double elev, double, bool sea)
{
	if (sea)
		return {40, 70, 95};
	const double t = std::clamp(elev / 0.3, 0.0, 1.0); // brighter towards the horizon
	return cv::Vec3f(175 - 60 * t, 192 - 50 * t, 215 - 30 * t);
}

// Rays through pixels: the pinhole formula, or cv::undistortPoints.
std::vector<Vector3d> rays(const CameraModel &cam, const std::vector<cv::Point2f> &px)
{
	std::vector<cv::Point2f> xy;
	if (cam.distortion() == std::array<double, 5>{0, 0, 0, 0, 0}) {
		for (const cv::Point2f &p : px)
			xy.emplace_back((p.x - cam.cx()) / cam.fx(), (p.y - cam.cy()) / cam.fy());
	} else {
		cv::Mat K = (cv::Mat_<double>(3, 3) << cam.fx(), 0, cam.cx(), 0, cam.fy(), cam.cy(), 0, 0, 1);
		std::vector<double> dist(cam.distortion().begin(), cam.distortion().end());
		cv::undistortPoints(px, xy, K, dist, cv::noArray(), cv::noArray(),
				    cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-9));
	}
	std::vector<Vector3d> out;
	for (const cv::Point2f &p : xy)
		out.push_back(Vector3d(p.x, p.y, 1).normalized());
	return out;
}

// Draws the frame: each pixel's colour from its centre ray, sea or sky by
// the share of its 4x4 sub-samples below the horizon (only pixels within 3
// px of it have a share between 0 and 1); the sea gets a deterministic
// texture of +-8 levels.
std::vector<uint8_t> draw(const CameraModel &cam, const Vector3d &down, double dip_rad, const Look &look)
{
	const int ss = 4;
	std::vector<cv::Point2f> centres;
	for (int v = 0; v < kH; v++)
		for (int u = 0; u < kW; u++)
			centres.emplace_back((float)u, (float)v);
	const std::vector<Vector3d> r = rays(cam, centres);
	const double s = std::sin(dip_rad);
	std::vector<float> cover(r.size());
	std::vector<int> near;
	std::vector<cv::Point2f> sub;
	for (size_t i = 0; i < r.size(); i++) {
		const double g = r[i].dot(down) - s;
		cover[i] = g > 0 ? 1.0f : 0.0f;
		if (std::abs(g) < 3 / cam.fy()) {
			near.push_back((int)i);
			for (int j = 0; j < ss; j++)
				for (int k = 0; k < ss; k++)
					sub.emplace_back(centres[i].x - 0.5f + (k + 0.5f) / ss, centres[i].y - 0.5f + (j + 0.5f) / ss);
		}
	}
	const std::vector<Vector3d> rs = rays(cam, sub);
	for (size_t n = 0; n < near.size(); n++) {
		int below = 0;
		for (int k = 0; k < ss * ss; k++)
			below += rs[n * ss * ss + k].dot(down) > s;
		cover[near[n]] = float(below) / (ss * ss);
	}
	Vector3d fwd = Vector3d::UnitZ() - down.z() * down;
	fwd.normalize();
	const Vector3d right = down.cross(fwd);
	std::vector<uint8_t> rgb((size_t)kW * kH * 3);
	uint32_t noise = 12345;
	for (size_t i = 0; i < r.size(); i++) {
		noise = noise * 1664525u + 1013904223u;
		const float tex = float((noise >> 16) % 17) - 8.0f;
		// sin(elevation) and tan(azimuth) stand in for the angles (cheap
		// under QEMU; the looks only compare them with small thresholds).
		const double elev = -r[i].dot(down);
		const double az = r[i].dot(right) / r[i].dot(fwd);
		const cv::Vec3f sky = look(r[i], elev, az, false);
		const cv::Vec3f sea = look(r[i], elev, az, true) + cv::Vec3f(tex, tex, tex);
		const cv::Vec3f c = sky * (1 - cover[i]) + sea * cover[i];
		for (int k = 0; k < 3; k++)
			rgb[i * 3 + k] = (uint8_t)std::clamp(c[k] + 0.5f, 0.0f, 255.0f);
	}
	return rgb;
}

struct Case {
	double pitch_deg, roll_deg, height_m;
};

void expectAngles(const HorizonResult &r, const Case &c, double tol_deg)
{
	ASSERT_TRUE(r.found) << r.reason;
	const double ep = r.pitch_rad - c.pitch_deg * kDeg, er = r.roll_rad - c.roll_deg * kDeg;
	EXPECT_LT(std::abs(ep), tol_deg * kDeg) << "pitch error " << ep / kDeg << " deg";
	EXPECT_LT(std::abs(er), tol_deg * kDeg) << "roll error " << er / kDeg << " deg";
	EXPECT_LT(std::abs(ep), 3 * r.sigma_pitch_rad) << "pitch " << ep / kDeg << " sigma " << r.sigma_pitch_rad / kDeg;
	EXPECT_LT(std::abs(er), 3 * r.sigma_roll_rad) << "roll " << er / kDeg << " sigma " << r.sigma_roll_rad / kDeg;
	// An honest sigma is not absurdly wide either.
	EXPECT_LT(r.sigma_pitch_rad, 0.1 * kDeg);
	EXPECT_LT(r.sigma_roll_rad, 0.3 * kDeg);
}

TEST(Horizon, DipOfTheMeanSeaSphere)
{
	// acos(R / (R + h)) ~ sqrt(2 h / R): 20 m on 6371 km is 0.1436 deg.
	EXPECT_NEAR(bb::vision::horizonDip_rad(20, 6371000, 0) / kDeg, 0.14358, 1e-4);
	// Refraction flattens the earth: R / (1 - k), the dip by sqrt(1 - k).
	EXPECT_NEAR(bb::vision::horizonDip_rad(20, 6371000, 0.13), std::sqrt(0.87) * bb::vision::horizonDip_rad(20, 6371000, 0),
		    1e-7);
	EXPECT_EQ(bb::vision::horizonDip_rad(0, 6371000, 0), 0);
}

TEST(Horizon, KnownRollAndPitchWithinToleranceAndSigma)
{
	const CameraModel cam = camera();
	const HorizonParams p;
	for (const Case &c : {Case{0, 0, 20}, Case{3, -7, 10}, Case{-4, 9, 40}, Case{2, 4, 25}}) {
		SCOPED_TRACE(testing::Message() << "pitch " << c.pitch_deg << " roll " << c.roll_deg << " h " << c.height_m);
		const double dip = bb::vision::horizonDip_rad(c.height_m, p.earth_radius_m, 0);
		const auto rgb = draw(cam, downFor(c.pitch_deg * kDeg, c.roll_deg * kDeg), dip, defaultLook);
		HorizonResult r;
		ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, c.height_m, nullptr, p, &r), 0);
		expectAngles(r, c, 0.05);
		EXPECT_STREQ(r.reason, "ok");
		EXPECT_GT(r.span_frac, 0.9);
		EXPECT_NEAR(r.dip_rad, dip, 1e-12);
		// The overlay's end points lie on the drawn line.
		EXPECT_NEAR(r.a_px.x(), 0, 2);
		EXPECT_NEAR(r.b_px.x(), kW - 1, 2);
	}
}

TEST(Horizon, WithDistortionTheConeIsFittedInRaySpace)
{
	// Barrel distortion bends the line by several pixels at the edges: a
	// straight-line fit in pixels would be off, the ray fit is not.
	const CameraModel cam = camera({-0.28, 0.09, 0.0005, -0.0004, 0});
	const HorizonParams p;
	const Case c{-3, 8, 15};
	const double dip = bb::vision::horizonDip_rad(c.height_m, p.earth_radius_m, 0);
	const auto rgb = draw(cam, downFor(c.pitch_deg * kDeg, c.roll_deg * kDeg), dip, defaultLook);
	HorizonResult r;
	ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, c.height_m, nullptr, p, &r), 0);
	expectAngles(r, c, 0.05);
}

TEST(Horizon, ShoreOverHalfTheHorizonDoesNotPullTheFit)
{
	// Land on the left half: its waterline 0.25 deg below the horizon, a
	// flat top 0.6 deg above it (a straight wall as the simulator draws
	// shores: a second consistent line), dark green.
	const CameraModel cam = camera();
	const HorizonParams p;
	const Case c{1, -5, 20};
	const double dip = bb::vision::horizonDip_rad(c.height_m, p.earth_radius_m, 0);
	const Look shore = [dip](const Vector3d &r, double elev, double az, bool sea) {
		if (az < 0 && elev < 0.6 * kDeg - dip && elev > -dip - 0.25 * kDeg)
			return cv::Vec3f(60, 75, 50);
		return defaultLook(r, elev, az, sea);
	};
	const auto rgb = draw(cam, downFor(c.pitch_deg * kDeg, c.roll_deg * kDeg), dip, shore);
	HorizonResult r;
	ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, c.height_m, nullptr, p, &r), 0);
	expectAngles(r, c, 0.06);
	EXPECT_LT(r.span_frac, 0.6); // the sea half only
	EXPECT_GT(r.span_frac, 0.4);
}

TEST(Horizon, BlackAndGreyFramesAreNotFoundWithAReason)
{
	const CameraModel cam = camera();
	for (uint8_t level : {0, 128}) {
		std::vector<uint8_t> rgb((size_t)kW * kH * 3, level);
		HorizonResult r;
		ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, nullptr, HorizonParams{}, &r), 0);
		EXPECT_FALSE(r.found);
		EXPECT_NE(std::strstr(r.reason, "no contrast"), nullptr) << r.reason;
	}
}

TEST(Horizon, BadArgumentsAreEinval)
{
	const CameraModel cam = camera();
	std::vector<uint8_t> rgb((size_t)kW * kH * 3, 0);
	HorizonResult r;
	const HorizonParams p;
	EXPECT_EQ(bb::vision::detectHorizon(nullptr, kW, kH, cam, 20, nullptr, p, &r), -EINVAL);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, nullptr, p, nullptr), -EINVAL);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW - 2, kH, cam, 20, nullptr, p, &r), -EINVAL);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 0, nullptr, p, &r), -EINVAL);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, NAN, nullptr, p, &r), -EINVAL);
	HorizonPrior bad;
	bad.down_c = Vector3d(0, 2, 0);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, &bad, p, &r), -EINVAL);
	bad.down_c = Vector3d(0, 1, 0);
	bad.sigma_rad = 0;
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, &bad, p, &r), -EINVAL);
	const CameraModel no_focal(kW, kH, 0, 0, 320, 180, {0, 0, 0, 0, 0});
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, no_focal, 20, nullptr, p, &r), -EINVAL);
	bad.sigma_rad = 0.01;
	bad.down_c = Vector3d(NAN, 1, 0);
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, &bad, p, &r), -EINVAL);
	HorizonParams q;
	q.column_step_px = 0;
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, nullptr, q, &r), -EINVAL);
	q = HorizonParams{};
	q.refraction_k = 1;
	EXPECT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, nullptr, q, &r), -EINVAL);
}

TEST(Horizon, NoiseFramesNeverCrashAndRarelyFindALine)
{
	// Fuzz-like input: uniform noise, and noise in blocks (edges
	// everywhere). Whatever it returns must be a well-formed result.
	const CameraModel cam = camera();
	uint32_t x = 99;
	int found = 0;
	for (int frame = 0; frame < 6; frame++) {
		std::vector<uint8_t> rgb((size_t)kW * kH * 3);
		const int block = 1 << frame; // 1 .. 32 px
		for (int v = 0; v < kH; v++)
			for (int u = 0; u < kW; u++)
				for (int c = 0; c < 3; c++) {
					x = x * 1664525u + 1013904223u;
					rgb[((size_t)v * kW + u) * 3 + c] =
						(uint8_t)((x >> 24) ^ (uint32_t)(((v / block) * 131 + (u / block) * 71) & 0xff));
				}
		HorizonResult r;
		ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, nullptr, HorizonParams{}, &r), 0);
		ASSERT_NE(r.reason, nullptr);
		if (r.found) {
			found++;
			EXPECT_NEAR(r.down_c.norm(), 1, 1e-9);
			EXPECT_TRUE(std::isfinite(r.sigma_pitch_rad) && std::isfinite(r.sigma_roll_rad));
		}
	}
	EXPECT_LE(found, 1);
}

TEST(Horizon, ThePriorsBandIgnoresAHorizonLikeEdgeOutsideIt)
{
	// An overcast sky whose dark base ends in a straight line 4 deg above
	// the horizon, over the whole width: the first edge from the top of
	// every strip. Without a prior that line wins (or nothing is found); with the fused attitude
	// (0.3 deg sigma) it is outside the band and the horizon is found.
	const CameraModel cam = camera();
	const HorizonParams p;
	const Case c{-1, 6, 20};
	const double dip = bb::vision::horizonDip_rad(c.height_m, p.earth_radius_m, 0);
	const Look cloud = [](const Vector3d &r, double elev, double az, bool sea) {
		if (!sea && elev > 4 * kDeg)
			return cv::Vec3f(90, 95, 105);
		return defaultLook(r, elev, az, sea);
	};
	const Vector3d down = downFor(c.pitch_deg * kDeg, c.roll_deg * kDeg);
	const auto rgb = draw(cam, down, dip, cloud);
	HorizonResult r;
	ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, c.height_m, nullptr, p, &r), 0);
	EXPECT_FALSE(r.found && std::abs(r.pitch_rad - c.pitch_deg * kDeg) < 1 * kDeg); // the cloud base or nothing
	HorizonPrior prior;
	prior.down_c = (Eigen::AngleAxisd(0.4 * kDeg, Vector3d::UnitX()) * down).normalized(); // 0.4 deg off
	prior.sigma_rad = 0.3 * kDeg;
	ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, c.height_m, &prior, p, &r), 0);
	expectAngles(r, c, 0.05);
	EXPECT_LT(r.strips, kW / p.column_step_px + 1);
}

TEST(Horizon, APriorThatPutsTheHorizonOutsideTheImageSaysSo)
{
	const CameraModel cam = camera();
	const auto rgb = draw(cam, downFor(0, 0), 0.002, defaultLook);
	HorizonPrior prior;
	prior.down_c = downFor(-40 * kDeg, 0); // looking far up: the horizon is below the frame
	prior.sigma_rad = 0.01;
	HorizonResult r;
	ASSERT_EQ(bb::vision::detectHorizon(rgb.data(), kW, kH, cam, 20, &prior, HorizonParams{}, &r), 0);
	EXPECT_FALSE(r.found);
	EXPECT_NE(std::strstr(r.reason, "outside the image"), nullptr) << r.reason;
}

} // namespace
