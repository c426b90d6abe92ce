// SPDX-License-Identifier: MIT
// The samples in: validity and counters, then to the delay queue and the
// IMU-less estimate. The filter itself is in the files listed in fusion.h.
#include <bb/fusion/fusion.h>

#include "fusion_util.h"

#include <bb/core/frames.h>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

Fusion::Fusion(const FusionParams &p) : p_(p)
{
	R_i_s_ = p_.R_s_imu.transpose();
	l_i_sa_ = R_i_s_ * (p_.p_s_sa_m - p_.p_s_si_m);
	l_i_sl_ = R_i_s_ * (p_.p_s_sl_m - p_.p_s_si_m);
	l_i_sR_ = R_i_s_ * (p_.p_s_sR_m - p_.p_s_si_m);
	extrinsics_.R_i_s = R_i_s_;
	extrinsics_.p_s_si_m = p_.p_s_si_m;
	extrinsics_.R_s_c = p_.R_s_c;
	extrinsics_.p_s_sc_m = p_.p_s_sc_m;
	x_.R_s_c = p_.R_s_c;
	// Without camera aiding the mounting is the installation's and stays so.
	p_.noise.mount_rw_rad_rts = p_.camera.enabled ? p_.camera.mount_rw_rad_rts : 0.0;
	// The largest horizon is never below the least (a config that says so
	// is read as the least), so that the clamp below has a range.
	p_.delay_horizon_max_s = std::max(p_.delay_horizon_s, p_.delay_horizon_max_s);
	history_.setKeep((uint64_t)((p_.delay_horizon_max_s + 2.0) * 1e9));
	horizon_s_ = p_.delay_horizon_s;
	imu_less_ = !p_.imu_enabled;
}

void Fusion::addImu(const bb_imu_sample &s)
{
	status_.imu.received++;
	if (!(s.hdr.flags & BB_SAMPLE_VALID) || !p_.imu_enabled) {
		status_.imu.invalid++;
		return;
	}
	if (s.hdr.t_meas_ns <= newest_imu_ns_) {
		status_.imu.late++; // out of order or repeated: never integrate twice
		return;
	}
	if (imu_less_ && p_.imu_enabled) {
		imu_less_ = false;
		if (!aligned_ || sec(s.hdr.t_meas_ns, newest_imu_ns_) > p_.imu_bridge_s) {
			// Away too long to integrate across: align again from scratch.
			aligned_ = false;
			align_n_ = 0;
			imu_queue_.clear();
			history_.clear();
		}
		// Otherwise processImu() integrates across the gap and fuses what
		// was measured meanwhile at its time.
	}
	newest_imu_ns_ = s.hdr.t_meas_ns;
	newest_ns_ = std::max(newest_ns_, newest_imu_ns_);
	queueImu(s);
	updateStatus(newest_ns_);
}

void Fusion::addGnss(const bb_gnss_fix &f)
{
	status_.gnss.received++;
	const bool dr = f.fix_quality == BB_GNSS_DEAD_RECKONING || f.fix_quality == BB_GNSS_MANUAL;
	if (!(f.hdr.flags & BB_SAMPLE_VALID) || f.fix_quality == BB_GNSS_NO_FIX || std::isnan(f.lat_deg) ||
	    std::isnan(f.lon_deg) || (dr && !p_.gnss_accept_dead_reckoning)) {
		status_.gnss.invalid++;
		return;
	}
	newest_ns_ = std::max(newest_ns_, f.hdr.t_meas_ns);
	if (!std::isnan(f.mag_variation_rad))
		gnss_variation_rad_ = f.mag_variation_rad;
	imuLessGnss(f);
	if (imu_less_ && !aligned_) {
		updateStatus(newest_ns_);
		return;
	}
	last_fix_ = f;
	have_fix_ = true;
	queueMeasurement(f.hdr.t_meas_ns, Pending{Pending::kGnss, f, {}, {}, {}, {}}, status_.gnss);
}

