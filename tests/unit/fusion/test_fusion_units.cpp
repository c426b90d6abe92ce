// SPDX-License-Identifier: MIT
// The filter's parts on their own: mechanization against the Earth model,
// covariance growth against the noise model, the deviation table, magnetic
// headings, and the NMEA epoch assembly that feeds the filter.
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/fusion.h>
#include <bb/ingest/nmea_sampler.h>

#include "integrate.h"

#include <bb/fusion/motion_spread.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

using namespace bb;
using namespace bb::fusion;

namespace {

constexpr double kLat = -25.4928, kLon = -48.4888;

// A chip at rest on the sea surface, axes north-east-down: it measures the
// negative of normal gravity and the Earth's rotation.
NavState atRest(Eigen::Vector3d *f_i, Eigen::Vector3d *w_i)
{
	NavState s;
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(kLat, kLon);
	s.R_e_i = R_e_n;
	s.p_e_ei_m = geodeticToEcef({kLat, kLon, 0.0});
	*f_i = -normalGravityNed_m_s2(kLat, 0.0);
	*w_i = R_e_n.transpose() * Eigen::Vector3d(0, 0, kEarthRate_rad_s);
	return s;
}

} // namespace

TEST(Mechanization, AtRestStaysPut)
{
	Eigen::Vector3d f, w;
	NavState s = atRest(&f, &w);
	const NavState s0 = s;
	GravityModel g;
	for (int k = 0; k < 200 * 60; k++)
		mechanize(s, f, w, 0.005, g);
	// Gravity and Earth rate are consistent with each other and with the
	// simulator: one minute at rest moves nothing.
	EXPECT_LT((s.p_e_ei_m - s0.p_e_ei_m).norm(), 0.01);
	EXPECT_LT(s.v_e_ei_m_s.norm(), 1e-3);
	EXPECT_LT(rotationAngleBetween(s.R_e_i, s0.R_e_i), 1e-7);
}

TEST(Mechanization, GravityTwiceWouldFall)
{
	// The double-counted centrifugal term of eq. C.21 (spec 4.5): at this
	// latitude it is 0.03 m/s^2, 54 m of error in a minute. Our model
	// does not have it (previous test); here is the size we avoided.
	const Eigen::Vector3d p = geodeticToEcef({kLat, kLon, 0.0});
	const Eigen::Vector3d O(0, 0, kEarthRate_rad_s);
	EXPECT_GT(O.cross(O.cross(p)).norm(), 0.02);
}

// A rate that ramps from 0 to 1 rad/s about x between two samples turns the
// chip by the ramp's mean, half of the end value times the step: integrated
// with the end value alone, the attitude was half a sample period late.
TEST(Mechanization, StepsTakeTheReadingsAtTheirMiddle)
{
	Eigen::Vector3d f, w;
	for (const double dt : {0.005, 0.1}) { // one step; a gap in ten 10 ms steps
		NavState s = atRest(&f, &w);
		const NavState s0 = s;
		GravityModel g;
		const Eigen::Vector3d w1 = w + Eigen::Vector3d(1.0, 0, 0);
		const int steps = integrate(
			s, g, 0.05, f, w, f, w1, s.t_ns + (uint64_t)std::llround(dt * 1e9),
			[](const NavState &, const ImuIncrement &) {}, [](uint64_t) {});
		EXPECT_EQ(steps, dt > 0.05 ? 10 : 1);
		EXPECT_NEAR(rotationAngleBetween(s.R_e_i, s0.R_e_i), 0.5 * dt, 1e-6 + 1e-4 * dt) << dt;
	}
}

