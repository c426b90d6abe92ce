// SPDX-License-Identifier: MIT
#include <bb/fusion/fusion.h>

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

namespace {

constexpr double kNs = 1e-9;

double sec(uint64_t a_ns, uint64_t b_ns) { return ((double)a_ns - (double)b_ns) * kNs; }

Eigen::Vector3d vec(const float v[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Ellipsoidal height of a fix: MSL altitude plus geoid separation; NAN if unknown.
// Per-axis horizontal 1-sigma of a fix: GST's hacc and HDOP * UERE are both
// radial (DRMS), sqrt(sigma_n^2 + sigma_e^2).
double horizontalSigma(const bb_gnss_fix &f, double uere_m)
{
	const double drms = std::isnan(f.hacc_m) ? uere_m * (std::isnan(f.hdop) ? 2.0 : (double)f.hdop) : (double)f.hacc_m;
	return std::max(drms / std::sqrt(2.0), 0.03);
}

double verticalSigma(const bb_gnss_fix &f, double sigma_h)
{
	return std::isnan(f.vacc_m) ? 1.5 * sigma_h : std::max((double)f.vacc_m, 0.03);
}

// The white part of a fix's error variance once the correlated part (1-sigma
// sb) is a state: what is left of the reported variance, and never less than
// a hundredth of it (the fixes' own quantisation and jitter). The filter's
// initial covariance and each update use this same split, so the pair
// (position, GNSS error) is never believed better known than the fixes.
double whiteVariance(double sigma, double sb)
{
	return std::max(sigma * sigma - sb * sb, 0.01 * sigma * sigma);
}

double ellipsoidHeight(const bb_gnss_fix &f)
{
	if (std::isnan(f.alt_msl_m))
		return NAN;
	return (double)f.alt_msl_m + (std::isnan(f.geoid_sep_m) ? 0.0 : (double)f.geoid_sep_m);
}

// Heading (yaw of ZYX) of a body-to-NED rotation and its derivative with
// respect to a small rotation a applied on the left, R' = (I + [a x]) R.
double headingOf(const Eigen::Matrix3d &R_n_b, Eigen::RowVector3d *d_da)
{
	const double r00 = R_n_b(0, 0), r10 = R_n_b(1, 0), r20 = R_n_b(2, 0);
	const double d = std::max(r00 * r00 + r10 * r10, 1e-12);
	if (d_da)
		*d_da << -r00 * r20 / d, -r10 * r20 / d, 1.0;
	return std::atan2(r10, r00);
}

// Integrate from s.t_ns to t1_ns, ending with the readings (acc1, gyr1).
// Across a gap (longer than gap_s) in steps of at most 10 ms with readings
// interpolated from the previous ones (acc0, gyr0); after each inner step
// `between` is called so that measurements of the gap are fused at their
// time. Returns the number of steps.
template <class Between>
int integrate(NavState &s, ErrorStateFilter &kf, GravityModel &g, const ProcessNoise &q, double gap_s,
	      const Eigen::Vector3d &acc0, const Eigen::Vector3d &gyr0, const Eigen::Vector3d &acc1,
	      const Eigen::Vector3d &gyr1, uint64_t t1_ns, Between between)
{
	const double dt = sec(t1_ns, s.t_ns);
	if (dt <= 0)
		return 0;
	const int steps = dt > gap_s ? (int)std::ceil(dt / 0.01) : 1;
	const uint64_t t0 = s.t_ns;
	for (int k = 1; k <= steps; k++) {
		const double a = (double)k / steps;
		const Eigen::Vector3d acc = steps == 1 ? acc1 : Eigen::Vector3d((1 - a) * acc0 + a * acc1);
		const Eigen::Vector3d gyr = steps == 1 ? gyr1 : Eigen::Vector3d((1 - a) * gyr0 + a * gyr1);
		const ImuIncrement inc = mechanize(s, acc, gyr, dt / steps, g);
		s.t_ns = k == steps ? t1_ns : t0 + (uint64_t)std::llround(a * dt * 1e9);
		kf.predict(s, inc, q);
		if (k < steps)
			between(s.t_ns);
	}
	return steps;
}

} // namespace

const char *modeName(FusionMode m)
{
	switch (m) {
	case FusionMode::kInitialising:
		return "INITIALISING";
	case FusionMode::kAligned:
		return "ALIGNED";
	case FusionMode::kDegraded:
		return "DEGRADED";
	case FusionMode::kFailed:
		return "FAILED";
	}
	return "?";
}

std::string reasonsText(uint32_t r)
{
	static const std::pair<uint32_t, const char *> names[] = {
		{kReasonAligning, "ALIGNING"},        {kReasonNoImu, "NO IMU"},
		{kReasonImuGap, "IMU GAP"},           {kReasonNoGnss, "NO GNSS"},
		{kReasonGnssRejected, "GNSS REJECTED"}, {kReasonGnssFrozen, "GNSS FROZEN"},
		{kReasonNoHeading, "HEADING LOST"},   {kReasonHeadingRejected, "HEADING REJECTED"},
		{kReasonHeadingFrozen, "HEADING FROZEN"},
	};
	std::string s;
	for (const auto &n : names) {
		if (r & n.first) {
			if (!s.empty())
				s += ", ";
			s += n.second;
		}
	}
	return s;
}

Fusion::Fusion(const FusionParams &p) : p_(p)
{
	R_i_s_ = p_.R_s_imu.transpose();
	l_i_sa_ = R_i_s_ * (p_.p_s_sa_m - p_.p_s_si_m);
	imu_less_ = !p_.imu_enabled;
}

// ---------------------------------------------------------------- inputs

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
	imu_queue_.push_back(s);
	const uint64_t horizon_ns = (uint64_t)(p_.delay_horizon_s * 1e9);
	while (!imu_queue_.empty() && imu_queue_.front().hdr.t_meas_ns + horizon_ns <= newest_imu_ns_) {
		const bb_imu_sample k = imu_queue_.front();
		imu_queue_.pop_front();
		processImu(k);
	}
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
	if (aligned_ && f.hdr.t_meas_ns < x_.t_ns) {
		status_.gnss.late++;
		return;
	}
	Pending pd{Pending::kGnss, f, {}};
	pending_.emplace(f.hdr.t_meas_ns, pd);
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
	if (aligned_ && h.hdr.t_meas_ns < x_.t_ns) {
		status_.heading.late++;
		return;
	}
	Pending pd{Pending::kHeading, {}, h};
	pending_.emplace(h.hdr.t_meas_ns, pd);
}

void Fusion::advanceTo(uint64_t t_ns)
{
	newest_ns_ = std::max(newest_ns_, t_ns);
	if (p_.imu_enabled && !imu_less_ && newest_imu_ns_ > 0 &&
	    sec(newest_ns_, newest_imu_ns_) > p_.imu_timeout_s) {
		imu_less_ = true; // the IMU went silent: GNSS and heading only until it returns
	}
	if (imu_less_ && aligned_) {
		// Keep what may still be fused across a short gap, not more.
		const uint64_t keep_ns = (uint64_t)((p_.imu_bridge_s + p_.delay_horizon_s) * 1e9);
		while (!pending_.empty() && pending_.begin()->first + keep_ns < newest_ns_)
			pending_.erase(pending_.begin());
	}
	updateStatus(newest_ns_);
}

// ---------------------------------------------------------------- filter

void Fusion::processImu(const bb_imu_sample &s)
{
	const Eigen::Vector3d accel = vec(s.accel_m_s2), gyro = vec(s.gyro_rad_s);
	if (!aligned_) {
		if (tryAlign(s)) {
			last_accel_ = accel;
			last_gyro_ = gyro;
		}
		return;
	}
	const double dt = sec(s.hdr.t_meas_ns, x_.t_ns);
	if (dt <= 0)
		return;
	if (dt > p_.imu_gap_s) {
		status_.imu_gaps++;
		last_imu_gap_ns_ = s.hdr.t_meas_ns;
	}
	integrate(x_, kf_, gravity_, p_.noise, p_.imu_gap_s, last_accel_, last_gyro_, accel, gyro, s.hdr.t_meas_ns,
		  [this](uint64_t t) { fuseDue(t); });
	gnss_err_e_m_ *= std::exp(-dt / std::max(p_.noise.gnss_error_correlation_s, 1.0));
	last_accel_ = accel;
	last_gyro_ = gyro;
	status_.imu.fused++;
	fuseDue(x_.t_ns);

	history_.push_back(x_);
	const uint64_t keep_ns = (uint64_t)((p_.delay_horizon_s + 2.0) * 1e9);
	while (!history_.empty() && history_.front().t_ns + keep_ns < x_.t_ns)
		history_.pop_front();
}

void Fusion::fuseDue(uint64_t t_ns)
{
	while (!pending_.empty() && pending_.begin()->first <= t_ns) {
		const Pending pd = pending_.begin()->second;
		pending_.erase(pending_.begin());
		if (pd.kind == Pending::kGnss)
			fuseGnss(pd.gnss);
		else
			fuseHeading(pd.heading);
	}
}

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

