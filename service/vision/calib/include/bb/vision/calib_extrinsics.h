// SPDX-License-Identifier: MIT
// The camera's mounting (installation.camera.R_s_c, p_s_sc_m) from known
// points of the ship and their pixels: the dissertation's deck-container
// method (spec §4.6), `bridgebox calibrate extrinsics` (docs/VISION.md
// "Calibration"). One cv::solvePnP per group of points (a container block),
// the groups' rotations averaged as rotations (Markley 2007), and the
// uncertainty of the mean. Pure computation: the caller reads the files.
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace bb::vision {

struct ShipPoint {
	std::string name;
	Eigen::Vector3d p_s_m = Eigen::Vector3d::Zero(); // in the ship frame s
	Eigen::Vector2d uv_px = Eigen::Vector2d::Zero(); // its pixel (distorted image)
	int line = 0;                                    // in the points file
};

struct PointGroup {
	std::string name;
	std::vector<ShipPoint> points;
};

/**
 * parsePointsCsv() - the points file: one point a line,
 * `group,name,x_s_m,y_s_m,z_s_m,u_px,v_px`; '#' starts a comment, blank
 * lines are skipped, a first line starting with "group," is a header.
 * @text:   the file's contents
 * @file:   its name, for the errors
 * @groups: receives the groups in the order they first appear
 * @errors: receives "FILE:LINE: reason" for each bad line
 *
 * Return: 0, or -EPROTO when a line is bad (wrong field count, a number
 * that does not parse or is not finite, |coordinate| > 10000 m, a pixel
 * beyond +-100000, an empty or too long group or point name, a point name
 * twice in one group), -ERANGE above 10000 points.
 */
int parsePointsCsv(std::string_view text, const std::string &file, std::vector<PointGroup> *groups,
		   std::vector<std::string> *errors);

struct CameraIntrinsics {
	std::array<double, 4> intrinsics_px{}; // fx fy cx cy
	std::array<double, 5> distortion{};    // k1 k2 p1 p2 k3
};

struct ExtrinsicsOptions {
	double max_rms_px = 3.0;          // a group's reprojection RMS above this is skipped
	double min_extent_ratio = 0.01;   // collinear / coplanar: singular value ratio of the points
	double ambiguity_ratio = 2.0;     // a coplanar group whose two IPPE poses fit within this ratio is skipped
};

struct GroupPose {
	std::string name;
	size_t points = 0;
	bool used = false;
	std::string reason;               // why skipped
	Eigen::Matrix3d R_s_c = Eigen::Matrix3d::Identity();
	Eigen::Vector3d p_s_sc_m = Eigen::Vector3d::Zero();
	double rms_px = 0.0;
	// Covariance of [rotation error (rad, ship axes: R = exp([e]x) R_true), p_s_sc_m (m)]
	// from the reprojection residuals through the projection's Jacobian.
	Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
	double dev_deg = 0.0, dev_m = 0.0; // from the mean
};

struct ExtrinsicsResult {
	std::vector<GroupPose> groups;    // every group, in order
	size_t used = 0;
	Eigen::Matrix3d R_s_c = Eigen::Matrix3d::Identity();
	Eigen::Vector3d p_s_sc_m = Eigen::Vector3d::Zero();
	Eigen::Vector3d sigma_rot_deg = Eigen::Vector3d::Zero(); // 1-sigma of the mean, about ship x, y, z
	Eigen::Vector3d sigma_p_m = Eigen::Vector3d::Zero();     // 1-sigma of the mean position
	std::string sigma_from;           // "spread of N groups / sqrt(N)" or "reprojection residuals"
};

/**
 * estimateExtrinsics() - the camera pose in the ship frame from @groups.
 *
 * Each group with at least 4 points that are neither collinear nor (when
 * coplanar) ambiguous: cv::solvePnP, EPnP (IPPE when coplanar) then
 * iterative refinement, with @cam; the pose must put every point in front
 * of the camera and fit within max_rms_px. The used groups' rotations are
 * averaged as rotations (meanRotation()), the positions by their mean; the
 * uncertainty is the groups' spread / sqrt(n) with two or more groups, else
 * the single group's covariance from its residuals.
 *
 * Return: the number of groups used (0: nothing usable, every group's
 * reason says why), or -EINVAL when a focal length is not positive.
 */
int estimateExtrinsics(const std::vector<PointGroup> &groups, const CameraIntrinsics &cam,
		       const ExtrinsicsOptions &opt, ExtrinsicsResult *out);

/**
 * meanRotation() - the rotation average of @R (not empty): the eigenvector
 * of the largest eigenvalue of sum q q^T over the rotations' unit
 * quaternions (Markley, Cheng, Crassidis, Oshman 2007), which does not
 * depend on the quaternions' signs. Weights @w (optional, same size) scale
 * each rotation's share.
 */
Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d> &R, const std::vector<double> &w = {});

} // namespace bb::vision
