// SPDX-License-Identifier: MIT
// The filter feeding the pose module: a pose of the filter's past carries
// the covariance the filter had at that time (before the pose module,
// poseAt reported the current covariance for every past time, so a frame
// drawn before a GNSS fix showed the fix's certainty), and the prediction
// ahead of the delayed filter grows the covariance.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <map>

using namespace bb;
using namespace bb::fusion;

namespace {

constexpr double kLat = -25.4928, kLon = -48.4888;
constexpr uint64_t kMs = 1000000ULL;

FusionParams params()
{
	FusionParams p;
	p.noise.accel_white_m_s2_rthz = 0.002;
	p.noise.gyro_white_rad_s_rthz = 1e-4;
	p.noise.accel_bias_rw_m_s2_rts = 1e-4;
	p.noise.gyro_bias_rw_rad_s_rts = 1e-6;
	p.noise.gnss_error_sigma_m = 1.0;
	p.noise.gnss_error_vertical_sigma_m = 2.0;
	p.noise.gnss_error_correlation_s = 60;
	return p;
}

// A ship at rest heading north, the chip in ship axes (forward-left-up): it
// measures the negative of normal gravity and the Earth's rotation.
bb_imu_sample imuAt(uint64_t t_ns)
{
	const Eigen::Vector3d f_n = -normalGravityNed_m_s2(kLat, 0.0);
	const Eigen::Vector3d w_n(kEarthRate_rad_s * std::cos(deg2rad(kLat)), 0, -kEarthRate_rad_s * std::sin(deg2rad(kLat)));
	const Eigen::Vector3d f_s(f_n.x(), -f_n.y(), -f_n.z()), w_s(w_n.x(), -w_n.y(), -w_n.z());
	bb_imu_sample s{};
	s.hdr.t_meas_ns = s.hdr.t_rx_ns = t_ns;
	s.hdr.flags = BB_SAMPLE_VALID;
	for (int k = 0; k < 3; k++) {
		s.accel_m_s2[k] = (float)f_s(k);
		s.gyro_rad_s[k] = (float)w_s(k);
	}
	s.temp_c = NAN;
	return s;
}

bb_gnss_fix fixAt(uint64_t t_ns)
{
	bb_gnss_fix f{};
	f.hdr.t_meas_ns = f.hdr.t_rx_ns = t_ns;
	f.hdr.flags = BB_SAMPLE_VALID;
	f.lat_deg = kLat;
	f.lon_deg = kLon;
	f.alt_msl_m = 0;
	f.geoid_sep_m = 0;
	f.vel_ned_m_s[0] = f.vel_ned_m_s[1] = f.vel_ned_m_s[2] = 0;
	f.sog_m_s = f.cog_rad = NAN;
	f.hacc_m = f.vacc_m = NAN;
	f.mag_variation_rad = NAN;
	f.hdop = 1.0;
	f.fix_quality = BB_GNSS_FIX;
	return f;
}

bb_heading headingAt(uint64_t t_ns)
{
	bb_heading h{};
	h.hdr.t_meas_ns = h.hdr.t_rx_ns = t_ns;
	h.hdr.flags = BB_SAMPLE_VALID;
	h.heading_rad = 0;
	h.deviation_rad = h.variation_rad = h.rot_rad_s = NAN;
	h.reference = BB_HEADING_TRUE;
	return h;
}

double horizontalSigma(const Eigen::Matrix3d &P_pos_e)
{
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(kLat, kLon);
	const Eigen::Matrix3d P = R_e_n.transpose() * P_pos_e * R_e_n;
	return std::sqrt(P(0, 0) + P(1, 1));
}

// IMU at 200 Hz, headings at 10 Hz, fixes at 1 Hz on whole seconds, all
// arriving at their time of validity, from 1 s to end_ns. After each IMU
// sample the filter's own (delayed) time and covariance go into *seen.
void feed(Fusion &f, uint64_t end_ns, std::map<uint64_t, Eigen::Matrix3d> *seen)
{
	for (uint64_t t = 1000 * kMs; t <= end_ns; t += 5 * kMs) {
		if (t % (1000 * kMs) == 0)
			f.addGnss(fixAt(t));
		if (t % (100 * kMs) == 0)
			f.addHeading(headingAt(t));
		f.addImu(imuAt(t));
		if (f.aligned())
			(*seen)[f.state().t_ns] = f.covariance().block<3, 3>(kPos, kPos);
	}
}

} // namespace