// Rolling 2 degrees in 12 s: the rate's spread is 2 W / sqrt(2) degrees/s
// (W = 2 pi / 12 s), and a straight line between the samples on either side
// of a gap g misses the rate by up to W^2 spread g^2 / 8, never by more than
// the spread itself.
TEST(MotionSpread, GapDeviationFollowsTheMotionsCurvature)
{
	MotionSpread m;
	const double W = 2 * M_PI / 12, A = deg2rad(2.0), dt = 0.005;
	for (int k = 0; k < 200 * 120; k++) {
		const double t = k * dt;
		m.add(Eigen::Vector3d::Zero(), Eigen::Vector3d(A * W * std::cos(W * t), 0, 0), dt);
	}
	const double spread = A * W / std::sqrt(2.0);
	EXPECT_NEAR(m.gapRateSigma(1e3)[0], spread, 0.05 * spread);
	EXPECT_NEAR(m.gapRateSigma(3.0)[0], W * W * spread * 9 / 8, 0.1 * W * W * spread * 9 / 8);
	EXPECT_LT(m.gapRateSigma(0.5)[0], 0.01 * spread);
	EXPECT_EQ(m.gapRateSigma(3.0)[1], 0.0); // no motion about y
}

TEST(ErrorState, AttitudeVarianceGrowsWithGyroNoise)
{
	Eigen::Vector3d f, w;
	NavState s = atRest(&f, &w);
	ErrorStateFilter kf;
	kf.P.setZero();
	ProcessNoise q;
	q.gyro_white_rad_s_rthz = 1e-3;
	GravityModel g;
	for (int k = 0; k < 1000; k++) {
		const ImuIncrement inc = mechanize(s, f, w, 0.01, g);
		kf.predict(s, inc, q);
	}
	// Angle random walk: variance = psd^2 * T on each axis (10 s).
	for (int i = 0; i < 3; i++)
		EXPECT_NEAR(kf.P(kAtt + i, kAtt + i), 1e-6 * 10, 1e-8);
	// ... and the tilt errors leak into velocity as g * angle.
	EXPECT_GT(kf.P(kVel, kVel), 0.0);
	EXPECT_TRUE(kf.P.isApprox(kf.P.transpose()));
}

TEST(ErrorState, JosephUpdateKeepsCovariancePositive)
{
	ErrorStateFilter kf;
	kf.P = Covariance::Identity() * 1e-6;
	kf.P(kPos, kPos) = 1e6; // badly scaled on purpose
	Eigen::Matrix<double, 1, kStates> H = Eigen::Matrix<double, 1, kStates>::Zero();
	H(0, kPos) = 1;
	Eigen::Matrix<double, 1, 1> y, R;
	y(0) = 0.5;
	R(0) = 1e-6;
	StateVector dx;
	double nis;
	ASSERT_TRUE(kf.update<1>(y, H, R, 5.0, &dx, &nis));
	EXPECT_NEAR(dx(kPos), 0.5, 1e-6);
	const Eigen::SelfAdjointEigenSolver<Covariance> es(kf.P);
	EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
	// And the gate: a 6-sigma innovation is rejected, P untouched.
	const Covariance before = kf.P;
	y(0) = 6 * std::sqrt(kf.P(kPos, kPos) + R(0));
	EXPECT_FALSE(kf.update<1>(y, H, R, 5.0, &dx, &nis));
	EXPECT_EQ(kf.P, before);
}

TEST(Deviation, TableInterpolatesAndWraps)
{
	const std::vector<std::pair<double, double>> t = {
		{deg2rad(0), deg2rad(2)}, {deg2rad(90), deg2rad(-2)}, {deg2rad(270), deg2rad(4)}};
	EXPECT_NEAR(rad2deg(deviationFromTable(t, deg2rad(45))), 0.0, 1e-9);
	EXPECT_NEAR(rad2deg(deviationFromTable(t, deg2rad(180))), 1.0, 1e-9);
	EXPECT_NEAR(rad2deg(deviationFromTable(t, deg2rad(315))), 3.0, 1e-9); // between 270 and 360 (= 0)
	EXPECT_NEAR(rad2deg(deviationFromTable({}, 1.0)), 0.0, 1e-12);
}

namespace {

bb_gnss_fix fixAt(uint64_t t_ns)
{
	bb_gnss_fix f{};
	f.hdr.t_meas_ns = f.hdr.t_rx_ns = t_ns;
	f.hdr.flags = BB_SAMPLE_VALID;
	f.lat_deg = kLat;
	f.lon_deg = kLon;
	f.alt_msl_m = 10;
	f.geoid_sep_m = 0;
	f.vel_ned_m_s[0] = f.vel_ned_m_s[1] = f.vel_ned_m_s[2] = NAN;
	f.hacc_m = f.vacc_m = NAN;
	f.mag_variation_rad = NAN;
	f.hdop = 1.0;
	f.fix_quality = BB_GNSS_FIX;
	return f;
}

} // namespace

