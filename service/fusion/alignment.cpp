// SPDX-License-Identifier: MIT
// Starting the filter: level the accelerometers, take the heading from the
// heading sensor and position and velocity from a fix, and set the initial
// covariance (docs/FUSION.md, 4). And restarting its position from a fix when
// the receiver has been rejected for too long (resetToGnss).
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "gnss_fix.h"
#include "measurement_models.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

namespace {

// A position taken from a fix is the antenna's minus the lever arm turned by
// the estimated attitude: its error is the fix's plus S datt, S the position
// model's attitude block. Dropped, the pair (position, attitude) would look
// independently known, and the next fixes would "measure" the attitude
// through the lever arm from nothing: with the antenna 60 m forward and 24 m
// up and 0.1 m of white fix noise the filter claimed roll to 0.3 degrees and
// was 0.9 degrees off (the envelope's lever-arm diagnosis).
void correlatePositionWithAttitude(Covariance &P, const Eigen::Matrix3d &S)
{
	const Eigen::Matrix<double, 3, kStates> SPa = S * P.middleRows<3>(kAtt);
	// Every state's covariance with the attitude carries over, the
	// position's own (with the fix's error) is already in place.
	P.middleRows<3>(kPos) += SPa;
	P.middleCols<3>(kPos) += SPa.transpose();
	P.block<3, 3>(kPos, kPos) -= SPa.middleCols<3>(kPos) + SPa.middleCols<3>(kPos).transpose();
	P.block<3, 3>(kPos, kPos) += S * P.block<3, 3>(kAtt, kAtt) * S.transpose();
}

} // namespace

