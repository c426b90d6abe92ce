// SPDX-License-Identifier: MIT
// Roll and pitch from the ship's own motion sensor (an MRU, an INS, an
// autopilot's AHRS: PASHR, XDR, PHTRO) as a measurement of the filter's
// tilt (docs/FUSION.md, "The ship's own motion sensors").
#include <bb/fusion/fusion.h>

#include "fusion_util.h"
#include "measurement_models.h"

#include <bb/core/frames.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

double Fusion::attitudeSigma(const bb_attitude &a, double sensor_sigma_rad) const
{
	const auto it = p_.attitude_sigma_by_source.find(a.hdr.source);
	const double configured = it != p_.attitude_sigma_by_source.end() ? it->second : p_.attitude_sigma_rad;
	// A sensor that says how good it is is never believed more than that.
	return std::isfinite(sensor_sigma_rad) ? std::max(configured, sensor_sigma_rad) : configured;
}

void Fusion::fuseAttitude(const bb_attitude &a)
{
	const MeasurementModel<2> m = rollPitchModel(x_, R_i_s_ * rotationShipFromBody());
	const double z[2] = {a.roll_rad, a.pitch_rad};
	// The sensor's error is slow (it is a filter itself, its error lasts as
	// long as its own levelling takes): readings one interval apart are not
	// independent, and fused as if they were, one correlation time of them
	// would be believed correlation_s / interval_s times too much (the
	// mru-pashr-icm42688p cell: roll 16 % outside 3 sigma). Each is fused
	// with its variance times that count, so that a correlation time of
	// readings carries what one reading does.
	const double inflate = std::sqrt(std::max(1.0, p_.attitude_correlation_s / std::max(p_.attitude_interval_s, 1e-3)));
	const double s[2] = {inflate * attitudeSigma(a, a.sigma_roll_rad), inflate * attitudeSigma(a, a.sigma_pitch_rad)};
	StateVector dx;
	double nis;
	bool ok;
	if (std::isfinite(z[0]) && std::isfinite(z[1])) {
		Eigen::Vector2d y(wrapPi(z[0] - m.h(0)), wrapPi(z[1] - m.h(1)));
		const Eigen::Matrix2d R = Eigen::Vector2d(s[0] * s[0], s[1] * s[1]).asDiagonal();
		ok = kf_.update<2>(y, m.H, R, p_.attitude_gate_sigma, &dx, &nis);
	} else {
		// An XDR with pitch or roll alone.
		const int i = std::isfinite(z[0]) ? 0 : 1;
		Eigen::Matrix<double, 1, 1> y, R;
		y(0) = wrapPi(z[i] - m.h(i));
		R(0) = s[i] * s[i];
		const Eigen::Matrix<double, 1, kStates> H = m.H.row(i);
		ok = kf_.update<1>(y, H, R, p_.attitude_gate_sigma, &dx, &nis);
	}
	if (!ok) {
		status_.attitude.rejected++;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, current_ne_m_s_, dx);
	status_.attitude.fused++;
}

} // namespace bb::fusion