TEST(ImuLess, MagneticHeadingBecomesTrue)
{
	FusionParams p;
	p.imu_enabled = false;
	p.magnetic_variation_rad = deg2rad(-20); // used only without one in the sentence
	p.deviation_table_rad = {{0.0, deg2rad(1.5)}};
	Fusion f(p);
	f.addGnss(fixAt(1000000000ULL));
	bb_heading h{};
	h.hdr.t_meas_ns = 1000000000ULL;
	h.hdr.flags = BB_SAMPLE_VALID;
	h.heading_rad = (float)deg2rad(100);
	h.deviation_rad = NAN;
	h.variation_rad = (float)deg2rad(-18); // from the HDG sentence
	h.rot_rad_s = NAN;
	h.reference = BB_HEADING_MAGNETIC;
	f.addHeading(h);
	const PoseEstimate e = f.poseAt(1000000000ULL);
	ASSERT_TRUE(e.valid);
	EXPECT_FALSE(e.has_tilt);
	EXPECT_NEAR(e.heading_deg, 100 + 1.5 - 18, 1e-4);
	EXPECT_EQ(f.status().mode, FusionMode::kDegraded);
	EXPECT_TRUE(f.status().reasons & kReasonNoImu);
	// Two seconds without a heading: HEADING LOST and no longer usable.
	f.advanceTo(1000000000ULL + 3000000000ULL);
	EXPECT_TRUE(f.status().reasons & kReasonNoHeading);
	EXPECT_EQ(f.status().mode, FusionMode::kFailed);
}

TEST(ImuLess, MagneticHeadingTakesTheVariationOfRmcWhenItHasNone)
{
	FusionParams p;
	p.imu_enabled = false;
	p.magnetic_variation_rad = deg2rad(-20);
	Fusion f(p);
	bb_gnss_fix x = fixAt(1000000000ULL);
	x.mag_variation_rad = (float)deg2rad(-21.5); // RMC's
	f.addGnss(x);
	bb_heading h{};
	h.hdr.t_meas_ns = 1000000000ULL;
	h.hdr.flags = BB_SAMPLE_VALID;
	h.heading_rad = (float)deg2rad(100); // HDM: magnetic, no deviation, no variation
	h.deviation_rad = h.variation_rad = h.rot_rad_s = NAN;
	h.reference = BB_HEADING_MAGNETIC;
	f.addHeading(h);
	EXPECT_NEAR(f.poseAt(1000000000ULL).heading_deg, 100 - 21.5, 1e-4);
}

TEST(ImuLess, RejectsVoidAndDeadReckoningFixes)
{
	FusionParams p;
	p.imu_enabled = false;
	Fusion f(p);
	bb_gnss_fix x = fixAt(1000000000ULL);
	x.fix_quality = BB_GNSS_DEAD_RECKONING;
	f.addGnss(x);
	x.fix_quality = BB_GNSS_NO_FIX;
	f.addGnss(x);
	x.fix_quality = BB_GNSS_FIX;
	x.hdr.flags = 0;
	f.addGnss(x);
	EXPECT_EQ(f.status().gnss.invalid, 3u);
	EXPECT_FALSE(f.poseAt(1000000000ULL).valid);
}

namespace {

struct Captured {
	std::vector<bb_gnss_fix> fixes;
	std::vector<bb_heading> headings;
	std::vector<bb_water_speed> water;
	std::vector<bb_rate_of_turn> rot;
	std::vector<bb_attitude> att;
	ingest::SampleSink sink()
	{
		ingest::SampleSink s;
		s.gnss = [this](const bb_gnss_fix &f) { fixes.push_back(f); };
		s.heading = [this](const bb_heading &h) { headings.push_back(h); };
		s.water = [this](const bb_water_speed &w) { water.push_back(w); };
		s.rot = [this](const bb_rate_of_turn &r) { rot.push_back(r); };
		s.attitude = [this](const bb_attitude &a) { att.push_back(a); };
		return s;
	}
};

std::string withChecksum(const std::string &body)
{
	unsigned char c = 0;
	for (char ch : body)
		c ^= (unsigned char)ch;
	char buf[8];
	std::snprintf(buf, sizeof buf, "*%02X\r\n", c);
	return "$" + body + buf;
}

} // namespace