bool Fusion::tryAlign(const bb_imu_sample &s)
{
	// Level over the last align_s of samples: a window that ends without a
	// fix and a heading starts again, so the tilt is that of the moment of
	// alignment, not the mean of a long wait while the ship rolls.
	if (align_n_ > 0 && sec(s.hdr.t_meas_ns, align_first_ns_) > p_.align_s && (!have_fix_ || !have_heading_))
		align_n_ = 0;
	if (align_n_ == 0) {
		align_first_ns_ = s.hdr.t_meas_ns;
		align_accel_sum_.setZero();
	}
	align_accel_sum_ += vec(s.accel_m_s2);
	align_n_++;
	// Measurements older than the window are of no use any more.
	while (!pending_.empty() && pending_.begin()->first < align_first_ns_)
		pending_.erase(pending_.begin());
	if (sec(s.hdr.t_meas_ns, align_first_ns_) < p_.align_s || !have_fix_ || !have_heading_)
		return false;
	double psi;
	if (!trueHeading(last_heading_, &psi))
		return false;

	const Eigen::Matrix3d R_s_b = rotationShipFromBody();
	const Eigen::Matrix3d R_b_i = R_s_b.transpose() * p_.R_s_imu;
	const Eigen::Vector3d f_b = R_b_i * (align_accel_sum_ / align_n_);
	EulerZyx e;
	e.roll_rad = std::atan2(-f_b.y(), -f_b.z());
	e.pitch_rad = std::atan2(f_b.x(), std::hypot(f_b.y(), f_b.z()));
	e.yaw_rad = psi;
	const Eigen::Matrix3d R_n_b = rotationFromEulerZyx(e);
	const bb_gnss_fix &f = last_fix_;
	const double h = std::isnan(ellipsoidHeight(f)) ? 0.0 : ellipsoidHeight(f);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(f.lat_deg, f.lon_deg);

	// The camera's mounting outlives a re-alignment: what the camera taught
	// the filter about its bracket is not what an IMU gap lost.
	const bool had_mount = aligned_once_;
	const Eigen::Matrix3d R_s_c = had_mount ? x_.R_s_c : p_.R_s_c;
	const Eigen::Matrix3d P_mount = kf_.P.block<3, 3>(kMnt, kMnt);
	x_ = NavState{};
	x_.t_ns = s.hdr.t_meas_ns;
	x_.R_s_c = R_s_c;
	// Chip axes to ECEF: chip to body (R_b_i), body to NED, NED to ECEF.
	// (It was R_b_i transposed, which is the same matrix only for a chip
	// mounted along the ship's axes or turned 180 degrees about one:
	// tilted 30 degrees about x it started the filter 60 degrees off in
	// roll, found by the envelope's imu-tilted cell.)
	x_.R_e_i = R_e_n * R_n_b * R_b_i;
	Eigen::Vector3d v_n(std::isnan(f.vel_ned_m_s[0]) ? 0.0 : f.vel_ned_m_s[0],
			    std::isnan(f.vel_ned_m_s[1]) ? 0.0 : f.vel_ned_m_s[1], 0.0);
	x_.v_e_ei_m_s = R_e_n * v_n;
	// The fix is of its own time, the filter starts at the sample's: a
	// 1 Hz fix can be a second away, 5 m at 10 kn.
	const double dt_fix_s = ((double)x_.t_ns - (double)f.hdr.t_meas_ns) * 1e-9;
	x_.p_e_ei_m = geodeticToEcef({f.lat_deg, f.lon_deg, h}) + x_.v_e_ei_m_s * dt_fix_s - x_.R_e_i * l_i_sa_;
	gnss_err_e_m_.setZero();

	// Initial uncertainty. Levelling under way errs by the ship's own
	// accelerations: pitching 0.3 degrees every 10 s accelerates an IMU
	// 57 m above the keel by 0.12 m/s^2 (0.7 degrees of apparent tilt),
	// hence 2 degrees. GNSS velocity makes the tilt observable and the
	// filter settles it within seconds to tens of seconds.
	Covariance &P = kf_.P;
	P.setZero();
	const double shd = headingSigma(last_heading_) * 2.0;
	const Eigen::Vector3d att_ned(deg2rad(2.0), deg2rad(2.0), std::max(shd, deg2rad(0.5)));
	P.block<3, 3>(kAtt, kAtt) = R_e_n * att_ned.array().square().matrix().asDiagonal() * R_e_n.transpose();
	const double sv = std::isnan(f.vel_ned_m_s[0]) ? 2.0 : 0.5;
	P.block<3, 3>(kVel, kVel) = R_e_n * Eigen::Vector3d(sv * sv, sv * sv, 0.25).asDiagonal() * R_e_n.transpose();
	const double sh = horizontalSigma(f, p_.gnss_uere_m), sv_ = verticalSigma(f, sh);
	const double sbh = std::min(p_.noise.gnss_error_sigma_m, sh);
	const double sbv = std::min(p_.noise.gnss_error_vertical_sigma_m, sv_);
	const Eigen::Matrix3d Pb = gnssErrorCovariance(x_.p_e_ei_m, sbh, sbv);
	const double wv = std::isnan(ellipsoidHeight(f)) ? 100.0 : whiteVariance(sv_, sbv);
	P.block<3, 3>(kPos, kPos) =
		Pb + R_e_n * Eigen::Vector3d(whiteVariance(sh, sbh), whiteVariance(sh, sbh), wv).asDiagonal() * R_e_n.transpose();
	P.block<3, 3>(kBa, kBa) = Eigen::Matrix3d::Identity() * p_.accel_bias_sigma_m_s2 * p_.accel_bias_sigma_m_s2;
	P.block<3, 3>(kBg, kBg) = Eigen::Matrix3d::Identity() * p_.gyro_bias_sigma_rad_s * p_.gyro_bias_sigma_rad_s;
	P.block<3, 3>(kGnssErr, kGnssErr) = Pb;
	// The current: nothing known until a speed log and GNSS disagree.
	current_ne_m_s_.setZero();
	P.block<2, 2>(kCur, kCur) = Eigen::Matrix2d::Identity() * p_.current_sigma_m_s * p_.current_sigma_m_s;
	// The mounting: the installer's calibration, as good as the
	// installation says (zero without camera aiding: then nothing moves it).
	P.block<3, 3>(kMnt, kMnt) = had_mount ? P_mount
					      : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * p_.camera.mount_sigma_rad *
								p_.camera.mount_sigma_rad * (p_.camera.enabled ? 1.0 : 0.0));
	aligned_once_ = true;
	// The position came from the fix, so its error is the fix's error: the
	// GNSS error state (estimate 0, error -b) is anti-correlated with it.
	P.block<3, 3>(kPos, kGnssErr) = -Pb;
	P.block<3, 3>(kGnssErr, kPos) = -Pb;
	// The fix moved to the filter's time by the velocity: dp += dv dt_fix.
	P.block<3, 3>(kPos, kPos) += dt_fix_s * dt_fix_s * P.block<3, 3>(kVel, kVel);
	P.block<3, 3>(kPos, kVel) = dt_fix_s * P.block<3, 3>(kVel, kVel);
	P.block<3, 3>(kVel, kPos) = P.block<3, 3>(kPos, kVel).transpose();
	correlatePositionWithAttitude(P, gnssPositionModel(x_, l_i_sa_, gnss_err_e_m_).H.block<3, 3>(0, kAtt));

	aligned_ = true;
	history_.clear();
	pushHistory(kf_.P.topLeftCorner<9, 9>());
	// Measurements older than the alignment are spent, and so is the fix
	// the position came from, wherever it is in the queue: fusing it again
	// would count its information twice.
	while (!pending_.empty() && pending_.begin()->first <= x_.t_ns)
		pending_.erase(pending_.begin());
	for (auto it = pending_.begin(); it != pending_.end();) {
		if (it->second.kind == Pending::kGnss && it->first <= f.hdr.t_meas_ns)
			it = pending_.erase(it);
		else
			++it;
	}
	status_.gnss.fused++;
	last_gnss_fused_ns_ = last_heading_fused_ns_ = x_.t_ns;
	return true;
}

