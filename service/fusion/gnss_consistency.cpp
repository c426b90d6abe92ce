// SPDX-License-Identifier: MIT
// Is the receiver still telling the truth? A spoofer (or a receiver's own
// slow fault) that walks the fix away with a velocity to match passes every
// per-fix gate: the filter follows it, tilting to explain the acceleration
// the IMU never felt (the envelope's gnss-drift-1mps: roll 69 % of the time
// outside 3 sigma). What it cannot fake is the inertial motion over tens of
// seconds. So beside the filter run free-inertial coasts, copies of its
// state and covariance started every half window and propagated with the
// same IMU samples but no measurement; each fix is tested against the
// oldest coast (position and velocity, 4 degrees of freedom, the coast's own
// covariance plus the fix's). A fix the coast cannot explain makes the GNSS
// SUSPECT: the filter takes the coast's state and covariance (the inertial
// solution from before the fault, honestly uncertain) and no fix is fused
// or reset to until the fixes agree with it again (docs/FUSION.md, 5d).
#include <bb/fusion/fusion.h>

#include "error_model.h"
#include "fusion_util.h"
#include "gnss_fix.h"
#include "integrate.h"
#include "measurement_models.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

void Fusion::stepCoasts(const Eigen::Vector3d &accel, const Eigen::Vector3d &gyro, uint64_t t_ns, bool gap)
{
	if (p_.gnss_consistency_window_s <= 0)
		return;
	// Across a gap the coast has no readings to carry it; one that missed
	// samples (the filter re-aligned meanwhile) is not the filter's past.
	if (gap || (!coasts_.empty() && sec(t_ns, coasts_.back().last_ns) > p_.imu_gap_s)) {
		coasts_.clear();
		return;
	}
	for (Coast &c : coasts_) {
		integrate(
			c.x, c.gravity, p_.imu_gap_s, last_accel_, last_gyro_, accel, gyro, t_ns,
			[&](const NavState &x, const ImuIncrement &inc) { c.kf.predict(x, inc, p_.noise); },
			[](uint64_t) {});
		c.gnss_err_e_m *= gnssErrorDecay(sec(t_ns, c.last_ns), p_.noise.gnss_error_correlation_s);
		c.last_ns = t_ns;
	}
	// The oldest is dropped at a window's age; a new one every half window,
	// so that one between half a window and a window old is always there.
	while (!coasts_.empty() && sec(t_ns, coasts_.front().t0_ns) > p_.gnss_consistency_window_s)
		coasts_.pop_front();
	if (gnss_suspect_since_ns_ == 0 && last_gnss_fused_ns_ && sec(t_ns, last_gnss_fused_ns_) < 1.0 &&
	    (coasts_.empty() || sec(t_ns, coasts_.back().t0_ns) >= 0.5 * p_.gnss_consistency_window_s)) {
		Coast c;
		c.x = x_;
		c.kf = kf_;
		c.gravity = gravity_;
		c.gnss_err_e_m = gnss_err_e_m_;
		c.t0_ns = c.last_ns = t_ns;
		coasts_.push_back(c);
	}
}

double Fusion::fixNis(const NavState &x, const Covariance &P, const Eigen::Vector3d &gnss_err_e_m,
		      const bb_gnss_fix &f, const Eigen::Vector3d &rate, int *dof) const
{
	const Eigen::Matrix3d R_n_e = rotationEcefFromNed(f.lat_deg, f.lon_deg).transpose();
	const double sigma_h = horizontalSigma(f, p_.gnss_uere_m);
	const double sbh = std::min(p_.noise.gnss_error_sigma_m, sigma_h);
	const double wh2 = whiteVariance(sigma_h, sbh);
	const MeasurementModel<3> pm = gnssPositionModel(x, l_i_sa_, gnss_err_e_m);
	// Horizontal only (the fix put at the predicted height): the vertical
	// of a fix is its noisiest axis, and a spoofer has no reason to move it.
	const Eigen::Vector3d z_at_h = geodeticToEcef({f.lat_deg, f.lon_deg, ecefToGeodetic(pm.h).h_m});
	Eigen::Matrix<double, 4, 1> y;
	Eigen::Matrix<double, 4, kStates> H;
	Eigen::Matrix4d R = Eigen::Matrix4d::Zero();
	y.head<2>() = (R_n_e * (z_at_h - pm.h)).head<2>();
	H.topRows<2>() = (R_n_e * pm.H).topRows<2>();
	R(0, 0) = R(1, 1) = wh2;
	// With the velocity over ground when the receiver sends one (a GGA-only
	// receiver is tested on its position alone).
	*dof = 2;
	if (!std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1])) {
		const MeasurementModel<3> vm = gnssVelocityModel(x, rate, l_i_sa_);
		const Eigen::Vector3d v_pred_n = R_n_e * vm.h;
		y(2) = f.vel_ned_m_s[0] - v_pred_n.x();
		y(3) = f.vel_ned_m_s[1] - v_pred_n.y();
		H.bottomRows<2>() = (R_n_e * vm.H).topRows<2>();
		R(2, 2) = R(3, 3) = p_.gnss_velocity_sigma_m_s * p_.gnss_velocity_sigma_m_s;
		*dof = 4;
	}
	const int m = *dof;
	const Eigen::MatrixXd S = H.topRows(m) * P * H.topRows(m).transpose() + R.topLeftCorner(m, m);
	const Eigen::VectorXd ym = y.head(m);
	return ym.dot(S.ldlt().solve(ym));
}