TEST(NmeaSampler, OneFixPerEpochStampedAtItsFirstByte)
{
	ingest::NmeaSamplerConfig c;
	c.baud_bd = 38400;
	c.latency_ns = 110000000ULL;
	ingest::NmeaSampler s(c);
	Captured cap;
	const auto sink = cap.sink();
	auto epoch = [&](const char *hhmmss, uint64_t t_ns) {
		const std::string text =
			withChecksum(std::string("GPGGA,") + hhmmss + ",2529.568,S,04829.326,W,1,08,0.9,10.0,M,0.0,M,,") +
			withChecksum(std::string("GPRMC,") + hhmmss + ",A,2529.568,S,04829.326,W,12.0,90.0,150921,,,A") +
			withChecksum(std::string("GPGST,") + hhmmss + ",1.0,1.0,1.0,0.0,0.7,0.7,2.0");
		s.feed((const uint8_t *)text.data(), text.size(), t_ns, sink);
	};
	epoch("140000.00", 5000000000ULL);
	EXPECT_EQ(cap.fixes.size(), 0u); // the end of an epoch is not known yet
	// The next epoch's GGA closes the first (another time of day) and
	// teaches that GST ends an epoch: the second is out at its own GST.
	epoch("140000.20", 5200000000ULL);
	ASSERT_EQ(cap.fixes.size(), 2u);
	epoch("140000.40", 5400000000ULL);
	ASSERT_EQ(cap.fixes.size(), 3u);
	const bb_gnss_fix &f = cap.fixes[1];
	EXPECT_EQ(f.hdr.t_rx_ns, 5200000000ULL); // the read's first byte is the GGA's
	EXPECT_EQ(f.hdr.t_meas_ns, 5200000000ULL - 110000000ULL);
	EXPECT_NEAR(f.lat_deg, -(25 + 29.568 / 60), 1e-9);
	EXPECT_NEAR(f.hacc_m, std::sqrt(2.0) * 0.7, 1e-6);
	EXPECT_NEAR(f.vel_ned_m_s[1], 12.0 * 1852 / 3600, 1e-3); // 12 kn due east
	EXPECT_EQ(f.fix_quality, BB_GNSS_FIX);
	EXPECT_EQ(cap.fixes[2].hdr.seq, 2u);
}

TEST(NmeaSampler, SentenceTimeIsItsFirstByteAtTheLineRate)
{
	ingest::NmeaSamplerConfig c;
	c.baud_bd = 4800;
	c.latency_ns = 0;
	ingest::NmeaSampler s(c);
	Captured cap;
	const std::string a = withChecksum("HEHDT,90.0,T"), b = withChecksum("HEHDT,91.0,T");
	const std::string both = a + b;
	s.feed((const uint8_t *)both.data(), both.size(), 1000000000ULL, cap.sink());
	ASSERT_EQ(cap.headings.size(), 2u);
	EXPECT_EQ(cap.headings[0].hdr.t_rx_ns, 1000000000ULL);
	// The second sentence started a.size() characters later, 10 bits each.
	EXPECT_NEAR((double)cap.headings[1].hdr.t_rx_ns - 1e9, a.size() * 10.0 / 4800 * 1e9, 1e3);
}