	x_ = NavState{};
	x_.t_ns = s.hdr.t_meas_ns;
	x_.R_e_i = R_e_n * R_n_b * R_b_i.transpose();
	x_.p_e_ei_m = geodeticToEcef({f.lat_deg, f.lon_deg, h}) - x_.R_e_i * l_i_sa_;
	Eigen::Vector3d v_n(std::isnan(f.vel_ned_m_s[0]) ? 0.0 : f.vel_ned_m_s[0],
			    std::isnan(f.vel_ned_m_s[1]) ? 0.0 : f.vel_ned_m_s[1], 0.0);
	x_.v_e_ei_m_s = R_e_n * v_n;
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
	// The position came from the fix, so its error is the fix's error: the
	// GNSS error state (estimate 0, error -b) is anti-correlated with it.
	P.block<3, 3>(kPos, kGnssErr) = -Pb;
	P.block<3, 3>(kGnssErr, kPos) = -Pb;

	aligned_ = true;
	history_.clear();
	history_.push_back(x_);
	// Measurements older than the alignment are spent.
	while (!pending_.empty() && pending_.begin()->first <= x_.t_ns)
		pending_.erase(pending_.begin());
	last_gnss_fused_ns_ = last_heading_fused_ns_ = x_.t_ns;
	return true;
}

