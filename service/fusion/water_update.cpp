// SPDX-License-Identifier: MIT
// Speed through water (a speed log's VHW) at its time of validity. A log
// measures the ship against the water, GNSS against the ground: the
// difference is the current, a state (error_state.h). While GNSS is fused
// the two together estimate the current; in a GNSS outage the log and the
// current bound the velocity the inertial solution would otherwise let
// drift (docs/FUSION.md, "Marine aiding").
//
// A single-axis log measures only ahead. The ship's speed across its
// heading through the water is small (leeway, drift in turns): with
// water_lateral_sigma_m_s set, a pseudo-measurement of zero with that
// sigma goes with each reading, as the non-holonomic constraint of land
// vehicles, loosened for a hull that slips. It is taken at midship on the
// waterline (p_s_sR_m), near where a hull rolls and yaws about: at the
// log's transducer under the keel, rolling alone swings the speed across
// by tenths of a metre per second (2 degrees at 12 s, 10 m down: 0.18).
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "measurement_models.h"

#include <bb/core/frames.h>

#include <Eigen/Dense>

#include <cmath>

namespace bb::fusion {

void Fusion::fuseWaterSpeed(const bb_water_speed &w)
{
	// The lever arm's velocity needs the rate at the reading's time; in an
	// IMU gap there is none to trust (as for GNSS velocity).
	int n_rate = 0;
	const Eigen::Vector3d rate = rateAround(w.hdr.t_meas_ns, &n_rate);
	if (n_rate == 0)
		return;
	const Eigen::Matrix3d R_i_b = R_i_s_ * rotationShipFromBody();
	const MeasurementModel<2> m = waterVelocityModel(x_, rate, l_i_sl_, R_i_b, current_ne_m_s_);
	const MeasurementModel<2> mid = waterVelocityModel(x_, rate, l_i_sR_, R_i_b, current_ne_m_s_);
	// What is left of the gyro noise in the lever arm's velocity, in R.
	const double sw2 = meanRateVariance(n_rate);
	const double ls = l_i_sl_.norm(), lm = l_i_sR_.norm();
	const double sl2 = p_.water_speed_sigma_m_s * p_.water_speed_sigma_m_s + sw2 * ls * ls;
	StateVector dx;
	double nis = 0;
	bool ok;
	const bool measured_across = std::isfinite(w.transverse_m_s);
	if (measured_across || p_.water_lateral_sigma_m_s > 0) {
		// Measured across at the transducer, or assumed zero midship.
		const MeasurementModel<2> &across = measured_across ? m : mid;
		const double z_across = measured_across ? (double)w.transverse_m_s : 0.0;
		const double sa = measured_across ? p_.water_speed_sigma_m_s : p_.water_lateral_sigma_m_s;
		const double la = measured_across ? ls : lm;
		const Eigen::Vector2d y(w.longitudinal_m_s - m.h(0), z_across - across.h(1));
		Eigen::Matrix<double, 2, kStates> H;
		H.row(0) = m.H.row(0);
		H.row(1) = across.H.row(1);
		const Eigen::Matrix2d R = Eigen::Vector2d(sl2, sa * sa + sw2 * la * la).asDiagonal();
		ok = kf_.update<2>(y, H, R, p_.water_gate_sigma, &dx, &nis);
	} else {
		Eigen::Matrix<double, 1, 1> y, R;
		y(0) = w.longitudinal_m_s - m.h(0);
		R(0) = sl2;
		ok = kf_.update<1>(y, m.H.topRows<1>(), R, p_.water_gate_sigma, &dx, &nis);
	}
	if (!ok) {
		status_.water.rejected++;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	status_.water.fused++;
}

} // namespace bb::fusion