TEST(NmeaSampler, SpeedLogAndRateOfTurnAreNotHeadings)
{
	ingest::NmeaSamplerConfig c;
	c.baud_bd = 4800;
	c.latency_ns = 100000000ULL;
	c.source = 3;
	ingest::NmeaSampler s(c);
	Captured cap;
	const std::string text = withChecksum("VWVHW,231.4,T,,M,10.05,N,18.61,K") + withChecksum("VWVHW,,T,,M,10.10,N,,K") +
				 withChecksum("HEROT,-12.3,A");
	s.feed((const uint8_t *)text.data(), text.size(), 2000000000ULL, cap.sink());
	ASSERT_EQ(cap.water.size(), 2u);
	EXPECT_TRUE(cap.headings.empty());
	EXPECT_TRUE(cap.fixes.empty());
	EXPECT_EQ(s.waterSpeeds(), 2u);
	EXPECT_EQ(cap.water[0].hdr.t_meas_ns, 1900000000ULL);
	EXPECT_EQ(cap.water[0].hdr.source, 3u);
	EXPECT_EQ(cap.water[1].hdr.seq, 1u);
	EXPECT_NEAR(cap.water[1].longitudinal_m_s, 10.10 * 1852 / 3600, 1e-5);
	ASSERT_EQ(cap.rot.size(), 1u); // a ROT is a rate of turn, not a heading either
	EXPECT_EQ(s.ratesOfTurn(), 1u);
	EXPECT_NEAR(cap.rot[0].rot_rad_s, -12.3 / 60 * M_PI / 180, 1e-7);
}

TEST(WaterSpeed, AbsurdOrVoidReadingsAreCountedInvalid)
{
	FusionParams p;
	Fusion f(p);
	bb_water_speed w{};
	w.hdr.t_meas_ns = 1000000000ULL;
	w.hdr.flags = BB_SAMPLE_VALID;
	w.longitudinal_m_s = 55.0f; // 107 kn
	w.transverse_m_s = NAN;
	f.addWaterSpeed(w);
	w.longitudinal_m_s = NAN;
	f.addWaterSpeed(w);
	w.longitudinal_m_s = 5.0f;
	w.hdr.flags = 0;
	f.addWaterSpeed(w);
	EXPECT_EQ(f.status().water.received, 3u);
	EXPECT_EQ(f.status().water.invalid, 3u);
	// A good reading before the filter is aligned is neither invalid nor fused.
	w.hdr.flags = BB_SAMPLE_VALID;
	f.addWaterSpeed(w);
	EXPECT_EQ(f.status().water.invalid, 3u);
	EXPECT_EQ(f.status().water.fused, 0u);
}

TEST(RateOfTurn, VoidOrNanReadingsAreCountedInvalid)
{
	FusionParams p;
	Fusion f(p);
	bb_rate_of_turn r{};
	r.hdr.t_meas_ns = 1000000000ULL;
	r.rot_rad_s = 0.01f; // status V
	f.addRateOfTurn(r);
	r.hdr.flags = BB_SAMPLE_VALID;
	r.rot_rad_s = NAN;
	f.addRateOfTurn(r);
	EXPECT_EQ(f.status().rot.received, 2u);
	EXPECT_EQ(f.status().rot.invalid, 2u);
}

TEST(NmeaSampler, MotionSensorAttitudeWithThePortsSigns)
{
	// GIVEN a port whose unit sends roll positive port down
	ingest::NmeaSamplerConfig c;
	c.baud_bd = 38400;
	c.latency_ns = 20000000ULL;
	c.roll_sign = -1;
	ingest::NmeaSampler s(c);
	Captured cap;
	const std::string text = withChecksum("PASHR,120000.00,45.00,T,2.00,-1.00,0.30,0.02,0.02,0.1,1,1") +
				 withChecksum("PASHR,120000.04,,T,2.10,-1.00") + withChecksum("APXDR,A,0.5,D,PTCH") +
				 withChecksum("IIXDR,C,19.5,C,AIRTEMP");
	s.feed((const uint8_t *)text.data(), text.size(), 2000000000ULL, cap.sink());
	// THEN three attitudes with its roll turned into ours, a heading from
	// the PASHR that has one, and the temperature is nobody's
	ASSERT_EQ(cap.att.size(), 3u);
	EXPECT_EQ(s.attitudes(), 3u);
	EXPECT_NEAR(cap.att[0].roll_rad, -deg2rad(2.0), 1e-6);
	EXPECT_NEAR(cap.att[0].pitch_rad, -deg2rad(1.0), 1e-6);
	EXPECT_NEAR(cap.att[0].heave_m, 0.3, 1e-6);
	EXPECT_NEAR(cap.att[2].pitch_rad, deg2rad(0.5), 1e-6);
	EXPECT_TRUE(std::isnan(cap.att[2].roll_rad));
	ASSERT_EQ(cap.headings.size(), 1u);
	EXPECT_NEAR(cap.headings[0].heading_rad, deg2rad(45), 1e-6);
	EXPECT_EQ(cap.att[1].hdr.seq, 1u);
	EXPECT_TRUE(cap.fixes.empty());
}

