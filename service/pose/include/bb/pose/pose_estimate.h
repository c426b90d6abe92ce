// SPDX-License-Identifier: MIT
// The ship's and camera's pose at one time with its 1-sigma uncertainties:
// what the overlay draws from. Produced by the pose module (bb_pose) from
// the estimator's states; the overlay and the renderer depend on this, not
// on the filter. bb/fusion/fusion.h re-exports these names in bb::fusion.
#pragma once

#include <bb/core/geodesy.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace bb::pose {

// The state of the estimator that made the pose.
enum class FusionMode { kInitialising, kAligned, kDegraded, kFailed };

// Why the estimator is not simply ALIGNED (bits of PoseEstimate::reasons).
enum FusionReason : uint32_t {
	kReasonNoImu = 1u << 0,          // no IMU configured or IMU lost: no roll/pitch
	kReasonNoGnss = 1u << 1,         // no usable fix within gnss_timeout_s
	kReasonGnssRejected = 1u << 2,   // fixes arrive but fail the innovation gate
	kReasonGnssFrozen = 1u << 3,     // identical fixes while moving
	kReasonNoHeading = 1u << 4,      // no heading within heading_timeout_s
	kReasonHeadingRejected = 1u << 5,
	kReasonHeadingFrozen = 1u << 6,
	kReasonImuGap = 1u << 7,         // a gap in the IMU samples in the last second
	kReasonAligning = 1u << 8,       // waiting for IMU levelling, a fix and a heading
	kReasonGnssLate = 1u << 9,       // fixes arrive later than the largest delay horizon
	kReasonGnssSuspect = 1u << 10,   // fixes parted from the inertial motion (spoofing?): not fused
};

std::string reasonsText(uint32_t reasons); // "NO GNSS, HEADING FROZEN"
const char *modeName(FusionMode m);        // "INITIALISING", ...

// Ship and camera pose at one time, with 1-sigma uncertainties that belong
// to that time (a pose of the past carries the covariance the filter had
// then, not its current one).
struct PoseEstimate {
	bool valid = false;               // false before the first alignment
	uint64_t t_ns = 0;
	uint64_t extrapolated_ns = 0;     // beyond the newest IMU sample (0 if within)
	FusionMode mode = FusionMode::kInitialising;
	uint32_t reasons = 0;
	bool has_tilt = false;            // roll/pitch measured (false without an IMU)

	Eigen::Matrix3d R_e_s = Eigen::Matrix3d::Identity(); // ship axes -> ECEF
	Eigen::Vector3d p_e_es_m = Eigen::Vector3d::Zero();  // ship frame origin
	Eigen::Vector3d v_e_es_m_s = Eigen::Vector3d::Zero();
	Eigen::Matrix3d R_e_c = Eigen::Matrix3d::Identity(); // camera axes -> ECEF
	Eigen::Vector3d p_e_ec_m = Eigen::Vector3d::Zero();
	double roll_deg = 0, pitch_deg = 0, heading_deg = 0; // ZYX of the FRD ship body in NED
	Eigen::Vector3d sigma_att_ned_deg = Eigen::Vector3d::Zero(); // rotation error about N, E, D
	Eigen::Vector3d sigma_pos_ned_m = Eigen::Vector3d::Zero();
	Eigen::Matrix3d P_att_e = Eigen::Matrix3d::Zero();   // attitude error covariance, ECEF, rad^2
	Eigen::Matrix3d P_pos_e = Eigen::Matrix3d::Zero();   // IMU position covariance, ECEF, m^2
	double sigma_att_max_deg() const { return sigma_att_ned_deg.maxCoeff(); }
};

// The ellipsoidal height of the sea surface at the ship: her waterline
// (p_s_waterline_m, ship frame; midship at the draft) through the pose.
// Floating things (buoys, the sea grid, rings, the track, ships'
// waterlines) are drawn at this height plus their own height above the
// water, so the estimate's vertical error, which is the GNSS receiver's
// (metres), is the same in the camera and in the sea and cancels: what is
// left is the camera's known height above the water, from the installation
// (docs/FUSION.md, "The sea surface is a known plane").
double seaSurfaceHeight_m(const PoseEstimate &p, const Eigen::Vector3d &p_s_waterline_m);
// The same waterline point as latitude, longitude and that height.
Geodetic seaSurfacePoint(const PoseEstimate &p, const Eigen::Vector3d &p_s_waterline_m);

} // namespace bb::pose