void Fusion::resetToGnss(const bb_gnss_fix &f)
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
	status_.gnss_resets++;
}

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
	const Eigen::Vector3d lever_e = x_.R_e_i * l_i_sa_;
	const Eigen::Vector3d z_e = geodeticToEcef({f.lat_deg, f.lon_deg, has_h ? h : 0.0});
	const Eigen::Vector3d h_e = x_.p_e_ei_m + lever_e + gnss_err_e_m_;
	Eigen::Vector3d y_n = R_n_e * (z_e - h_e);
	Eigen::Matrix<double, 3, kStates> H_e = Eigen::Matrix<double, 3, kStates>::Zero();
	H_e.block<3, 3>(0, kAtt) = skew(lever_e);
	H_e.block<3, 3>(0, kPos) = -Eigen::Matrix3d::Identity();
	H_e.block<3, 3>(0, kGnssErr) = -Eigen::Matrix3d::Identity();
	const Eigen::Matrix<double, 3, kStates> H_n = R_n_e * H_e;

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
			resetToGnss(f);
			gnss_rejected_since_ns_ = 0;
			last_gnss_fused_ns_ = t;
		}
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, dx);
	gnss_rejected_since_ns_ = 0;
	last_gnss_fused_ns_ = t;
	status_.gnss.fused++;

	// Velocity over ground, north and east (RMC/VTG carry no vertical).
	if (!std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1])) {
		const Eigen::Vector3d w_i = last_gyro_ - x_.b_g_rad_s;
		const Eigen::Vector3d u_e = x_.R_e_i * w_i.cross(l_i_sa_);
		const Eigen::Vector3d v_pred_n = R_n_e * (x_.v_e_ei_m_s + u_e);
		const Eigen::Vector2d y(f.vel_ned_m_s[0] - v_pred_n.x(), f.vel_ned_m_s[1] - v_pred_n.y());
		Eigen::Matrix<double, 3, kStates> Hv = Eigen::Matrix<double, 3, kStates>::Zero();
		Hv.block<3, 3>(0, kAtt) = skew(u_e);
		Hv.block<3, 3>(0, kVel) = -Eigen::Matrix3d::Identity();
		const Eigen::Matrix<double, 2, kStates> Hv_n = (R_n_e * Hv).topRows<2>();
		const double sv2 = p_.gnss_velocity_sigma_m_s * p_.gnss_velocity_sigma_m_s;
		const Eigen::Matrix2d R = Eigen::Vector2d(sv2, sv2).asDiagonal();
		if (kf_.update<2>(y, Hv_n, R, p_.gnss_gate_sigma, &dx, &nis))
			applyCorrection(x_, gnss_err_e_m_, dx);
		else
			status_.gnss.rejected++;
	}
}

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
	const Eigen::Vector3d p_g = x_.p_e_ei_m;
	const Geodetic g = ecefToGeodetic(p_g);
	const Eigen::Matrix3d R_n_e = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose();
	const Eigen::Matrix3d R_n_b = R_n_e * x_.R_e_i * R_i_b;
	Eigen::RowVector3d dpsi_da;
	const double psi_hat = headingOf(R_n_b, &dpsi_da);

	// Freeze: the very same reading while the filter's heading moved.
	if ((float)h.heading_rad == (float)heading_same_rad_) {
		if (sec(t, heading_same_since_ns_) >= p_.heading_freeze_s &&
		    std::fabs(wrapPi(psi_hat - heading_at_same_start_rad_)) > std::max(3 * headingSigma(h), deg2rad(0.3)))
			heading_frozen_ = true;
	} else {
		heading_same_rad_ = h.heading_rad;
		heading_same_since_ns_ = t;
		heading_at_same_start_rad_ = psi_hat;
		heading_frozen_ = false;
	}
	if (heading_frozen_) {
		status_.heading.frozen++;
		return;
	}

	Eigen::Matrix<double, 1, 1> y;
	y(0) = wrapPi(z - psi_hat);
	Eigen::Matrix<double, 1, kStates> H = Eigen::Matrix<double, 1, kStates>::Zero();
	H.block<1, 3>(0, kAtt) = -dpsi_da * R_n_e;
	Eigen::Matrix<double, 1, 1> R;
	R(0) = headingSigma(h) * headingSigma(h);
	StateVector dx;
	double nis;
	if (!kf_.update<1>(y, H, R, p_.heading_gate_sigma, &dx, &nis)) {
		status_.heading.rejected++;
		if (heading_rejected_since_ns_ == 0)
			heading_rejected_since_ns_ = t;
		return;
	}
	applyCorrection(x_, gnss_err_e_m_, dx);
	heading_rejected_since_ns_ = 0;
	last_heading_fused_ns_ = t;
	status_.heading.fused++;
}