bool Fusion::gnssConsistent(const bb_gnss_fix &f)
{
	if (p_.gnss_consistency_window_s <= 0)
		return true;
	int n_rate = 0;
	const Eigen::Vector3d rate = rateAround(f.hdr.t_meas_ns, &n_rate);
	if (n_rate == 0)
		return true;
	if (gnss_suspect_since_ns_) {
		// Suspect: the filter is the coast now. Fixes count as agreeing
		// again when they have all been explainable by it for
		// consistency_recover_s; until then nothing is fused or reset to.
		// A receiver that stays off for long (an offset it keeps) is
		// believed in the end, as uncertain as the disagreement (resetToGnss).
		if (sec(f.hdr.t_meas_ns, gnss_suspect_since_ns_) >= p_.gnss_consistency_hold_max_s) {
			const Eigen::Matrix3d R_n_e = rotationEcefFromNed(f.lat_deg, f.lon_deg).transpose();
			const double h = ellipsoidHeight(f);
			const MeasurementModel<3> pm = gnssPositionModel(x_, l_i_sa_, gnss_err_e_m_);
			const Eigen::Vector3d z = geodeticToEcef({f.lat_deg, f.lon_deg, std::isnan(h) ? ecefToGeodetic(pm.h).h_m : h});
			resetToGnss(f, R_n_e * (z - pm.h));
			gnss_suspect_since_ns_ = gnss_agree_since_ns_ = 0;
			last_gnss_fused_ns_ = f.hdr.t_meas_ns;
			return false;
		}
		int dof;
		const double nis = fixNis(x_, kf_.P, gnss_err_e_m_, f, rate, &dof);
		// Each fix inside the 99.9 % region (chi-square 18.5 with 4 degrees
		// of freedom, 13.8 with 2): a tighter one would be broken by chance
		// within seconds (50 fixes all inside their 95 % region: 8 %).
		if (nis <= (dof == 4 ? 18.47 : 13.82)) {
			if (gnss_agree_since_ns_ == 0)
				gnss_agree_since_ns_ = f.hdr.t_meas_ns;
			if (sec(f.hdr.t_meas_ns, gnss_agree_since_ns_) >= p_.gnss_consistency_recover_s) {
				gnss_suspect_since_ns_ = 0;
				gnss_agree_since_ns_ = 0;
				return true;
			}
		} else {
			gnss_agree_since_ns_ = 0;
		}
		return false;
	}
	// The oldest coast old enough to tell a slow walk from noise.
	const Coast *c = nullptr;
	for (const Coast &k : coasts_)
		if (sec(f.hdr.t_meas_ns, k.t0_ns) >= 0.5 * p_.gnss_consistency_window_s) {
			c = &k;
			break;
		}
	if (!c || c->x.t_ns != x_.t_ns)
		return true;
	int dof;
	const double nis = fixNis(c->x, c->kf.P, c->gnss_err_e_m, f, rate, &dof);
	// The threshold is for 4 degrees of freedom; for 2, the one with the same
	// false-alarm rate: the chi-square tails are e^(-x/2) (1 + x/2) for 4
	// and e^(-x/2) for 2 (30 with 4 is 24.5 with 2, both 5e-6).
	const double t4 = p_.gnss_consistency_threshold;
	if (nis <= (dof == 4 ? t4 : t4 - 2.0 * std::log1p(0.5 * t4)))
		return true;
	// The receiver and the inertial motion part: believe the inertial one.
	x_ = c->x;
	kf_ = c->kf;
	gnss_err_e_m_ = c->gnss_err_e_m;
	coasts_.clear();
	gnss_suspect_since_ns_ = f.hdr.t_meas_ns;
	gnss_agree_since_ns_ = 0;
	status_.gnss_suspect_events++;
	return false;
}

} // namespace bb::fusion