void Fusion::addHeading(const bb_heading &h)
{
	status_.heading.received++;
	double psi;
	if (!(h.hdr.flags & BB_SAMPLE_VALID) || !trueHeading(h, &psi)) {
		status_.heading.invalid++;
		return;
	}
	newest_ns_ = std::max(newest_ns_, h.hdr.t_meas_ns);
	// The sensor's own rate: a 1 Hz compass is not "lost" after 1 s.
	if (last_heading_rx_ns_ && h.hdr.t_meas_ns > last_heading_rx_ns_) {
		const double dt = sec(h.hdr.t_meas_ns, last_heading_rx_ns_);
		if (dt < 30)
			heading_interval_s_ += 0.1 * (dt - heading_interval_s_);
	}
	last_heading_rx_ns_ = h.hdr.t_meas_ns;
	imuLessHeading(h);
	if (imu_less_ && !aligned_) {
		updateStatus(newest_ns_);
		return;
	}
	last_heading_ = h;
	have_heading_ = true;
	queueMeasurement(h.hdr.t_meas_ns, Pending{Pending::kHeading, {}, h, {}, {}, {}}, status_.heading);
}

void Fusion::addWaterSpeed(const bb_water_speed &w)
{
	status_.water.received++;
	// Astern or faster than any ship: not a reading to believe.
	if (!(w.hdr.flags & BB_SAMPLE_VALID) || !std::isfinite(w.longitudinal_m_s) ||
	    std::fabs(w.longitudinal_m_s) > 40.0f) {
		status_.water.invalid++;
		return;
	}
	newest_ns_ = std::max(newest_ns_, w.hdr.t_meas_ns);
	// Without an IMU the speed log has nothing to aid: the velocity comes
	// from GNSS alone.
	if (imu_less_ || !aligned_)
		return;
	queueMeasurement(w.hdr.t_meas_ns, Pending{Pending::kWater, {}, {}, w, {}, {}}, status_.water);
}

void Fusion::addRateOfTurn(const bb_rate_of_turn &r)
{
	status_.rot.received++;
	// NMEA's ROT field tops at 1000 deg/min (0.29 rad/s): the decoder has
	// rejected more; a void status is invalid here.
	if (!(r.hdr.flags & BB_SAMPLE_VALID) || !std::isfinite(r.rot_rad_s)) {
		status_.rot.invalid++;
		return;
	}
	newest_ns_ = std::max(newest_ns_, r.hdr.t_meas_ns);
	if (imu_less_ || !aligned_)
		return;
	queueMeasurement(r.hdr.t_meas_ns, Pending{Pending::kRot, {}, {}, {}, r, {}}, status_.rot);
}

void Fusion::addAttitude(const bb_attitude &a)
{
	status_.attitude.received++;
	// The decoder has range-checked what it read; a reading with neither
	// angle, or an angle no ship survives, is not one to use.
	const bool roll_ok = std::isfinite(a.roll_rad) && std::fabs(a.roll_rad) < deg2rad(60.0);
	const bool pitch_ok = std::isfinite(a.pitch_rad) && std::fabs(a.pitch_rad) < deg2rad(30.0);
	if (!(a.hdr.flags & BB_SAMPLE_VALID) || (!roll_ok && !pitch_ok) ||
	    (std::isfinite(a.roll_rad) && !roll_ok) || (std::isfinite(a.pitch_rad) && !pitch_ok)) {
		status_.attitude.invalid++;
		return;
	}
	newest_ns_ = std::max(newest_ns_, a.hdr.t_meas_ns);
	imuLessAttitude(a);
	if (imu_less_ || !aligned_)
		return;
	// A motion sensor is a filter itself: its errors are correlated over
	// seconds, so fusing each of its readings as independent would make the
	// filter believe it many times too much. One per interval.
	if (last_attitude_queued_ns_ && a.hdr.t_meas_ns > last_attitude_queued_ns_ &&
	    sec(a.hdr.t_meas_ns, last_attitude_queued_ns_) < p_.attitude_interval_s) {
		status_.attitude_skipped++;
		return;
	}
	last_attitude_queued_ns_ = a.hdr.t_meas_ns;
	Pending pd{};
	pd.kind = Pending::kAttitude;
	pd.attitude = a;
	queueMeasurement(a.hdr.t_meas_ns, pd, status_.attitude);
}

void Fusion::advanceTo(uint64_t t_ns)
{
	newest_ns_ = std::max(newest_ns_, t_ns);
	if (p_.imu_enabled && !imu_less_ && newest_imu_ns_ > 0 &&
	    sec(newest_ns_, newest_imu_ns_) > p_.imu_timeout_s) {
		imu_less_ = true; // the IMU went silent: GNSS and heading only until it returns
	}
	if (imu_less_ && aligned_)
		dropUnbridgeable();
	updateStatus(newest_ns_);
}

} // namespace bb::fusion
