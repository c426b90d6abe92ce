// SPDX-License-Identifier: MIT
// bb_vision_calib's mounting from ship points: synthetic container blocks
// seen through a known camera with 0.5 px noise are recovered within the
// uncertainty the estimate reports; rotations are averaged as rotations;
// degenerate groups are named and skipped.
#include <bb/vision/calib_extrinsics.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <random>

namespace bb::vision {
namespace {

constexpr double kDeg = M_PI / 180;

// Looking straight ahead (the default R_s_c), turned 1 deg to port and 5 deg down.
Eigen::Matrix3d trueRotation()
{
	Eigen::Matrix3d fwd;
	fwd << 0, 0, 1, -1, 0, 0, 0, -1, 0;
	return (Eigen::AngleAxisd(1 * kDeg, Eigen::Vector3d::UnitZ()) *
		Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitY()))
		       .toRotationMatrix() *
	       fwd;
}

const Eigen::Vector3d kCamera_m(30.0, 0.5, 34.0); // bridge front, 34 m above the keel

CameraIntrinsics camera()
{
	return {{1000, 1000, 960, 540}, {-0.05, 0.01, 0, 0, 0}};
}

// A block of containers on deck: the 8 corners of a box of 12.2 x 7.3 x 5.2 m
// (two high, three wide) with its aft-starboard-bottom corner at @o.
std::vector<Eigen::Vector3d> block(const Eigen::Vector3d &o)
{
	std::vector<Eigen::Vector3d> v;
	for (double x : {0.0, 12.2})
		for (double y : {0.0, 7.3})
			for (double z : {0.0, 5.2})
				v.push_back(o + Eigen::Vector3d(x, y, z));
	return v;
}

PointGroup project(const std::string &name, const std::vector<Eigen::Vector3d> &pts, const Eigen::Matrix3d &R_s_c,
		   const Eigen::Vector3d &p_s_sc, double noise_px, std::mt19937 &rng)
{
	const CameraIntrinsics c = camera();
	const cv::Mat K = (cv::Mat_<double>(3, 3) << c.intrinsics_px[0], 0, c.intrinsics_px[2], 0, c.intrinsics_px[1],
			   c.intrinsics_px[3], 0, 0, 1);
	const cv::Mat D = cv::Mat(5, 1, CV_64F, const_cast<double *>(c.distortion.data())).clone();
	const Eigen::Matrix3d R_c_s = R_s_c.transpose();
	std::vector<cv::Point3d> pc;
	for (const Eigen::Vector3d &p : pts) {
		const Eigen::Vector3d q = R_c_s * (p - p_s_sc);
		pc.emplace_back(q.x(), q.y(), q.z());
	}
	std::vector<cv::Point2d> uv;
	cv::projectPoints(pc, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, uv);
	std::normal_distribution<double> n(0, noise_px);
	PointGroup g{name, {}};
	for (size_t i = 0; i < pts.size(); i++)
		g.points.push_back({"c" + std::to_string(i), pts[i], Eigen::Vector2d(uv[i].x + n(rng), uv[i].y + n(rng)),
				    int(i + 1)});
	return g;
}

std::vector<PointGroup> deck(std::mt19937 &rng, double noise_px = 0.5)
{
	return {project("bay-10", block({60, -12, 20}), trueRotation(), kCamera_m, noise_px, rng),
		project("bay-14", block({80, 2, 20}), trueRotation(), kCamera_m, noise_px, rng),
		project("bay-18", block({100, -9, 20}), trueRotation(), kCamera_m, noise_px, rng),
		project("bay-22", block({120, 4, 20}), trueRotation(), kCamera_m, noise_px, rng)};
}

// Rotation error of @R from the truth, about the ship axes (rad).
Eigen::Vector3d rotationError(const Eigen::Matrix3d &R)
{
	const Eigen::AngleAxisd aa(R * trueRotation().transpose());
	return aa.angle() * aa.axis();
}

void expectWithin3Sigma(const ExtrinsicsResult &r)
{
	const Eigen::Vector3d e = rotationError(r.R_s_c) / kDeg, d = r.p_s_sc_m - kCamera_m;
	for (int i = 0; i < 3; i++) {
		EXPECT_GT(r.sigma_rot_deg[i], 0);
		EXPECT_LT(std::fabs(e[i]), 3 * r.sigma_rot_deg[i]) << "axis " << i << " error " << e[i] << " deg";
		EXPECT_LT(std::fabs(d[i]), 3 * r.sigma_p_m[i]) << "axis " << i << " error " << d[i] << " m";
	}
}

TEST(CalibExtrinsics, FourBlocksWithHalfAPixelOfNoise)
{
	std::mt19937 rng(14);
	ExtrinsicsResult r;
	ASSERT_EQ(estimateExtrinsics(deck(rng), camera(), ExtrinsicsOptions(), &r), 4);
	for (const GroupPose &g : r.groups) {
		EXPECT_TRUE(g.used) << g.name << ": " << g.reason;
		EXPECT_LT(g.rms_px, 1.0) << g.name;
		EXPECT_GT(g.rms_px, 0.2) << g.name; // the noise is there
	}
	expectWithin3Sigma(r);
	// A useful calibration: a sigma under 0.1 deg per axis (below), the
	// error's length within twice the sigma's (the solver's last digits
	// differ between x86-64 and aarch64: 0.08 and 0.12 deg here), and the
	// position within 0.3 m.
	EXPECT_LT(rotationError(r.R_s_c).norm() / kDeg, 2 * r.sigma_rot_deg.norm());
	EXPECT_LT((r.p_s_sc_m - kCamera_m).norm(), 0.3);
	EXPECT_LT(r.sigma_rot_deg.maxCoeff(), 0.1);
	EXPECT_NE(r.sigma_from.find("4 groups"), std::string::npos);
	EXPECT_NEAR((r.R_s_c.transpose() * r.R_s_c - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

TEST(CalibExtrinsics, OneBlockTakesItsSigmaFromTheResiduals)
{
	// Over 20 seeds, error / sigma of one block (8 points: the residual
	// variance has 10 degrees of freedom, so error / sigma is Student-t):
	// its RMS near 1 (a sigma that is neither made up nor inflated) and at
	// most 4 of the 120 beyond 3 sigma (1.6 expected for t with 10 dof).
	double ss = 0;
	int n = 0, beyond = 0;
	for (unsigned seed = 1; seed <= 20; seed++) {
		std::mt19937 rng(seed);
		ExtrinsicsResult r;
		ASSERT_EQ(estimateExtrinsics({deck(rng)[1]}, camera(), ExtrinsicsOptions(), &r), 1);
		EXPECT_NE(r.sigma_from.find("residuals"), std::string::npos);
		const Eigen::Vector3d e = rotationError(r.R_s_c) / kDeg, d = r.p_s_sc_m - kCamera_m;
		for (int i = 0; i < 3; i++) {
			const double zr = e[i] / r.sigma_rot_deg[i], zp = d[i] / r.sigma_p_m[i];
			ss += zr * zr + zp * zp;
			beyond += (std::fabs(zr) > 3) + (std::fabs(zp) > 3);
			n += 2;
		}
	}
	const double rms = std::sqrt(ss / n);
	EXPECT_GT(rms, 0.7);
	EXPECT_LT(rms, 1.4);
	EXPECT_LE(beyond, 4);
}

TEST(CalibExtrinsics, RotationsAreAveragedAsRotations)
{
	// Groups 40 deg apart either side of the truth about the optical axis
	// and one more: the element-wise mean of the matrices is no rotation
	// (the loader would refuse it: R^T R - I far above 1e-3), the
	// rotation mean is the truth.
	const Eigen::Matrix3d R0 = trueRotation();
	const Eigen::Vector3d axis = R0.col(2);
	const std::vector<Eigen::Matrix3d> Rs = {Eigen::AngleAxisd(40 * kDeg, axis) * R0,
						 Eigen::AngleAxisd(-40 * kDeg, axis) * R0, R0};
	const Eigen::Matrix3d elementwise = (Rs[0] + Rs[1] + Rs[2]) / 3;
	EXPECT_GT((elementwise.transpose() * elementwise - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.1);
	const Eigen::Matrix3d m = meanRotation(Rs);
	EXPECT_LT(Eigen::AngleAxisd(m * R0.transpose()).angle(), 1e-9);
	EXPECT_NEAR((m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
	// Quaternion signs do not matter: q and -q are the same rotation.
	const Eigen::Matrix3d half = Eigen::AngleAxisd(179.9 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
	const Eigen::Matrix3d m2 = meanRotation({half, half});
	EXPECT_LT(Eigen::AngleAxisd(m2 * half.transpose()).angle(), 1e-9);
	// Weights move the mean towards the heavier rotation.
	const Eigen::Matrix3d w = meanRotation({Rs[0], R0}, {3, 1});
	EXPECT_LT(Eigen::AngleAxisd(w * Rs[0].transpose()).angle(), Eigen::AngleAxisd(w * R0.transpose()).angle());
}

TEST(CalibExtrinsics, ASpreadOfGroupsIsAveragedAsRotationsAndReported)
{
	// Two blocks whose points were surveyed in frames 20 deg apart: the
	// result is the rotation halfway, orthonormal, and each group's
	// deviation is 10 deg.
	std::mt19937 rng(3);
	const Eigen::Matrix3d Ra = Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitZ()) * trueRotation();
	const Eigen::Matrix3d Rb = Eigen::AngleAxisd(-10 * kDeg, Eigen::Vector3d::UnitZ()) * trueRotation();
	const std::vector<PointGroup> g = {project("a", block({60, -12, 20}), Ra, kCamera_m, 0.0, rng),
					   project("b", block({90, 2, 20}), Rb, kCamera_m, 0.0, rng)};
	ExtrinsicsResult r;
	ASSERT_EQ(estimateExtrinsics(g, camera(), ExtrinsicsOptions(), &r), 2);
	EXPECT_LT(rotationError(r.R_s_c).norm() / kDeg, 1e-3);
	EXPECT_NEAR(r.groups[0].dev_deg, 10, 1e-3);
	EXPECT_NEAR(r.groups[1].dev_deg, 10, 1e-3);
	EXPECT_NEAR(r.sigma_rot_deg.z(), 10, 1e-2); // spread 14.1 deg / sqrt(2)
}

TEST(CalibExtrinsics, DegenerateGroupsAreNamedAndSkipped)
{
	std::mt19937 rng(5);
	const std::vector<PointGroup> good = deck(rng);
	PointGroup three = good[0];
	three.name = "three";
	three.points.resize(3);
	PointGroup line{"line", {}};
	for (int i = 0; i < 6; i++)
		line.points.push_back({"p" + std::to_string(i), Eigen::Vector3d(60 + 5 * i, 0, 20),
				       Eigen::Vector2d(900 + 10 * i, 600), i + 1});
	PointGroup wrong = good[1];
	wrong.name = "wrong-pixels";
	std::swap(wrong.points[0].uv_px, wrong.points[7].uv_px);
	std::swap(wrong.points[2].uv_px, wrong.points[5].uv_px);
	// A far, small, flat face: two mirrored poses fit it as well.
	PointGroup flat{"flat", {}};
	{
		std::vector<Eigen::Vector3d> face;
		for (double y : {0.0, 2.4})
			for (double z : {0.0, 2.6})
				face.push_back(Eigen::Vector3d(900, y, z + 20));
		flat = project("flat", face, trueRotation(), kCamera_m, 0.3, rng);
	}
	ExtrinsicsResult r;
	ASSERT_EQ(estimateExtrinsics({three, line, wrong, flat}, camera(), ExtrinsicsOptions(), &r), 0);
	EXPECT_EQ(r.groups[0].reason, "3 points: at least 4 are needed");
	EXPECT_NE(r.groups[1].reason.find("collinear"), std::string::npos) << r.groups[1].reason;
	EXPECT_NE(r.groups[2].reason.find("reprojection RMS"), std::string::npos) << r.groups[2].reason;
	EXPECT_NE(r.groups[3].reason.find("two mirrored poses"), std::string::npos) << r.groups[3].reason;
	for (const GroupPose &g : r.groups)
		EXPECT_FALSE(g.used) << g.name;
	// With good groups beside them, the bad ones are skipped and the rest used.
	ASSERT_EQ(estimateExtrinsics({three, good[0], line, good[2]}, camera(), ExtrinsicsOptions(), &r), 2);
	EXPECT_FALSE(r.groups[0].used);
	EXPECT_TRUE(r.groups[1].used);
	EXPECT_EQ(estimateExtrinsics(good, {{0, 1000, 960, 540}, {}}, ExtrinsicsOptions(), &r), -EINVAL);
}

TEST(CalibExtrinsics, PointsBehindTheCameraAreRefused)
{
	// Ship points mirrored through the camera: a pinhole sees -v where it
	// sees v, so the pixels fit a pose with every point behind the lens.
	// EPnP starts in front (and then fits nothing: the RMS refuses it);
	// where a solver lands behind, the check names the point. Either way
	// the group is named and skipped.
	std::mt19937 rng(6);
	PointGroup g = deck(rng)[0];
	for (ShipPoint &p : g.points)
		p.p_s_m = 2 * kCamera_m - p.p_s_m;
	ExtrinsicsResult r;
	EXPECT_EQ(estimateExtrinsics({g}, camera(), ExtrinsicsOptions(), &r), 0);
	const std::string &why = r.groups[0].reason;
	EXPECT_TRUE(why.find("behind the camera") != std::string::npos ||
		    why.rfind("reprojection RMS", 0) == 0)
		<< why;
}

TEST(CalibExtrinsics, PointsFile)
{
	std::vector<PointGroup> g;
	std::vector<std::string> e;
	ASSERT_EQ(parsePointsCsv("group,name,x_s_m,y_s_m,z_s_m,u_px,v_px\n"
				 "# bay 10, aft face\n"
				 "bay-10, a, 60, -12, 20, 812.5, 640\n"
				 "\n"
				 "bay-10,b,60,-4.7,20,900,641 # a comment\r\n"
				 "bay-14,a,80,2,20,1000,600\n",
				 "p.csv", &g, &e),
		  0);
	ASSERT_EQ(g.size(), 2u);
	EXPECT_EQ(g[0].name, "bay-10");
	ASSERT_EQ(g[0].points.size(), 2u);
	EXPECT_EQ(g[0].points[1].name, "b");
	EXPECT_EQ(g[0].points[1].line, 5);
	EXPECT_DOUBLE_EQ(g[0].points[1].p_s_m.y(), -4.7);
	EXPECT_DOUBLE_EQ(g[0].points[0].uv_px.x(), 812.5);
	EXPECT_EQ(parsePointsCsv("a,b,1,2,3,4\n"
				 "a,b,1,2,nan,4,5\n"
				 "a,b,1,2,3e9,4,5\n"
				 ",b,1,2,3,4,5\n"
				 "a,c,1,2,3,4,5x\n"
				 "a,d,1,2,3,4,5\n"
				 "a,d,1,2,3,4,5\n",
				 "p.csv", &g, &e),
		  -EPROTO);
	ASSERT_EQ(e.size(), 6u);
	EXPECT_EQ(e[0], "p.csv:1: 6 fields, expected 7: group,name,x_s_m,y_s_m,z_s_m,u_px,v_px");
	EXPECT_EQ(e[1], "p.csv:2: z_s_m: 'nan' is not a number in range (+-10000 m)");
	EXPECT_EQ(e[2], "p.csv:3: z_s_m: '3e9' is not a number in range (+-10000 m)");
	EXPECT_EQ(e[3], "p.csv:4: group and point names must be 1 to 64 characters");
	EXPECT_EQ(e[4], "p.csv:5: v_px: '5x' is not a number in range (+-100000 px)");
	EXPECT_EQ(e[5], "p.csv:7: point 'd' appears twice in group 'a'");
	// Garbage never crashes.
	std::string junk;
	std::mt19937 rng(1);
	static const char kChars[] = "a,b,1.-e\n#\0\xff\r";
	for (int i = 0; i < 20000; i++)
		junk += kChars[rng() % (sizeof kChars - 1)];
	parsePointsCsv(junk, "junk", &g, &e);
}

} // namespace
} // namespace bb::vision
