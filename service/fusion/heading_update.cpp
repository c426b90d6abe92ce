// SPDX-License-Identifier: MIT
// Headings: a true heading from what the sensor sent (magnetic ones with
// their deviation and variation), its sigma per source, and the update with
// freeze detection; a gyrocompass's rate of turn.
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "measurement_models.h"

#include <bb/core/frames.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

bool Fusion::trueHeading(const bb_heading &h, double *psi_rad) const
{
	if (std::isnan(h.heading_rad))
		return false;
	double psi = h.heading_rad;
	if (h.reference == BB_HEADING_MAGNETIC) {
		// HDG: sensor heading + deviation + variation; HDM: magnetic + variation.
		if (!std::isnan(h.deviation_rad))
			psi += h.deviation_rad;
		else
			psi += deviationFromTable(p_.deviation_table_rad, psi);
		// Variation: the sentence's own, else the GNSS receiver's (RMC),
		// else the configured one.
		psi += !std::isnan(h.variation_rad)        ? (double)h.variation_rad
		       : !std::isnan(gnss_variation_rad_) ? gnss_variation_rad_
							  : p_.magnetic_variation_rad;
	} else if (h.reference != BB_HEADING_TRUE) {
		return false;
	}
	*psi_rad = wrapTwoPi(psi);
	return true;
}

double Fusion::headingSigma(const bb_heading &h) const
{
	const auto it = p_.heading_sigma_by_source.find(h.hdr.source);
	return it != p_.heading_sigma_by_source.end() ? it->second : p_.heading_sigma_rad;
}

void Fusion::fuseHeading(const bb_heading &h)
{
	double z;
	if (!trueHeading(h, &z))
		return;
	const uint64_t t = h.hdr.t_meas_ns;
	const Eigen::Matrix3d R_s_b = rotationShipFromBody();
	const Eigen::Matrix3d R_i_b = R_i_s_ * R_s_b;
	const MeasurementModel<1> m = headingModel(x_, R_i_b);
	const double psi_hat = m.h(0);

	// Freeze: the very same reading while the gyros say the ship turned.
	// (It was the filter's heading that had to move, by 3 sigma of the
	// sensor: the frozen readings it fused held it back, and a 30 s freeze
	// in a turn went undetected, 2.4 degrees off: heading-frozen.)
	// Five equal readings in a row are enough when the sensor is fast: a
	// compass with 1 degree of noise and 0.1 degree of resolution repeats a
	// reading once in 35 (5 in a row: once in 1.5 million), and at 10 Hz
	// waiting the full freeze_s let 2 s of frozen readings pull the heading
	// 0.3 degrees (heading-frozen, 1.3 % outside 3 sigma).
	if ((float)h.heading_rad == (float)heading_same_rad_) {
		heading_same_count_++;
		if ((sec(t, heading_same_since_ns_) >= p_.heading_freeze_s || heading_same_count_ >= 4) &&
		    std::fabs(yaw_by_gyro_rad_ - heading_at_same_start_rad_) > deg2rad(0.3))
			heading_frozen_ = true;
	} else {
		heading_same_rad_ = h.heading_rad;
		heading_same_since_ns_ = t;
		heading_at_same_start_rad_ = yaw_by_gyro_rad_;
		heading_same_count_ = 0;
		heading_frozen_ = false;
	}
	if (heading_frozen_) {
		status_.heading.frozen++;
		return;
	}

	Eigen::Matrix<double, 1, 1> y;
	y(0) = wrapPi(z - psi_hat);
	Eigen::Matrix<double, 1, 1> R;
	R(0) = headingSigma(h) * headingSigma(h);
	StateVector dx;
	double nis;
	if (!kf_.update<1>(y, m.H, R, p_.heading_gate_sigma, &dx, &nis)) {
		status_.heading.rejected++;
		if (heading_rejected_since_ns_ == 0)
			heading_rejected_since_ns_ = t;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	heading_rejected_since_ns_ = 0;
	last_heading_fused_ns_ = t;
	status_.heading.fused++;
}

void Fusion::fuseRateOfTurn(const bb_rate_of_turn &r)
{
	// A gyrocompass's ROT: the heading's rate against the gyros' own (with
	// their bias estimate), so it observes the bias about the vertical
	// between the compass's headings. The rate around the reading's time
	// (rateAround, as for GNSS velocity); none in an IMU gap.
	int n_rate = 0;
	const Eigen::Vector3d rate = rateAround(r.hdr.t_meas_ns, &n_rate);
	if (n_rate == 0)
		return;
	const Eigen::Matrix3d R_i_b = R_i_s_ * rotationShipFromBody();
	const MeasurementModel<1> m = rateOfTurnModel(x_, rate, R_i_b);
	Eigen::Matrix<double, 1, 1> y, R;
	y(0) = r.rot_rad_s - m.h(0);
	// The reading's own noise and what is left of the gyros' in the mean rate.
	const double sw2 = meanRateVariance(n_rate);
	R(0) = p_.rot_sigma_rad_s * p_.rot_sigma_rad_s + sw2;
	StateVector dx;
	double nis;
	if (!kf_.update<1>(y, m.H, R, p_.heading_gate_sigma, &dx, &nis)) {
		status_.rot.rejected++;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	status_.rot.fused++;
}

} // namespace bb::fusion
