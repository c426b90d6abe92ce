// SPDX-License-Identifier: MIT
// The GNSS updates at a fix's time of validity: freeze detection, position
// (with the lever arm and the GNSS-error state, in local NED), then the
// velocity over ground. Rejected for too long, the position is reset to the
// receiver's (resetToGnss, alignment.cpp).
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

void Fusion::fuseGnss(const bb_gnss_fix &f)
{
	const uint64_t t = f.hdr.t_meas_ns;
	// Freeze: the very same position while the filter says we move.
	if (f.lat_deg == gnss_same_lat_ && f.lon_deg == gnss_same_lon_) {
		if (x_.v_e_ei_m_s.norm() > 0.5 && sec(t, gnss_same_since_ns_) >= p_.gnss_freeze_s)
			gnss_frozen_ = true;
	} else {
		gnss_same_lat_ = f.lat_deg;
		gnss_same_lon_ = f.lon_deg;
		gnss_same_since_ns_ = t;
		gnss_frozen_ = false;
	}
	if (gnss_frozen_) {
		status_.gnss.frozen++;
		return;
	}
	if (!gnssConsistent(f)) {
		status_.gnss.rejected++;
		return;
	}

	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(f.lat_deg, f.lon_deg);
	const Eigen::Matrix3d R_n_e = R_e_n.transpose();
	const double sigma_h = horizontalSigma(f, p_.gnss_uere_m);
	const double sigma_v = verticalSigma(f, sigma_h);
	const double sbh = std::min(p_.noise.gnss_error_sigma_m, sigma_h);
	const double sbv = std::min(p_.noise.gnss_error_vertical_sigma_m, sigma_v);
	// The correlated part is a state; what is left is white.
	const double wh2 = whiteVariance(sigma_h, sbh), wv2 = whiteVariance(sigma_v, sbv);

	const double h = ellipsoidHeight(f);
	const bool has_h = !std::isnan(h);
	const Eigen::Vector3d z_e = geodeticToEcef({f.lat_deg, f.lon_deg, has_h ? h : 0.0});
	const MeasurementModel<3> pm = gnssPositionModel(x_, l_i_sa_, gnss_err_e_m_);
	// In local NED, so that a fix without altitude drops its third row.
	Eigen::Vector3d y_n = R_n_e * (z_e - pm.h);
	const Eigen::Matrix<double, 3, kStates> H_n = R_n_e * pm.H;

	StateVector dx;
	double nis = 0;
	bool ok;
	if (has_h) {
		const Eigen::Matrix3d R = Eigen::Vector3d(wh2, wh2, wv2).asDiagonal();
		ok = kf_.update<3>(y_n, H_n, R, p_.gnss_gate_sigma, &dx, &nis);
	} else {
		const Eigen::Vector2d y2 = y_n.head<2>();
		const Eigen::Matrix<double, 2, kStates> H2 = H_n.topRows<2>();
		const Eigen::Matrix2d R = Eigen::Vector2d(wh2, wh2).asDiagonal();
		ok = kf_.update<2>(y2, H2, R, p_.gnss_gate_sigma, &dx, &nis);
	}
	if (!ok) {
		status_.gnss.rejected++;
		if (gnss_rejected_since_ns_ == 0)
			gnss_rejected_since_ns_ = t;
		else if (sec(t, gnss_rejected_since_ns_) >= p_.gnss_reset_after_s) {
			resetToGnss(f, has_h ? y_n : Eigen::Vector3d(y_n.x(), y_n.y(), 0.0));
			gnss_rejected_since_ns_ = 0;
			last_gnss_fused_ns_ = t;
		}
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	gnss_rejected_since_ns_ = 0;
	last_gnss_fused_ns_ = t;
	status_.gnss.fused++;

	// Velocity over ground, north and east (RMC/VTG carry no vertical),
	// unless the fix is in an IMU gap: the lever arm's velocity needs the
	// rate, and the rate before the gap 60 m from the antenna was 1 m/s
	// off after a second of rolling (the envelope's imu-gaps cell).
	int n_rate = 0;
	const Eigen::Vector3d rate = rateAround(t, &n_rate);
	if (n_rate > 0 && !std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1])) {
		// The lever arm's velocity from the rate around the fix's time:
		// from one gyro sample, the noise of the rate (1.4e-3 rad/s per
		// sample for IMU set 2 at 200 Hz, 0.085 m/s 60 m from the antenna,
		// more than the receiver's 0.05) was in both the innovation and the
		// attitude column of H, and their correlation pulled pitch 0.34
		// degrees off on every seed (imu-set2: 31 % outside 3 sigma). What
		// noise is left is in R.
		const MeasurementModel<3> vm = gnssVelocityModel(x_, rate, l_i_sa_);
		const Eigen::Vector3d v_pred_n = R_n_e * vm.h;
		const Eigen::Vector2d y(f.vel_ned_m_s[0] - v_pred_n.x(), f.vel_ned_m_s[1] - v_pred_n.y());
		const Eigen::Matrix<double, 2, kStates> Hv_n = (R_n_e * vm.H).topRows<2>();
		const double sv2 = p_.gnss_velocity_sigma_m_s * p_.gnss_velocity_sigma_m_s;
		const double sw2 = meanRateVariance(n_rate);
		const Eigen::Matrix3d L_n = R_n_e * x_.R_e_i * skew(l_i_sa_);
		const Eigen::Matrix2d R =
			Eigen::Matrix2d(Eigen::Vector2d(sv2, sv2).asDiagonal()) + sw2 * (L_n * L_n.transpose()).topLeftCorner<2, 2>();
		if (kf_.update<2>(y, Hv_n, R, p_.gnss_gate_sigma, &dx, &nis))
			applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
		else
			status_.gnss.rejected++;
	}
}

} // namespace bb::fusion
