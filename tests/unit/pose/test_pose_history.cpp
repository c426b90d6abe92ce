// SPDX-License-Identifier: MIT
// The pose module on its own: interpolation between stored states (exact at
// the ends and midway), the covariance a time between two states gets (the
// older, larger one before an update, not the update's), the bound of the
// history, and the extrinsics from the IMU's state to the ship and camera.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/pose/extrinsics.h>
#include <bb/pose/pose_history.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace bb;
using namespace bb::pose;

namespace {

constexpr double kLat = -25.4928, kLon = -48.4888;
constexpr uint64_t kMs = 1000000ULL;

// A state at t with isotropic attitude and position sigmas (rad, m) and no
// update at t (P_prior = P).
PoseSample sampleAt(uint64_t t_ns, double sigma_att_rad, double sigma_pos_m)
{
	PoseSample s;
	s.t_ns = t_ns;
	s.R_e_i = rotationEcefFromNed(kLat, kLon);
	s.p_e_ei_m = geodeticToEcef({kLat, kLon, 0.0});
	s.P.setZero();
	s.P.block<3, 3>(kPoseAtt, kPoseAtt) = Eigen::Matrix3d::Identity() * sigma_att_rad * sigma_att_rad;
	s.P.block<3, 3>(kPoseVel, kPoseVel) = Eigen::Matrix3d::Identity() * 0.01;
	s.P.block<3, 3>(kPosePos, kPosePos) = Eigen::Matrix3d::Identity() * sigma_pos_m * sigma_pos_m;
	s.P_prior = s.P;
	return s;
}

double sigmaPos(const PoseSample &s) { return std::sqrt(s.P(kPosePos, kPosePos)); }

} // namespace

TEST(PoseHistory, InterpolationIsExactAtTheEndsAndMidway)
{
	const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
	PoseSample a = sampleAt(1000 * kMs, 0.01, 2.0), b = sampleAt(1010 * kMs, 0.02, 3.0);
	b.R_e_i = a.R_e_i * Eigen::AngleAxisd(0.2, axis).toRotationMatrix();
	b.p_e_ei_m = a.p_e_ei_m + Eigen::Vector3d(10, -4, 2);
	a.v_e_ei_m_s = Eigen::Vector3d(1, 2, 3);
	b.v_e_ei_m_s = Eigen::Vector3d(3, 2, 1);
	PoseHistory h;
	h.push(a);
	h.push(b);

	PoseSample x;
	ASSERT_EQ(h.at(a.t_ns, &x), PoseHistory::Where::kWithin);
	EXPECT_EQ(x.t_ns, a.t_ns);
	EXPECT_TRUE(x.R_e_i.isApprox(a.R_e_i, 1e-15));
	EXPECT_EQ(x.p_e_ei_m, a.p_e_ei_m);
	EXPECT_EQ(x.P, a.P);
	ASSERT_EQ(h.at(b.t_ns, &x), PoseHistory::Where::kWithin);
	EXPECT_TRUE(x.R_e_i.isApprox(b.R_e_i, 1e-15));
	EXPECT_EQ(x.p_e_ei_m, b.p_e_ei_m);
	EXPECT_EQ(x.P, b.P);

	// Midway: half the rotation about the same axis (slerp), the mean
	// position and velocity, the mean covariance.
	ASSERT_EQ(h.at(1005 * kMs, &x), PoseHistory::Where::kWithin);
	EXPECT_EQ(x.t_ns, 1005 * kMs);
	const Eigen::Matrix3d R_half = a.R_e_i * Eigen::AngleAxisd(0.1, axis).toRotationMatrix();
	EXPECT_LT(rotationAngleBetween(x.R_e_i, R_half), 1e-12);
	EXPECT_LT((x.p_e_ei_m - (a.p_e_ei_m + Eigen::Vector3d(5, -2, 1))).norm(), 1e-6);
	EXPECT_LT((x.v_e_ei_m_s - Eigen::Vector3d(2, 2, 2)).norm(), 1e-12);
	EXPECT_TRUE(x.P.isApprox(0.5 * (a.P + b.P_prior), 1e-12));
	// A quarter of the way: a quarter of the rotation.
	ASSERT_EQ(h.at(1002500000ULL, &x), PoseHistory::Where::kWithin);
	EXPECT_LT(rotationAngleBetween(x.R_e_i, a.R_e_i * Eigen::AngleAxisd(0.05, axis).toRotationMatrix()), 1e-12);
}