// ---------------------------------------------------------------- IMU-less

void Fusion::imuLessGnss(const bb_gnss_fix &f)
{
	const double h = std::isnan(ellipsoidHeight(f)) ? 0.0 : ellipsoidHeight(f);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(f.lat_deg, f.lon_deg);
	il_p_e_ea_m_ = geodeticToEcef({f.lat_deg, f.lon_deg, h});
	Eigen::Vector3d v_n = Eigen::Vector3d::Zero();
	if (!std::isnan(f.vel_ned_m_s[0]) && !std::isnan(f.vel_ned_m_s[1]))
		v_n << f.vel_ned_m_s[0], f.vel_ned_m_s[1], 0.0;
	il_v_e_m_s_ = R_e_n * v_n;
	il_sigma_pos_m_ = horizontalSigma(f, p_.gnss_uere_m);
	il_pos_t_ns_ = f.hdr.t_meas_ns;
	il_have_pos_ = true;
	if (imu_less_) {
		last_gnss_fused_ns_ = f.hdr.t_meas_ns;
		status_.gnss.fused++;
	}
}

void Fusion::imuLessHeading(const bb_heading &h)
{
	double psi;
	if (!trueHeading(h, &psi))
		return;
	if (il_have_heading_ && h.hdr.t_meas_ns > il_heading_t_ns_) {
		const double dt = sec(h.hdr.t_meas_ns, il_heading_t_ns_);
		const double rot = std::isnan(h.rot_rad_s) ? wrapPi(psi - il_heading_rad_) / dt : (double)h.rot_rad_s;
		if (dt < 2.0) // smooth the rate over about a second
			il_rot_rad_s_ += std::min(1.0, dt) * (rot - il_rot_rad_s_);
		else
			il_rot_rad_s_ = 0;
	}
	il_heading_rad_ = psi;
	il_heading_t_ns_ = h.hdr.t_meas_ns;
	il_sigma_heading_rad_ = headingSigma(h);
	il_have_heading_ = true;
	if (imu_less_) {
		last_heading_fused_ns_ = h.hdr.t_meas_ns;
		status_.heading.fused++;
	}
}