void Fusion::resetToGnss(const bb_gnss_fix &f, const Eigen::Vector3d &disagreement_n_m)
{
	const double h = std::isnan(ellipsoidHeight(f)) ? 0.0 : ellipsoidHeight(f);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(f.lat_deg, f.lon_deg);
	x_.p_e_ei_m = geodeticToEcef({f.lat_deg, f.lon_deg, h}) - x_.R_e_i * l_i_sa_;
	if (!std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1])) {
		Eigen::Vector3d v_n = R_e_n.transpose() * x_.v_e_ei_m_s;
		v_n.x() = f.vel_ned_m_s[0];
		v_n.y() = f.vel_ned_m_s[1];
		x_.v_e_ei_m_s = R_e_n * v_n;
	}
	gnss_err_e_m_.setZero();
	Covariance &P = kf_.P;
	for (int blk : {kPos, kVel, kGnssErr}) {
		P.middleRows<3>(blk).setZero();
		P.middleCols<3>(blk).setZero();
	}
	const double sh = horizontalSigma(f, p_.gnss_uere_m), sv = verticalSigma(f, sh);
	const double sbh = std::min(p_.noise.gnss_error_sigma_m, sh);
	const double sbv = std::min(p_.noise.gnss_error_vertical_sigma_m, sv);
	const Eigen::Matrix3d Pb = gnssErrorCovariance(x_.p_e_ei_m, sbh, sbv);
	P.block<3, 3>(kPos, kPos) =
		Pb + R_e_n * Eigen::Vector3d(whiteVariance(sh, sbh), whiteVariance(sh, sbh), whiteVariance(sv, sbv))
				     .asDiagonal() * R_e_n.transpose();
	P.block<3, 3>(kVel, kVel) = Eigen::Matrix3d::Identity() * 0.25;
	P.block<3, 3>(kGnssErr, kGnssErr) = Pb;
	P.block<3, 3>(kPos, kGnssErr) = -Pb;
	P.block<3, 3>(kGnssErr, kPos) = -Pb;
	// The receiver and the inertial solution disagreed by d for longer than
	// the reset timeout, and nothing says which was right: a jump the
	// receiver keeps (a multipath or spoofed offset) looks the same as a
	// drift of ours. So the reset position is as uncertain as d, in the
	// GNSS error state (decaying with its correlation time as the fixes
	// go on agreeing with the inertial motion). Reset to the receiver's
	// own sigma, a 60 m jump was shown for 10 s with 1 m of sigma (position
	// NEES 325: gnss-jump), and the return from it was rejected in turn.
	const Eigen::Vector3d d_e = R_e_n * disagreement_n_m;
	const Eigen::Matrix3d D = d_e * d_e.transpose();
	P.block<3, 3>(kGnssErr, kGnssErr) += D;
	P.block<3, 3>(kPos, kPos) += D;
	P.block<3, 3>(kPos, kGnssErr) -= D;
	P.block<3, 3>(kGnssErr, kPos) -= D;
	correlatePositionWithAttitude(P, gnssPositionModel(x_, l_i_sa_, gnss_err_e_m_).H.block<3, 3>(0, kAtt));
	status_.gnss_resets++;
	coasts_.clear(); // their past is not the filter's any more
}

} // namespace bb::fusion