TEST(PoseHistory, AQueryBeforeAnUpdateGetsTheOlderLargerSigma)
{
	// 200 Hz states over one second; the position sigma grows from 2.0 m
	// by the process noise until a GNSS fix at t_u = 1.5 s brings it to
	// 0.5 m. The state at t_u says both: propagated to t_u (P_prior, 2.05
	// m) and after the fix (P, 0.5 m).
	const uint64_t t_u = 1500 * kMs;
	PoseHistory h;
	for (uint64_t t = 1000 * kMs; t <= 2000 * kMs; t += 5 * kMs) {
		if (t < t_u) {
			h.push(sampleAt(t, 0.01, 2.0 + 0.1 * (double)(t - 1000 * kMs) * 1e-9));
		} else if (t == t_u) {
			PoseSample s = sampleAt(t, 0.01, 0.5);
			s.P_prior = sampleAt(t, 0.01, 2.05).P;
			h.push(s);
		} else {
			h.push(sampleAt(t, 0.01, 0.5 + 0.1 * (double)(t - t_u) * 1e-9));
		}
	}
	PoseSample x;
	// Well before the fix: the sigma of that time, not the current 0.55 m.
	ASSERT_EQ(h.at(1200 * kMs, &x), PoseHistory::Where::kWithin);
	EXPECT_NEAR(sigmaPos(x), 2.02, 1e-9);
	ASSERT_EQ(h.at(1201 * kMs, &x), PoseHistory::Where::kWithin);
	EXPECT_NEAR(sigmaPos(x), 2.0201, 1e-4);
	// Between the last state before the fix and the fix: still about 2 m.
	ASSERT_EQ(h.at(t_u - 2500000ULL, &x), PoseHistory::Where::kWithin);
	EXPECT_GT(sigmaPos(x), 2.0);
	EXPECT_LT(sigmaPos(x), 2.06);
	ASSERT_EQ(h.at(t_u - 1, &x), PoseHistory::Where::kWithin);
	EXPECT_GT(sigmaPos(x), 2.0);
	// At the fix and after it: the fix's certainty.
	ASSERT_EQ(h.at(t_u, &x), PoseHistory::Where::kWithin);
	EXPECT_NEAR(sigmaPos(x), 0.5, 1e-12);
	ASSERT_EQ(h.at(t_u + 2500000ULL, &x), PoseHistory::Where::kWithin);
	EXPECT_NEAR(sigmaPos(x), 0.5, 1e-3);
	// Every time between two states gets a covariance between theirs.
	for (uint64_t t = 1000 * kMs; t < 2000 * kMs; t += 1300000ULL) {
		ASSERT_EQ(h.at(t, &x), PoseHistory::Where::kWithin);
		const double s = sigmaPos(x);
		EXPECT_TRUE(t < t_u ? s >= 2.0 && s <= 2.05 + 1e-9 : s >= 0.5 && s <= 0.55 + 1e-9) << t << " " << s;
	}
}