namespace {

bb_attitude attitudeAt(uint64_t t_ns, double roll_deg, double pitch_deg)
{
	bb_attitude a{};
	a.hdr.t_meas_ns = a.hdr.t_rx_ns = t_ns;
	a.hdr.flags = BB_SAMPLE_VALID;
	a.roll_rad = (float)deg2rad(roll_deg);
	a.pitch_rad = (float)deg2rad(pitch_deg);
	a.heave_m = NAN;
	a.sigma_roll_rad = a.sigma_pitch_rad = NAN;
	return a;
}

} // namespace

TEST(ImuLess, MotionSensorGivesTheTiltAndItsSigma)
{
	// GIVEN no IMU, a fix, a heading and a motion sensor at 25 Hz
	FusionParams p;
	p.imu_enabled = false;
	p.attitude_sigma_rad = deg2rad(0.05);
	Fusion f(p);
	const uint64_t t0 = 1000000000ULL;
	f.addGnss(fixAt(t0));
	bb_heading h{};
	h.hdr.t_meas_ns = t0;
	h.hdr.flags = BB_SAMPLE_VALID;
	h.heading_rad = (float)deg2rad(90);
	h.deviation_rad = h.variation_rad = h.rot_rad_s = NAN;
	h.reference = BB_HEADING_TRUE;
	f.addHeading(h);
	f.addAttitude(attitudeAt(t0, 4.0, -1.0));
	f.addAttitude(attitudeAt(t0 + 40000000ULL, 4.4, -1.0));
	// THEN between two readings the tilt is interpolated, with their sigma
	PoseEstimate e = f.poseAt(t0 + 20000000ULL);
	ASSERT_TRUE(e.valid);
	EXPECT_TRUE(e.has_tilt);
	EXPECT_NEAR(e.roll_deg, 4.2, 1e-4);
	EXPECT_NEAR(e.pitch_deg, -1.0, 1e-4);
	// heading east: roll is about east, pitch about south
	EXPECT_NEAR(e.sigma_att_ned_deg.y(), 0.05, 1e-6);
	EXPECT_NEAR(e.sigma_att_ned_deg.x(), 0.05, 1e-6);
	// AND after the newest it is carried on at its rate, less sure
	e = f.poseAt(t0 + 80000000ULL);
	EXPECT_NEAR(e.roll_deg, 4.8, 1e-4);
	EXPECT_GT(e.sigma_att_ned_deg.y(), 0.05 + 1e-4);
	// AND older than attitude_timeout_s: level, with the large sigma
	e = f.poseAt(t0 + 40000000ULL + (uint64_t)(p.attitude_timeout_s * 1e9) + 1000000ULL);
	EXPECT_FALSE(e.has_tilt);
	EXPECT_EQ(e.roll_deg, 0.0);
	EXPECT_NEAR(e.sigma_att_ned_deg.y(), rad2deg(p.imu_less_tilt_sigma_rad), 1e-6);
	EXPECT_EQ(f.status().attitude.received, 2u);
}

TEST(Attitude, AbsurdReadingsAreCountedInvalid)
{
	FusionParams p;
	Fusion f(p);
	f.addAttitude(attitudeAt(1000000000ULL, 75.0, 0.0));  // capsized
	f.addAttitude(attitudeAt(1000000000ULL, 0.0, 45.0));  // no ship pitches so
	bb_attitude a = attitudeAt(1000000000ULL, NAN, NAN);
	f.addAttitude(a);
	a = attitudeAt(1000000000ULL, 1.0, 1.0);
	a.hdr.flags = 0;
	f.addAttitude(a);
	EXPECT_EQ(f.status().attitude.received, 4u);
	EXPECT_EQ(f.status().attitude.invalid, 4u);
}
