// SPDX-License-Identifier: MIT
// The object tracker on synthetic trajectories: a floating object moving at
// constant velocity relative to a camera 20 m up, seen at 10 Hz through a
// 1280x720 camera with barrel distortion; every frame's pixel has 1 px
// noise, the attitude handed to the filter is off by 0.05 deg per axis and
// the camera heaves 0.2 m (white, as the filter assumes), the reported
// height is off by a constant 0.3 m (1-sigma). Over Monte Carlo runs: the initial
// position's NEES (3 dof) and the final state's (6 dof) are consistent,
// and the range error after 20 s shrinks as it must; a wild detection is
// gated; a pixel above the horizon cannot start a track.
#include <bb/vision/object_track.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using bb::CameraModel;
using bb::vision::ObjectTrack;
using bb::vision::TrackObservation;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180, kR = 6371000, kH = 20;

CameraModel camera()
{
	const double f = 640 / std::tan(30 * kDeg);
	return CameraModel(1280, 720, f, f, 639.5, 359.5, {-0.2, 0.05, 0, 0, 0});
}

// A camera looking along bearing b, pitched down 1 deg, rolling with t.
Matrix3d cameraAttitude(double b, double t_s)
{
	Matrix3d level; // camera x right (east), y down, z forward (north)
	level << 0, 0, 1, 1, 0, 0, 0, 1, 0;
	return Eigen::AngleAxisd(b, Vector3d::UnitZ()).toRotationMatrix() * level *
	       Eigen::AngleAxisd(-1 * kDeg, Vector3d::UnitX()).toRotationMatrix() *
	       Eigen::AngleAxisd(3 * kDeg * std::sin(0.6 * t_s), Vector3d::UnitZ()).toRotationMatrix();
}

// Box-Muller on mt19937_64 (std's normal_distribution is implementation-defined).
struct Noise {
	std::mt19937_64 rng;
	double normal()
	{
		const double u1 = (rng() >> 11) * 0x1.0p-53 + 1e-300, u2 = (rng() >> 11) * 0x1.0p-53;
		return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
	}
};

struct RunFigures {
	double nees0 = 0, nees_end = 0, range_err0 = 0, range_err_end = 0, sigma_range_end = 0;
	int gated = 0;
};

// One run: the object starts at range0 on bearing 20 deg, moves with v_n.
RunFigures run(double range0_m, const Vector3d &v_n, Noise *noise)
{
	const CameraModel cam = camera();
	const double b = 20 * kDeg;
	const double sigma_px = 1, sigma_att = 0.05 * kDeg;
	// On the sea sphere: the drop below the camera's horizontal.
	Vector3d p(range0_m * std::cos(b), range0_m * std::sin(b), 0);
	p.z() = kH + kR - std::sqrt(kR * kR - range0_m * range0_m);
	// The reported height is off by a constant (draft, tide), the camera
	// heaves about it each frame (white).
	const double height_bias = 0.3 * noise->normal();
	auto observe = [&](double t, const Vector3d &p_true, TrackObservation *o) {
		const Matrix3d R = cameraAttitude(b, t);
		Vector2d uv;
		const Vector3d heave(0, 0, 0.2 * noise->normal());
		if (!cam.project(R.transpose() * (p_true + heave), &uv))
			return false;
		o->uv_px = uv + sigma_px * Vector2d(noise->normal(), noise->normal());
		const Vector3d e(noise->normal(), noise->normal(), noise->normal());
		o->R_n_c = Eigen::AngleAxisd(sigma_att * e.norm(), e.normalized()).toRotationMatrix() * R;
		o->sigma_px = sigma_px;
		o->sigma_att_rad = sigma_att;
		o->camera_height_m = kH + height_bias;
		o->sigma_height_m = 0.3;
		o->sigma_heave_m = 0.2;
		return true;
	};
	RunFigures f;
	ObjectTrack tr;
	TrackObservation o;
	EXPECT_TRUE(observe(0, p, &o));
	// The truth moves at constant velocity: a small process noise keeps
	// the model matched (the default, for real objects, is wider).
	bb::vision::TrackParams params;
	params.accel_psd_m2_s3 = 1e-4;
	EXPECT_EQ(tr.init(0, cam, o, params), 0);
	const Vector3d e0 = tr.state().head<3>() - p;
	f.nees0 = e0.dot(tr.covariance().topLeftCorner<3, 3>().inverse() * e0);
	f.range_err0 = tr.range_m() - std::hypot(p.x(), p.y());
	for (int k = 1; k <= 200; k++) {
		const double t = 0.1 * k;
		const Vector3d pt = p + v_n * t;
		if (!observe(t, pt, &o))
			continue;
		const int ret = tr.update(t, cam, o);
		EXPECT_GE(ret, 0);
		f.gated += ret == 1;
	}
	Eigen::Matrix<double, 6, 1> x;
	x << p + v_n * 20, v_n;
	const Eigen::Matrix<double, 6, 1> e = tr.state() - x;
	f.nees_end = e.dot(tr.covariance().inverse() * e);
	f.range_err_end = tr.range_m() - std::hypot(x(0), x(1));
	f.sigma_range_end = tr.sigmaRange_m();
	return f;
}