TEST(PoseFromFusion, APastPoseCarriesTheCovarianceOfItsTime)
{
	Fusion f(params());
	std::map<uint64_t, Eigen::Matrix3d> seen;
	const uint64_t end_ns = 6400 * kMs; // the filter at 6.0 s
	feed(f, end_ns, &seen);
	ASSERT_TRUE(f.aligned());
	ASSERT_EQ(f.state().t_ns, 6000 * kMs);
	const double now = horizontalSigma(f.covariance().block<3, 3>(kPos, kPos));

	// Every stored time the filter passed in the last two seconds: exactly
	// the covariance it had then.
	int checked = 0;
	for (const auto &[t, P] : seen) {
		if (t + 2000 * kMs < f.state().t_ns)
			continue;
		const PoseEstimate e = f.poseAt(t);
		ASSERT_TRUE(e.valid) << t;
		EXPECT_TRUE(e.P_pos_e.isApprox(P, 1e-12)) << "t " << t << " sigma " << horizontalSigma(e.P_pos_e)
							   << " want " << horizontalSigma(P);
		checked++;
	}
	EXPECT_GT(checked, 300);

	// The fix valid at 5.0 s was fused at 5.0 s. A frame 2.5 ms before it
	// has the sigma of the state before the fix; one at the fix, the fix's.
	const uint64_t t_fix = 5000 * kMs;
	const double before = horizontalSigma(f.poseAt(t_fix - 2500000ULL).P_pos_e);
	const double last_before = horizontalSigma(seen.at(t_fix - 5 * kMs));
	const double at_fix = horizontalSigma(f.poseAt(t_fix).P_pos_e);
	EXPECT_NEAR(before, last_before, 1e-3 * last_before);
	EXPECT_GT(before, at_fix * 1.02) << "before " << before << " at the fix " << at_fix;
	EXPECT_NEAR(at_fix, horizontalSigma(seen.at(t_fix)), 1e-9);
	// And the past is not the present: 4.5 s, before the fixes of 5 and 6 s.
	const double past = horizontalSigma(f.poseAt(4500 * kMs).P_pos_e);
	EXPECT_GT(past, now * 1.02) << "past " << past << " now " << now;
	std::printf("horizontal position sigma: 4.5 s %.4f m, 4.9975 s %.4f m, 5.0 s %.4f m, now (6.0 s) %.4f m\n",
		    past, before, at_fix, now);

	// Older than the history (which starts at the alignment, after 2 s, and
	// keeps the largest delay horizon + 2 s): a pose, flagged not valid.
	EXPECT_FALSE(f.poseAt(1500 * kMs).valid);
}

TEST(PoseFromFusion, PredictionAheadGrowsTheCovariance)
{
	Fusion f(params());
	std::map<uint64_t, Eigen::Matrix3d> seen;
	feed(f, 6400 * kMs, &seen);
	ASSERT_TRUE(f.aligned());
	const uint64_t t0 = f.state().t_ns, t_imu = 6400 * kMs;
	const PoseEstimate at_filter = f.poseAt(t0);
	const PoseEstimate mid = f.poseAt(t0 + 200 * kMs);
	const PoseEstimate at_imu = f.poseAt(t_imu);
	const PoseEstimate beyond = f.poseAt(t_imu + 30 * kMs);
	EXPECT_EQ(at_imu.extrapolated_ns, 0u);
	EXPECT_EQ(beyond.extrapolated_ns, 30 * kMs);
	const double s0 = horizontalSigma(at_filter.P_pos_e), s1 = horizontalSigma(mid.P_pos_e),
		     s2 = horizontalSigma(at_imu.P_pos_e), s3 = horizontalSigma(beyond.P_pos_e);
	EXPECT_LT(s0, s1);
	EXPECT_LT(s1, s2);
	EXPECT_LT(s2, s3);
	EXPECT_LT(at_filter.sigma_att_ned_deg.z(), at_imu.sigma_att_ned_deg.z());
	EXPECT_LT(at_imu.sigma_att_ned_deg.z(), beyond.sigma_att_ned_deg.z());
	// At rest the prediction stays where the ship is.
	EXPECT_LT((at_imu.p_e_es_m - at_filter.p_e_es_m).norm(), 0.05);
	std::printf("prediction: horizontal sigma %.4f m at the filter, %.4f m +0.2 s, %.4f m at the newest IMU sample (+0.4 s), %.4f m 30 ms beyond\n",
		    s0, s1, s2, s3);
}
