// SPDX-License-Identifier: MIT
// solvePnP per group of ship points, the rotation mean over the groups and
// the uncertainty of the result.
#include <bb/vision/calib_extrinsics.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>

namespace bb::vision {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// The rotation vector of R (angle times axis, rad).
Eigen::Vector3d logRotation(const Eigen::Matrix3d &R)
{
	const Eigen::AngleAxisd aa(R);
	return aa.angle() * aa.axis();
}

struct Pnp {
	cv::Mat rvec, tvec; // p_c = R_c_s p_s + t
};

Eigen::Matrix3d rotationOf(const cv::Mat &rvec)
{
	cv::Mat R;
	cv::Rodrigues(rvec, R);
	Eigen::Matrix3d E;
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			E(r, c) = R.at<double>(r, c);
	return E;
}

// R_s_c and p_s_sc_m of a solvePnP pose.
void shipPose(const cv::Mat &rvec, const cv::Mat &tvec, Eigen::Matrix3d *R_s_c, Eigen::Vector3d *p_s_sc_m)
{
	const Eigen::Matrix3d R_c_s = rotationOf(rvec);
	const Eigen::Vector3d t(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
	*R_s_c = R_c_s.transpose();
	*p_s_sc_m = -R_c_s.transpose() * t;
}

double reprojectionRms(const std::vector<cv::Point3d> &obj, const std::vector<cv::Point2d> &img, const cv::Mat &K,
		       const cv::Mat &D, const cv::Mat &rvec, const cv::Mat &tvec, cv::Mat *jacobian,
		       std::vector<double> *residuals)
{
	std::vector<cv::Point2d> proj;
	if (jacobian)
		cv::projectPoints(obj, rvec, tvec, K, D, proj, *jacobian);
	else
		cv::projectPoints(obj, rvec, tvec, K, D, proj);
	double ss = 0;
	for (size_t i = 0; i < obj.size(); i++) {
		const cv::Point2d d = proj[i] - img[i];
		ss += d.dot(d);
		if (residuals) {
			residuals->push_back(d.x);
			residuals->push_back(d.y);
		}
	}
	return std::sqrt(ss / double(obj.size()));
}

// Covariance of [rotation error in s, p_s_sc_m] from the residuals: the
// 2N x 6 Jacobian of projectPoints with respect to rvec and tvec, the
// residual variance over 2N - 6 degrees of freedom, carried to the ship
// frame's quantities by a numerical Jacobian of shipPose().
Eigen::Matrix<double, 6, 6> poseCovariance(const cv::Mat &J, const std::vector<double> &res, const cv::Mat &rvec,
					   const cv::Mat &tvec)
{
	const int m = J.rows;
	Eigen::MatrixXd A(m, 6);
	for (int r = 0; r < m; r++)
		for (int c = 0; c < 6; c++)
			A(r, c) = J.at<double>(r, c);
	double ss = 0;
	for (double e : res)
		ss += e * e;
	const double dof = std::max(1, m - 6);
	const Eigen::Matrix<double, 6, 6> cov_rt =
		(ss / dof) * (A.transpose() * A).ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
	Eigen::Matrix3d R0;
	Eigen::Vector3d p0;
	shipPose(rvec, tvec, &R0, &p0);
	Eigen::Matrix<double, 6, 6> G;
	const double h = 1e-7;
	for (int k = 0; k < 6; k++) {
		cv::Mat r = rvec.clone(), t = tvec.clone();
		(k < 3 ? r : t).at<double>(k % 3) += h;
		Eigen::Matrix3d R;
		Eigen::Vector3d p;
		shipPose(r, t, &R, &p);
		G.block<3, 1>(0, k) = logRotation(R * R0.transpose()) / h;
		G.block<3, 1>(3, k) = (p - p0) / h;
	}
	return G * cov_rt * G.transpose();
}

std::string fmt(const char *f, double a, double b = 0)
{
	char buf[200];
	std::snprintf(buf, sizeof buf, f, a, b);
	return buf;
}

// Solve one group; false with g->reason when it cannot be used.
bool solveGroup(const PointGroup &grp, const cv::Mat &K, const cv::Mat &D, const ExtrinsicsOptions &opt,
		GroupPose *g)
{
	const size_t n = grp.points.size();
	if (n < 4) {
		g->reason = std::to_string(n) + " point" + (n == 1 ? "" : "s") + ": at least 4 are needed";
		return false;
	}
	Eigen::Vector3d mean = Eigen::Vector3d::Zero();
	for (const ShipPoint &p : grp.points)
		mean += p.p_s_m;
	mean /= double(n);
	Eigen::MatrixXd X(n, 3);
	for (size_t i = 0; i < n; i++)
		X.row(long(i)) = (grp.points[i].p_s_m - mean).transpose();
	const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues();
	if (!(s(0) > 1e-9) || s(1) < opt.min_extent_ratio * s(0)) {
		g->reason = "the points are collinear (or all the same): they do not fix a rotation about their line";
		return false;
	}
	const bool coplanar = s(2) < opt.min_extent_ratio * s(0);
	std::vector<cv::Point3d> obj;
	std::vector<cv::Point2d> img;
	for (const ShipPoint &p : grp.points) {
		obj.emplace_back(p.p_s_m.x(), p.p_s_m.y(), p.p_s_m.z());
		img.emplace_back(p.uv_px.x(), p.uv_px.y());
	}
	cv::Mat rvec, tvec;
	try {
		if (coplanar) {
			std::vector<cv::Mat> rvecs, tvecs;
			cv::Mat errs;
			const int sols = cv::solvePnPGeneric(obj, img, K, D, rvecs, tvecs, false, cv::SOLVEPNP_IPPE,
							     cv::noArray(), cv::noArray(), errs);
			if (sols < 1) {
				g->reason = "solvePnP (IPPE, coplanar points) found no pose";
				return false;
			}
			if (sols > 1) {
				const double e0 = errs.at<double>(0), e1 = errs.at<double>(1);
				if (e1 < std::max(opt.ambiguity_ratio * e0, opt.max_rms_px)) {
					g->reason = fmt("the points are coplanar and two mirrored poses fit them "
							"(%.2f and %.2f px): add a point off their plane",
							e0, e1);
					return false;
				}
			}
			rvec = rvecs[0];
			tvec = tvecs[0];
		} else if (!cv::solvePnP(obj, img, K, D, rvec, tvec, false, cv::SOLVEPNP_EPNP)) {
			g->reason = "solvePnP (EPnP) found no pose";
			return false;
		}
		cv::solvePnP(obj, img, K, D, rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
	} catch (const cv::Exception &e) {
		g->reason = std::string("solvePnP failed: ") + e.what();
		return false;
	}
	shipPose(rvec, tvec, &g->R_s_c, &g->p_s_sc_m);
	if (!g->R_s_c.allFinite() || !g->p_s_sc_m.allFinite()) {
		g->reason = "solvePnP gave no finite pose";
		return false;
	}
	const Eigen::Matrix3d R_c_s = g->R_s_c.transpose();
	for (const ShipPoint &p : grp.points)
		if ((R_c_s * (p.p_s_m - g->p_s_sc_m)).z() <= 0) {
			g->reason = "the pose puts point '" + p.name + "' behind the camera: check the pixels' order";
			return false;
		}
	cv::Mat J;
	std::vector<double> res;
	g->rms_px = reprojectionRms(obj, img, K, D, rvec, tvec, &J, &res);
	if (!(g->rms_px <= opt.max_rms_px)) {
		g->reason = fmt("reprojection RMS %.2f px above %.1f px: a point or its pixel is wrong", g->rms_px,
				opt.max_rms_px);
		return false;
	}
	g->cov = poseCovariance(J, res, rvec, tvec);
	return true;
}

} // namespace

Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d> &R, const std::vector<double> &w)
{
	Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
	for (size_t i = 0; i < R.size(); i++) {
		const Eigen::Vector4d q = Eigen::Quaterniond(R[i]).normalized().coeffs();
		M += (w.empty() ? 1.0 : w[i]) * q * q.transpose();
	}
	const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(M);
	const Eigen::Vector4d v = es.eigenvectors().col(3); // eigenvalues ascending
	return Eigen::Quaterniond(v(3), v(0), v(1), v(2)).normalized().toRotationMatrix();
}

int estimateExtrinsics(const std::vector<PointGroup> &groups, const CameraIntrinsics &cam,
		       const ExtrinsicsOptions &opt, ExtrinsicsResult *out)
{
	const auto &k = cam.intrinsics_px;
	if (!(k[0] > 0) || !(k[1] > 0))
		return -EINVAL;
	*out = ExtrinsicsResult();
	const cv::Mat K = (cv::Mat_<double>(3, 3) << k[0], 0, k[2], 0, k[1], k[3], 0, 0, 1);
	cv::Mat D(5, 1, CV_64F);
	for (int i = 0; i < 5; i++)
		D.at<double>(i) = cam.distortion[size_t(i)];
	std::vector<Eigen::Matrix3d> rots;
	Eigen::Vector3d psum = Eigen::Vector3d::Zero();
	for (const PointGroup &grp : groups) {
		GroupPose g;
		g.name = grp.name;
		g.points = grp.points.size();
		g.used = solveGroup(grp, K, D, opt, &g);
		if (g.used) {
			rots.push_back(g.R_s_c);
			psum += g.p_s_sc_m;
		}
		out->groups.push_back(g);
	}
	const size_t n = rots.size();
	out->used = n;
	if (!n)
		return 0;
	out->R_s_c = meanRotation(rots);
	out->p_s_sc_m = psum / double(n);
	// Spread of the groups about the mean (sample variance), and the
	// variance the residuals predict for one group; the mean's sigma is the
	// larger over sqrt(n): a few groups that agree by chance do not claim
	// more than their residuals allow.
	Eigen::Matrix<double, 6, 1> spread = Eigen::Matrix<double, 6, 1>::Zero(), model = spread;
	for (GroupPose &g : out->groups) {
		if (!g.used)
			continue;
		const Eigen::Vector3d e = logRotation(g.R_s_c * out->R_s_c.transpose());
		const Eigen::Vector3d d = g.p_s_sc_m - out->p_s_sc_m;
		g.dev_deg = e.norm() * kRadToDeg;
		g.dev_m = d.norm();
		spread.head<3>() += e.cwiseAbs2();
		spread.tail<3>() += d.cwiseAbs2();
		model += g.cov.diagonal();
	}
	model /= double(n);
	if (n >= 2)
		spread /= double(n - 1);
	Eigen::Matrix<double, 6, 1> var = n >= 2 ? spread.cwiseMax(model) : model;
	var /= double(n);
	out->sigma_rot_deg = var.head<3>().cwiseSqrt() * kRadToDeg;
	out->sigma_p_m = var.tail<3>().cwiseSqrt();
	out->sigma_from = n >= 2 ? "the larger of the spread of " + std::to_string(n) +
					   " groups and their residuals, / sqrt(" + std::to_string(n) + ")"
				 : "the reprojection residuals of the one group (Jacobian of projectPoints)";
	return int(n);
}

} // namespace bb::vision