TEST(ObjectTrack, ConsistentFromOneDetectionToTwentySeconds)
{
#ifdef BB_TEST_SLOW_BUILD
	const int runs = 15;
	const double nees6_lo = 1.5; // the mean of 15 runs spreads more
#else
	const int runs = 60;
	const double nees6_lo = 2.5;
#endif
	Noise noise{std::mt19937_64(11)};
	std::printf("range_m  init_err_rms_m  init_nees3  end_err_rms_m  end_sigma_m  end_nees6  gated\n");
	for (double range : {200.0, 500.0, 1000.0, 2000.0}) {
		double n0 = 0, n1 = 0, e0 = 0, e1 = 0, s1 = 0;
		int gated = 0;
		for (int i = 0; i < runs; i++) {
			// Closing at 3-5 m/s from ahead with a crossing component.
			const Vector3d v(-4 + noise.normal(), 1.5 * noise.normal(), 0);
			const RunFigures f = run(range, v, &noise);
			n0 += f.nees0 / runs;
			n1 += f.nees_end / runs;
			e0 += f.range_err0 * f.range_err0 / runs;
			e1 += f.range_err_end * f.range_err_end / runs;
			s1 += f.sigma_range_end / runs;
			gated += f.gated;
		}
		std::printf("%7.0f  %14.2f  %10.2f  %13.2f  %11.2f  %9.2f  %5d\n", range, std::sqrt(e0), n0, std::sqrt(e1), s1,
			    n1, gated);
		SCOPED_TRACE(testing::Message() << "range " << range);
		// Mean NEES of `runs` runs: 3 and 6 dof; wide enough for the
		// linearisation at 2 km (a pixel there is 5 % of the range) and
		// the small sample of the slow builds, narrow enough to catch a
		// covariance off by a factor of two.
		EXPECT_GT(n0, 1.5);
		EXPECT_LT(n0, 5.0);
		EXPECT_GT(n1, nees6_lo);
		EXPECT_LT(n1, 10.0);
		// Twenty seconds of bearings on a closing object beat the
		// single-frame sea-plane range.
		EXPECT_LT(std::sqrt(e1), std::sqrt(e0));
		EXPECT_LT(std::sqrt(e1), 0.03 * range + 1);
		EXPECT_LT(gated, runs * 200 / 100); // under 1 % of the detections (99.9 % gate)
	}
}

TEST(ObjectTrack, AWildDetectionIsGatedAndAPixelAboveTheHorizonStartsNothing)
{
	const CameraModel cam = camera();
	const Matrix3d R = cameraAttitude(0, 0);
	const Vector3d p(800, 0, kH + 800.0 * 800 / (2 * kR));
	Vector2d uv;
	ASSERT_TRUE(cam.project(R.transpose() * p, &uv));
	TrackObservation o;
	o.R_n_c = R;
	o.uv_px = uv;
	o.sigma_att_rad = 0.05 * kDeg;
	ObjectTrack tr;
	ASSERT_EQ(tr.init(0, cam, o), 0);
	EXPECT_NEAR(tr.range_m(), 800, 2);
	EXPECT_NEAR(tr.bearing_rad(), 0, 1e-3);
	o.uv_px = uv + Vector2d(0, 40); // 40 px off: another object
	EXPECT_EQ(tr.update(0.1, cam, o), 1);
	EXPECT_GT(tr.lastNis(), 13.8);
	o.uv_px = uv;
	EXPECT_EQ(tr.update(0.2, cam, o), 0);

	// The horizon at 20 m is 0.14 deg down; the camera looks 1 deg down,
	// so the image centre row is below it and row 300 above it.
	o.uv_px = Vector2d(640, 300);
	ObjectTrack sky;
	EXPECT_EQ(sky.init(0, cam, o), -ERANGE);
	EXPECT_FALSE(sky.started());
	o.uv_px = uv;
	o.sigma_px = 0;
	EXPECT_EQ(sky.init(0, cam, o), -EINVAL);
	o.sigma_px = 1;
	o.R_n_c = 2 * R;
	EXPECT_EQ(sky.init(0, cam, o), -EINVAL);
	o.R_n_c = R;
	EXPECT_EQ(sky.update(0, cam, o), -EINVAL); // not started
}

} // namespace