TEST(PoseHistory, KeepsABoundedWindowAndSaysWhatIsOutside)
{
	PoseHistory h(1000 * kMs);
	PoseSample x;
	EXPECT_EQ(h.at(1000 * kMs, &x), PoseHistory::Where::kEmpty);
	for (uint64_t t = 1000 * kMs; t <= 4000 * kMs; t += 5 * kMs)
		h.push(sampleAt(t, 0.01, 1.0));
	EXPECT_EQ(h.newest().t_ns, 4000 * kMs);
	EXPECT_EQ(h.oldest().t_ns, 3000 * kMs);
	EXPECT_EQ(h.size(), 201u);
	EXPECT_EQ(h.at(2999 * kMs, &x), PoseHistory::Where::kBefore);
	EXPECT_EQ(x.t_ns, 2999 * kMs);
	EXPECT_EQ(h.at(4001 * kMs, &x), PoseHistory::Where::kAfter);
	EXPECT_EQ(x.t_ns, 4000 * kMs);
	// A state not newer than the newest restarts from its time.
	h.push(sampleAt(3500 * kMs, 0.01, 1.0));
	EXPECT_EQ(h.newest().t_ns, 3500 * kMs);
	EXPECT_EQ(h.at(3600 * kMs, &x), PoseHistory::Where::kAfter);
}

TEST(Extrinsics, PlaceTheShipAndTheCameraAndGiveNedSigmas)
{
	PoseSample x = sampleAt(1000 * kMs, 0.0, 0.0);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(kLat, kLon);
	// Chip axes NED; ship forward-left-up, heading 0: the ship in the chip
	// is (1, 0, 0), (0, -1, 0), (0, 0, -1).
	Extrinsics k;
	k.R_i_s = Eigen::Vector3d(1, -1, -1).asDiagonal();
	k.p_s_si_m = Eigen::Vector3d(20, 1, 5);
	k.R_s_c = Eigen::AngleAxisd(deg2rad(10), Eigen::Vector3d::UnitZ()).toRotationMatrix();
	k.p_s_sc_m = Eigen::Vector3d(60, -2, 25);
	x.P.block<3, 3>(kPosePos, kPosePos) = R_e_n * Eigen::Vector3d(1, 4, 9).asDiagonal() * R_e_n.transpose();
	x.P.block<3, 3>(kPoseAtt, kPoseAtt) =
		R_e_n * Eigen::Vector3d(1e-6, 4e-6, 9e-6).asDiagonal() * R_e_n.transpose();
	const PoseEstimate e = poseFromSample(x, k);
	EXPECT_TRUE(e.valid);
	EXPECT_EQ(e.t_ns, x.t_ns);
	EXPECT_TRUE(e.R_e_s.isApprox(x.R_e_i * k.R_i_s, 1e-15));
	EXPECT_LT((e.p_e_es_m - (x.p_e_ei_m - e.R_e_s * k.p_s_si_m)).norm(), 1e-9);
	EXPECT_TRUE(e.R_e_c.isApprox(e.R_e_s * k.R_s_c, 1e-15));
	EXPECT_LT((e.p_e_ec_m - (e.p_e_es_m + e.R_e_s * k.p_s_sc_m)).norm(), 1e-9);
	// The camera 40 m forward of the IMU, 3 m to starboard (2 m to
	// starboard, the IMU 1 m to port) and 20 m above it: heading north.
	const Eigen::Vector3d d_n = R_e_n.transpose() * (e.p_e_ec_m - x.p_e_ei_m);
	EXPECT_NEAR(d_n.x(), 40, 1e-6);
	EXPECT_NEAR(d_n.y(), 3, 1e-6);
	EXPECT_NEAR(d_n.z(), -20, 1e-6);
	EXPECT_NEAR(e.heading_deg, 0, 1e-9);
	EXPECT_NEAR(e.roll_deg, 0, 1e-9);
	EXPECT_LT((e.sigma_pos_ned_m - Eigen::Vector3d(1, 2, 3)).norm(), 1e-9);
	EXPECT_LT((e.sigma_att_ned_deg - Eigen::Vector3d(rad2deg(1e-3), rad2deg(2e-3), rad2deg(3e-3))).norm(), 1e-9);
}