PoseEstimate Fusion::imuLessPose(uint64_t t_ns) const
{
	PoseEstimate e;
	e.t_ns = t_ns;
	e.mode = status_.mode;
	e.reasons = status_.reasons;
	if (!il_have_pos_ || !il_have_heading_)
		return e;
	const double dt_p = sec(t_ns, il_pos_t_ns_), dt_h = sec(t_ns, il_heading_t_ns_);
	// Without an IMU nothing carries the pose across a lost sensor: an old
	// fix or heading gives no pose at all (FAILED), never a stale one.
	if (dt_p > p_.gnss_timeout_s || dt_h > headingTimeout())
		return e;
	const Eigen::Vector3d p_a = il_p_e_ea_m_ + il_v_e_m_s_ * dt_p;
	const Geodetic g = ecefToGeodetic(p_a);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	EulerZyx eu;
	eu.yaw_rad = wrapTwoPi(il_heading_rad_ + il_rot_rad_s_ * std::clamp(dt_h, -1.0, 1.0));
	const Eigen::Matrix3d R_n_b = rotationFromEulerZyx(eu);
	e.valid = true;
	e.has_tilt = false;
	e.R_e_s = R_e_n * R_n_b * rotationShipFromBody().transpose();
	e.p_e_es_m = p_a - e.R_e_s * p_.p_s_sa_m;
	e.v_e_es_m_s = il_v_e_m_s_;
	e.R_e_c = e.R_e_s * p_.R_s_c;
	e.p_e_ec_m = e.p_e_es_m + e.R_e_s * p_.p_s_sc_m;
	e.roll_deg = 0;
	e.pitch_deg = 0;
	e.heading_deg = rad2deg(eu.yaw_rad);
	const double st = p_.imu_less_tilt_sigma_rad;
	const double sh = il_sigma_heading_rad_ + std::fabs(dt_h) * deg2rad(0.1);
	e.sigma_att_ned_deg = Eigen::Vector3d(rad2deg(st), rad2deg(st), rad2deg(sh));
	e.P_att_e = R_e_n * Eigen::Vector3d(st * st, st * st, sh * sh).asDiagonal() * R_e_n.transpose();
	const double sp = il_sigma_pos_m_ + std::fabs(dt_p) * 0.2;
	e.sigma_pos_ned_m = Eigen::Vector3d(sp, sp, 1.5 * sp);
	e.P_pos_e = R_e_n * e.sigma_pos_ned_m.array().square().matrix().asDiagonal() * R_e_n.transpose();
	return e;
}

// ---------------------------------------------------------------- output

PoseEstimate Fusion::fromState(const NavState &s, const Covariance &P, uint64_t t_ns) const
{
	PoseEstimate e;
	e.valid = true;
	e.has_tilt = true;
	e.t_ns = t_ns;
	e.mode = status_.mode;
	e.reasons = status_.reasons;
	e.R_e_s = s.R_e_i * R_i_s_;
	e.p_e_es_m = s.p_e_ei_m - e.R_e_s * p_.p_s_si_m;
	e.v_e_es_m_s = s.v_e_ei_m_s;
	e.R_e_c = e.R_e_s * p_.R_s_c;
	e.p_e_ec_m = e.p_e_es_m + e.R_e_s * p_.p_s_sc_m;
	const Geodetic g = ecefToGeodetic(s.p_e_ei_m);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	const Eigen::Matrix3d R_n_b = R_e_n.transpose() * e.R_e_s * rotationShipFromBody();
	const EulerZyx eu = eulerZyxFromRotation(R_n_b);
	e.roll_deg = rad2deg(eu.roll_rad);
	e.pitch_deg = rad2deg(eu.pitch_rad);
	e.heading_deg = rad2deg(wrapTwoPi(eu.yaw_rad));
	e.P_att_e = P.block<3, 3>(kAtt, kAtt);
	e.P_pos_e = P.block<3, 3>(kPos, kPos);
	const Eigen::Matrix3d Pa = R_e_n.transpose() * e.P_att_e * R_e_n;
	const Eigen::Matrix3d Pp = R_e_n.transpose() * e.P_pos_e * R_e_n;
	for (int k = 0; k < 3; k++) {
		e.sigma_att_ned_deg(k) = rad2deg(std::sqrt(std::max(Pa(k, k), 0.0)));
		e.sigma_pos_ned_m(k) = std::sqrt(std::max(Pp(k, k), 0.0));
	}
	return e;
}

PoseEstimate Fusion::poseAt(uint64_t t_ns) const
{
	if (imu_less_ || !aligned_)
		return imuLessPose(t_ns);
	if (t_ns <= x_.t_ns) {
		// In the past of the filter: interpolate its stored states.
		if (history_.empty() || t_ns < history_.front().t_ns) {
			PoseEstimate e = fromState(history_.empty() ? x_ : history_.front(), kf_.P, t_ns);
			e.valid = false; // older than what we keep
			return e;
		}
		auto it = std::lower_bound(history_.begin(), history_.end(), t_ns,
					   [](const NavState &s, uint64_t t) { return s.t_ns < t; });
		if (it == history_.begin() || it->t_ns == t_ns)
			return fromState(*it, kf_.P, t_ns);
		const NavState &b = *it, &a = *(it - 1);
		const double w = sec(t_ns, a.t_ns) / sec(b.t_ns, a.t_ns);
		NavState m = a;
		m.t_ns = t_ns;
		m.p_e_ei_m = (1 - w) * a.p_e_ei_m + w * b.p_e_ei_m;
		m.v_e_ei_m_s = (1 - w) * a.v_e_ei_m_s + w * b.v_e_ei_m_s;
		m.R_e_i = Eigen::Quaterniond(a.R_e_i).slerp(w, Eigen::Quaterniond(b.R_e_i)).toRotationMatrix();
		return fromState(m, kf_.P, t_ns);
	}
	// Ahead of the filter: predict through the buffered IMU samples.
	NavState s = x_;
	ErrorStateFilter kf = kf_;
	GravityModel grav = gravity_;
	Eigen::Vector3d acc = last_accel_, gyr = last_gyro_;
	for (const bb_imu_sample &k : imu_queue_) {
		if (k.hdr.t_meas_ns > t_ns)
			break;
		const Eigen::Vector3d a1 = vec(k.accel_m_s2), g1 = vec(k.gyro_rad_s);
		integrate(s, kf, grav, p_.noise, p_.imu_gap_s, acc, gyr, a1, g1, k.hdr.t_meas_ns, [](uint64_t) {});
		acc = a1;
		gyr = g1;
	}
	PoseEstimate e;
	if (t_ns > s.t_ns) {
		// Past the newest sample: hold its readings (a frame a few ms newer
		// than the IMU). Said in extrapolated_ns.
		const double dt = sec(t_ns, s.t_ns);
		const ImuIncrement inc = mechanize(s, acc, gyr, dt, grav);
		s.t_ns = t_ns;
		kf.predict(s, inc, p_.noise);
	}
	e = fromState(s, kf.P, t_ns);
	e.extrapolated_ns = t_ns > newest_imu_ns_ ? t_ns - newest_imu_ns_ : 0;
	return e;
}

// ---------------------------------------------------------------- status

double Fusion::headingTimeout() const
{
	// The sensor's own rate: a 1 Hz compass is not "lost" after 1 s.
	return std::max(p_.heading_timeout_s, 2.5 * heading_interval_s_);
}

void Fusion::updateStatus(uint64_t t)
{
	uint32_t r = 0;
	if (imu_less_)
		r |= kReasonNoImu;
	else if (!aligned_)
		r |= kReasonAligning;
	if (last_imu_gap_ns_ && sec(t, last_imu_gap_ns_) < 1.0)
		r |= kReasonImuGap;
	const bool gnss_old = last_gnss_fused_ns_ == 0 || sec(t, last_gnss_fused_ns_) > p_.gnss_timeout_s;
	const double heading_timeout_s = headingTimeout();
	const bool heading_old = last_heading_fused_ns_ == 0 || sec(t, last_heading_fused_ns_) > heading_timeout_s;
	if (gnss_frozen_)
		r |= kReasonGnssFrozen;
	else if (gnss_rejected_since_ns_ && sec(t, gnss_rejected_since_ns_) > 1.0)
		r |= kReasonGnssRejected;
	else if (gnss_old)
		r |= kReasonNoGnss;
	if (heading_frozen_)
		r |= kReasonHeadingFrozen;
	else if (heading_rejected_since_ns_ && sec(t, heading_rejected_since_ns_) > 1.0)
		r |= kReasonHeadingRejected;
	else if (heading_old)
		r |= kReasonNoHeading;
	status_.reasons = r;

	if (imu_less_) {
		const bool pos_ok = il_have_pos_ && sec(t, il_pos_t_ns_) <= p_.gnss_timeout_s;
		const bool hdg_ok = il_have_heading_ && sec(t, il_heading_t_ns_) <= heading_timeout_s;
		status_.mode = pos_ok && hdg_ok ? FusionMode::kDegraded
			       : (il_have_pos_ || il_have_heading_) ? FusionMode::kFailed : FusionMode::kInitialising;
	} else if (!aligned_) {
		status_.mode = FusionMode::kInitialising;
	} else {
		status_.mode = r == 0 ? FusionMode::kAligned : FusionMode::kDegraded;
	}
}

} // namespace bb::fusion
