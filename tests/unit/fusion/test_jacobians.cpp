// SPDX-License-Identifier: MIT
// The filter's hand-written Jacobians against central finite differences of
// the nonlinear models they linearise, at random but realistic states: any
// latitude, any heading and chip mounting, a ship's velocity, biases and
// lever arms of tens of metres. A sign or a term wrong in F or H moves an
// entry by at least the size of its smallest term (the Earth rate,
// 7.3e-5 rad/s, is the smallest in F); the tolerances below are orders of
// magnitude under that and over the finite differences' own error.
//
// The models are the library's own (mechanize(), the measurement models of
// service/fusion/measurement_models.h), so nothing is restated here but the
// error convention of error_state.h: dx = estimate - truth, the attitude
// error a rotation on the left in ECEF, R_e_i = Exp(dpsi) R_true.
#include "error_model.h"
#include "measurement_models.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/fusion/error_state.h>
#include <bb/fusion/nav_state.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace bb;
using namespace bb::fusion;

namespace {

using Jacobian = Eigen::Matrix<double, kStates, kStates>;

// A nominal state, the GNSS-error estimate beside it, and the installation
// and IMU readings the models take.
struct Case {
	NavState x;
	Eigen::Vector3d n_e = Eigen::Vector3d::Zero(); // GNSS error estimate, ECEF
	Eigen::Vector2d c_ne = Eigen::Vector2d::Zero(); // current estimate, north and east
	Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero(); // raw, chip axes
	Eigen::Vector3d l_i_sa = Eigen::Vector3d::Zero(); // antenna lever arm, chip axes
	Eigen::Matrix3d R_i_b = Eigen::Matrix3d::Identity(); // FRD body axes into chip axes
	double lat_deg = 0;
};

Case randomCase(std::mt19937 &rng)
{
	auto u = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
	Case c;
	c.lat_deg = u(-80, 80);
	const double lon = u(-180, 180), h = u(-30, 300);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(c.lat_deg, lon);
	EulerZyx e;
	e.yaw_rad = u(0, 2 * kPi);
	e.pitch_rad = deg2rad(u(-10, 10));
	e.roll_rad = deg2rad(u(-30, 30));
	// The chip in any orientation on board.
	const Eigen::Matrix3d R_b_i = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
	c.R_i_b = R_b_i.transpose();
	c.x.R_e_i = R_e_n * rotationFromEulerZyx(e) * R_b_i;
	c.x.p_e_ei_m = geodeticToEcef({c.lat_deg, lon, h});
	c.x.v_e_ei_m_s = R_e_n * Eigen::Vector3d(u(-10, 10), u(-10, 10), u(-1, 1));
	c.x.b_a_m_s2 = Eigen::Vector3d(u(-0.1, 0.1), u(-0.1, 0.1), u(-0.1, 0.1));
	c.x.b_g_rad_s = Eigen::Vector3d(u(-0.01, 0.01), u(-0.01, 0.01), u(-0.01, 0.01));
	c.n_e = Eigen::Vector3d(u(-3, 3), u(-3, 3), u(-5, 5));
	c.c_ne = Eigen::Vector2d(u(-1.5, 1.5), u(-1.5, 1.5));
	// Readings: gravity's reaction plus a ship's accelerations and rates.
	const Eigen::Vector3d f_e = -R_e_n * normalGravityNed_m_s2(c.lat_deg, h) +
				    R_e_n * Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1));
	c.accel = c.x.R_e_i.transpose() * f_e + c.x.b_a_m_s2;
	c.gyro = Eigen::Vector3d(u(-0.2, 0.2), u(-0.2, 0.2), u(-0.2, 0.2)) + c.x.b_g_rad_s;
	c.l_i_sa = Eigen::Vector3d(u(-60, 60), u(-60, 60), u(-60, 60));
	// A camera looking anywhere from the ship.
	c.x.R_s_c = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
	return c;
}

Eigen::Matrix3d expRotation(const Eigen::Vector3d &a)
{
	const double n = a.norm();
	return n > 0 ? Eigen::AngleAxisd(n, a / n).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d logRotation(const Eigen::Matrix3d &R)
{
	const Eigen::AngleAxisd aa(R);
	return aa.angle() * aa.axis();
}

// x (+) d, the estimate whose error is d.
void perturb(NavState &x, Eigen::Vector3d &n_e, Eigen::Vector2d &c_ne, const StateVector &d)
{
	x.R_e_i = expRotation(d.segment<3>(kAtt)) * x.R_e_i;
	x.v_e_ei_m_s += d.segment<3>(kVel);
	x.p_e_ei_m += d.segment<3>(kPos);
	x.b_a_m_s2 += d.segment<3>(kBa);
	x.b_g_rad_s += d.segment<3>(kBg);
	n_e += d.segment<3>(kGnssErr);
	c_ne += d.segment<2>(kCur);
	x.R_s_c = expRotation(d.segment<3>(kMnt)) * x.R_s_c;
}

// est (-) truth.
StateVector errorOf(const NavState &est, const Eigen::Vector3d &n_est, const Eigen::Vector2d &c_est, const NavState &tru,
		    const Eigen::Vector3d &n_tru, const Eigen::Vector2d &c_tru)
{
	StateVector d;
	d.segment<3>(kAtt) = logRotation(est.R_e_i * tru.R_e_i.transpose());
	d.segment<3>(kVel) = est.v_e_ei_m_s - tru.v_e_ei_m_s;
	d.segment<3>(kPos) = est.p_e_ei_m - tru.p_e_ei_m;
	d.segment<3>(kBa) = est.b_a_m_s2 - tru.b_a_m_s2;
	d.segment<3>(kBg) = est.b_g_rad_s - tru.b_g_rad_s;
	d.segment<3>(kGnssErr) = n_est - n_tru;
	d.segment<2>(kCur) = c_est - c_tru;
	d.segment<3>(kMnt) = logRotation(est.R_s_c * tru.R_s_c.transpose());
	return d;
}

// Finite-difference steps per error state. ECEF coordinates round to 1e-9 m
// at 6.4e6 m, so the steps are as large as each model's curvature allows:
// the models are linear in velocity, biases and the GNSS error, nearly so
// in position (gravity's curvature, 1e-13 per m^2); in attitude the
// five-point difference below leaves h^4 / 30 of a rotation's fifth-order
// term, 3e-10 relative for 1e-2 rad.
StateVector steps()
{
	StateVector h;
	h << Eigen::Vector3d::Constant(1e-2), Eigen::Vector3d::Constant(10.0), Eigen::Vector3d::Constant(100.0),
		Eigen::Vector3d::Constant(1.0), Eigen::Vector3d::Constant(0.1), Eigen::Vector3d::Constant(1.0),
		Eigen::Vector3d::Constant(1e-2), Eigen::Vector2d::Constant(0.1);
	return h;
}

// d f(d) / d(d_j) at d = 0, by the five-point central difference (error
// O(h^4)).
template <class Fun>
auto derivative(Fun f, int j, double h)
{
	StateVector d = StateVector::Zero();
	d(j) = h;
	return ((8.0 * (f(d) - f(-d)) - (f(2 * d) - f(-2 * d))) / (12 * h)).eval();
}

constexpr double kCorrelation_s = 60;

// The nonlinear model of the error dynamics: both the truth and the estimate
// x (+) d mechanized over dt_s with the same raw readings (each removes its
// own bias estimate), the GNSS error decaying as the filter decays it.
// Returns the estimate's error at the end.
StateVector errorAfterStep(const Case &c, const StateVector &d, double dt_s)
{
	NavState tru = c.x, est = c.x;
	Eigen::Vector3d n_tru = c.n_e, n_est = c.n_e;
	Eigen::Vector2d c_tru = c.c_ne, c_est = c.c_ne;
	perturb(est, n_est, c_est, d);
	// Fresh models: exact normal gravity at each position. The filter's
	// cache holds gravity over a metre horizontally, which would hide the
	// horizontal gradient this test looks at.
	GravityModel g_tru, g_est;
	mechanize(tru, c.accel, c.gyro, dt_s, g_tru);
	mechanize(est, c.accel, c.gyro, dt_s, g_est);
	n_tru *= gnssErrorDecay(dt_s, kCorrelation_s);
	n_est *= gnssErrorDecay(dt_s, kCorrelation_s);
	return errorOf(est, n_est, c_est, tru, n_tru, c_tru);
}

// Phi(dt) by central differences, then F = d Phi / dt at 0 by Richardson
// extrapolation of (Phi - I) / dt from dt and dt / 2: the first-order
// terms of the step (the trapezoidal position, the mid-interval attitude)
// cancel, what is left is O(dt^2 |F|^3), below 1e-9 here.
Jacobian numericF(const Case &c)
{
	const StateVector h = steps();
	auto D = [&](double dt) {
		Jacobian Phi;
		for (int j = 0; j < kStates; j++)
			Phi.col(j) = derivative([&](const StateVector &d) { return errorAfterStep(c, d, dt); }, j, h(j));
		return Jacobian((Phi - Jacobian::Identity()) / dt);
	};
	const double dt = 8e-3;
	return Jacobian((8 * D(dt / 4) - 6 * D(dt / 2) + D(dt)) / 3);
}

// F as the filter has it, at the start of the step (the linearisation point
// of the derivative above): F = F I by the block product predict() uses.
Jacobian codeF(const Case &c, ImuIncrement *inc_out = nullptr)
{
	ImuIncrement inc;
	inc.dt_s = 0.005;
	inc.f_i_m_s2 = c.accel - c.x.b_a_m_s2;
	inc.w_i_rad_s = c.gyro - c.x.b_g_rad_s;
	inc.f_e_m_s2 = c.x.R_e_i * inc.f_i_m_s2;
	ProcessNoise q;
	q.gnss_error_correlation_s = kCorrelation_s;
	if (inc_out)
		*inc_out = inc;
	return timesF<kStates>(errorModel(c.x, inc, q), Jacobian::Identity());
}

// H by central differences of a measurement model: y = z - h(x (+) d), so
// H = -dh/dd.
template <int M, class Model>
Eigen::Matrix<double, M, kStates> numericH(const Case &c, Model model, bool angle = false,
					   const StateVector &h = steps())
{
	const Eigen::Matrix<double, M, 1> h0 = model(c.x, c.n_e, c.c_ne);
	auto innovation = [&](const StateVector &d) {
		NavState x = c.x;
		Eigen::Vector3d n_e = c.n_e;
		Eigen::Vector2d c_ne = c.c_ne;
		perturb(x, n_e, c_ne, d);
		// Relative to the unperturbed prediction: keeps headings away
		// from the wrap at +-pi.
		Eigen::Matrix<double, M, 1> y = h0 - model(x, n_e, c_ne);
		if (angle)
			y = y.unaryExpr([](double a) { return wrapPi(a); });
		return y;
	};
	Eigen::Matrix<double, M, kStates> H;
	for (int j = 0; j < kStates; j++)
		H.col(j) = derivative(innovation, j, h(j));
	return H;
}

const char *const kBlockNames[] = {"att", "vel", "pos", "ba", "bg", "gnss", "mnt", "cur"};
constexpr int kBlocks = 8; // of three states, the current's of two

constexpr int kCases = 25;

// The largest |code - finite difference| in each block of three columns
// (and of three rows), over all cases; printed for the record.
template <int R>
struct WorstPerBlock {
	static constexpr int kRows = (R + 2) / 3;
	double e[kRows][kBlocks] = {};

	template <class A, class B>
	void add(const A &code, const B &numeric)
	{
		for (int br = 0; br < kRows; br++)
			for (int bc = 0; bc < kBlocks; bc++) {
				const int rows = std::min(3, R - 3 * br), cols = std::min(3, kStates - 3 * bc);
				const double d = (code.block(3 * br, 3 * bc, rows, cols) - numeric.block(3 * br, 3 * bc, rows, cols))
							 .cwiseAbs()
							 .maxCoeff();
				e[br][bc] = std::max(e[br][bc], d);
			}
	}
	void print(const char *what, const char *const *row_names) const
	{
		std::printf("%s, largest |code - finite difference| per block over %d states:\n       ", what, kCases);
		for (const char *n : kBlockNames)
			std::printf(" %8s", n);
		std::printf("\n");
		for (int br = 0; br < kRows; br++) {
			std::printf("  %-4s ", row_names[br]);
			for (int bc = 0; bc < kBlocks; bc++)
				std::printf(" %8.1e", e[br][bc]);
			std::printf("\n");
		}
	}
};

} // namespace

TEST(Jacobians, ErrorDynamicsF)
{
	std::mt19937 rng(20240611);
	WorstPerBlock<kStates> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		Jacobian Fn = numericF(c);
		const Jacobian Fc = codeF(c);
		// Gravity gradient: the filter keeps its vertical part 2 g / r
		// (C.63) and leaves out the horizontal -g / r on each horizontal
		// axis (the Schuler term, 1.5e-6 s^-2: 0.05 % of an error's growth
		// over a minute's GNSS outage). So: the vertical against normal
		// gravity's own gradient, within 1 % (the filter's 9.80665 m/s^2
		// over the geocentric radius against the ellipsoid's free-air
		// gradient); the rest within g / r; then the block is set to the
		// filter's own so that the table shows the vertical only.
		const Eigen::Vector3d u = c.x.p_e_ei_m.normalized();
		const Eigen::Matrix3d Fc_vp = Fc.block<3, 3>(kVel, kPos), Fn_vp = Fn.block<3, 3>(kVel, kPos);
		const double vc = u.dot(Fc_vp * u), vn = u.dot(Fn_vp * u);
		EXPECT_GT(vn, 3.0e-6) << "case " << n;
		EXPECT_NEAR(vc, vn, 0.01 * vn) << "vertical gravity gradient, case " << n;
		EXPECT_LT((Fc_vp - Fn_vp).cwiseAbs().maxCoeff(), 1.02 * 9.8 / c.x.p_e_ei_m.norm()) << "case " << n;
		Fn.block<3, 3>(kVel, kPos) = Fc_vp + (vn - vc) * u * u.transpose();
		worst.add(Fc, Fn);
	}
	worst.print("F", kBlockNames);
	// Tolerances by rows, an order of magnitude over what the differences
	// themselves leave (the table) and under each row's smallest term:
	//  - attitude rows: floor 1e-10; smallest term the Earth rate, 7.3e-5;
	//  - velocity rows: floor 1e-8; smallest term the Coriolis 2 x 7.3e-5;
	//  - position rows: floor 1e-4, ECEF positions rounded to 1e-9 m
	//    divided by step and interval; the only term is the identity;
	//  - bias, GNSS-error and current rows: exact to 1e-12; the decay 1 / 60 s.
	const double tol[kBlocks] = {1e-8, 1e-7, 1e-3, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10};
	for (int br = 0; br < kBlocks; br++)
		for (int bc = 0; bc < kBlocks; bc++)
			EXPECT_LT(worst.e[br][bc], tol[br]) << "F block d(" << kBlockNames[br] << ")/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, PredictIsFirstOrderTransition)
{
	// predict() never forms F: its block products must be Phi P Phi^T with
	// Phi = I + F dt for the F just checked (noise off).
	std::mt19937 rng(7);
	for (int n = 0; n < 5; n++) {
		const Case c = randomCase(rng);
		ImuIncrement inc;
		const Jacobian F = codeF(c, &inc);
		ErrorStateFilter kf;
		const Jacobian A = Jacobian::Random();
		kf.P = A * A.transpose() + Jacobian::Identity();
		const Jacobian P0 = kf.P;
		ProcessNoise q;
		q.gnss_error_correlation_s = kCorrelation_s;
		kf.predict(c.x, inc, q);
		const Jacobian Phi = Jacobian::Identity() + F * inc.dt_s;
		const Jacobian expect = Phi * P0 * Phi.transpose();
		// Rounding only: sums of 18 products of order 1.
		EXPECT_LT((kf.P - expect).cwiseAbs().maxCoeff(), 1e-12 * expect.cwiseAbs().maxCoeff()) << "case " << n;
	}
}

// Tolerance of the measurement Jacobians: the five-point differences leave
// under 1e-7 (the tables), ECEF rounding over 0.01 rad included; the
// smallest term that can be wrong is a lever-arm entry, centimetres of
// lever arm per radian at the least.
constexpr double kTolH = 1e-6;

TEST(Jacobians, GnssPosition)
{
	std::mt19937 rng(11);
	WorstPerBlock<3> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<3> m = gnssPositionModel(c.x, c.l_i_sa, c.n_e);
		const auto Hn = numericH<3>(
			c, [&](const NavState &x, const Eigen::Vector3d &n_e, const Eigen::Vector2d &) {
				return gnssPositionModel(x, c.l_i_sa, n_e).h;
			});
		worst.add(m.H, Hn);
	}
	const char *rows[] = {"pos"};
	worst.print("GNSS position H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "d(antenna position)/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, GnssVelocity)
{
	std::mt19937 rng(13);
	WorstPerBlock<3> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<3> m = gnssVelocityModel(c.x, c.gyro, c.l_i_sa);
		const auto Hn = numericH<3>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) {
				return gnssVelocityModel(x, c.gyro, c.l_i_sa).h;
			});
		worst.add(m.H, Hn);
	}
	const char *rows[] = {"vel"};
	worst.print("GNSS velocity H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "d(antenna velocity)/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, Heading)
{
	std::mt19937 rng(17);
	WorstPerBlock<1> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<1> m = headingModel(c.x, c.R_i_b);
		Eigen::Matrix<double, 1, kStates> Hn = numericH<1>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) {
				return headingModel(x, c.R_i_b).h;
			}, true);
		// Position: the local north turns as the position moves (meridian
		// convergence, tan(lat) / R per metre east), and moving tilts the
		// local level by 1 / R per metre, which turns the yaw of a tilted
		// body by up to tan(tilt) of that (< 1 here). The filter leaves
		// both out (1e-6 rad/m at 80 degrees: metres of position error
		// turn north by microradians); check that they are that small and
		// leave them out of the table.
		const double bound = (std::fabs(std::tan(deg2rad(c.lat_deg))) + 1.0) / 6.3e6;
		const double code_pos = m.H.block<1, 3>(0, kPos).norm(), num_pos = Hn.block<1, 3>(0, kPos).norm();
		EXPECT_EQ(code_pos, 0.0);
		EXPECT_LT(num_pos, bound) << "case " << n;
		Hn.block<1, 3>(0, kPos).setZero();
		worst.add(m.H, Hn);
	}
	const char *rows[] = {"hdg"};
	worst.print("Heading H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "d(heading)/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, RollPitch)
{
	// A motion sensor's roll and pitch: attitude only; the local level's
	// turn with the position (1 / R per metre) is left out, as for the
	// heading.
	std::mt19937 rng(31);
	WorstPerBlock<2> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<2> m = rollPitchModel(c.x, c.R_i_b);
		Eigen::Matrix<double, 2, kStates> Hn = numericH<2>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) {
				return rollPitchModel(x, c.R_i_b).h;
			}, true);
		const double bound = 2.0 / 6.3e6;
		EXPECT_EQ((m.H.block<2, 3>(0, kPos).norm()), 0.0);
		EXPECT_LT((Hn.block<2, 3>(0, kPos).norm()), bound) << "case " << n;
		Hn.block<2, 3>(0, kPos).setZero();
		worst.add(m.H, Hn);
	}
	// Two rows are one block of three in the table.
	const char *rows[] = {"r+p"};
	worst.print("Roll/pitch H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "roll/pitch d/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, WaterVelocity)
{
	// The speed log's model: velocity of the lever arm, the heading that
	// turns the axes, the current that is subtracted.
	std::mt19937 rng(23);
	WorstPerBlock<2> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<2> m = waterVelocityModel(c.x, c.gyro, c.l_i_sa, c.R_i_b, c.c_ne);
		Eigen::Matrix<double, 2, kStates> Hn = numericH<2>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &c_ne) {
				return waterVelocityModel(x, c.gyro, c.l_i_sa, c.R_i_b, c_ne).h;
			});
		// Position: the local level turns with it (as for the heading:
		// the velocity's resolution in NED moves by 1 / R per metre, 1e-6
		// of 10 m/s); left out by the filter, bounded here.
		const double num_pos = Hn.block<2, 3>(0, kPos).norm();
		EXPECT_LT(num_pos, 60.0 * (std::fabs(std::tan(deg2rad(c.lat_deg))) + 1.0) / 6.3e6) << "case " << n;
		Hn.block<2, 3>(0, kPos) = m.H.block<2, 3>(0, kPos);
		worst.add(m.H, Hn);
	}
	const char *rows[] = {"stw"};
	worst.print("Water velocity H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "d(water velocity)/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, RateOfTurn)
{
	// ROT: the Euler heading rate from the gyros, less the bias estimate and
	// the local level frame's own rate.
	std::mt19937 rng(29);
	WorstPerBlock<1> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const MeasurementModel<1> m = rateOfTurnModel(c.x, c.gyro, c.R_i_b);
		Eigen::Matrix<double, 1, kStates> Hn = numericH<1>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) {
				return rateOfTurnModel(x, c.gyro, c.R_i_b).h;
			});
		// Velocity and position move the transport and Earth rate, 1 / R
		// per m/s and 7e-5 / R per metre: left out by the filter, bounded.
		const double num_vel = Hn.block<1, 3>(0, kVel).norm(), num_pos = Hn.block<1, 3>(0, kPos).norm();
		const double bound = 2.0 * (std::fabs(std::tan(deg2rad(c.lat_deg))) + 1.0) / 6.3e6;
		EXPECT_LT(num_vel, bound) << "case " << n;
		EXPECT_LT(num_pos, bound) << "case " << n;
		Hn.block<1, 3>(0, kVel) = m.H.block<1, 3>(0, kVel);
		Hn.block<1, 3>(0, kPos) = m.H.block<1, 3>(0, kPos);
		worst.add(m.H, Hn);
	}
	const char *rows[] = {"rot"};
	worst.print("Rate of turn H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "d(rate of turn)/d(" << kBlockNames[bc] << ")";
}

TEST(Jacobians, CorrectionUndoesTheError)
{
	// The error convention all of the above assume is the one the filter
	// feeds back: applyCorrection(x (+) d, d) is x again, to second order.
	std::mt19937 rng(19);
	double worst_att = 0, worst_rest = 0;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const StateVector d = StateVector::Random() * 1e-3;
		NavState x = c.x;
		Eigen::Vector3d n_e = c.n_e;
		Eigen::Vector2d c_ne = c.c_ne;
		perturb(x, n_e, c_ne, d);
		applyCorrection(x, n_e, c_ne, d);
		const StateVector r = errorOf(x, n_e, c_ne, c.x, c.n_e, c.c_ne);
		worst_att = std::max(worst_att, r.segment<3>(kAtt).norm());
		worst_rest = std::max(worst_rest, r.tail<kStates - 3>().cwiseAbs().maxCoeff());
	}
	std::printf("correction residual: attitude %.1e rad, others %.1e\n", worst_att, worst_rest);
	// Attitude: (I - [d x]) Exp(d) = I + O(|d|^2), |d| < 1.8e-3; a wrong
	// sign leaves 2 |d|. The rest is exact but for ECEF rounding.
	EXPECT_LT(worst_att, 1e-5);
	EXPECT_LT(worst_rest, 1e-8);
}

TEST(Jacobians, CameraMark)
{
	// A charted mark's ray in the camera: attitude (about the IMU, with the
	// camera's lever arm), position and the camera's mounting.
	std::mt19937 rng(41);
	auto u = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
	WorstPerBlock<2> worst;
	for (int n = 0; n < kCases; n++) {
		const Case c = randomCase(rng);
		const Eigen::Matrix3d R_i_s = c.R_i_b * rotationShipFromBody().transpose();
		const Eigen::Vector3d l_i_ic = c.l_i_sa;
		const Eigen::Matrix3d R_e_c = c.x.R_e_i * R_i_s * c.x.R_s_c;
		const Eigen::Vector3d p_cam = c.x.p_e_ei_m + c.x.R_e_i * l_i_ic;
		const double range = u(100, 3000);
		const Eigen::Vector3d mark = p_cam + R_e_c * Eigen::Vector3d(u(-0.6, 0.6), u(-0.4, 0.4), 1).normalized() * range;
		Eigen::Vector3d p_c;
		const MeasurementModel<2> m = cameraMarkModel(c.x, R_i_s, l_i_ic, mark, &p_c);
		ASSERT_GT(p_c.z(), 0) << "case " << n;
		EXPECT_NEAR((Eigen::Vector2d(p_c.x() / p_c.z(), p_c.y() / p_c.z()) - m.h).norm(), 0, 1e-12);
		// A ray is far from linear in metres at 100 m: small steps.
		StateVector h = steps();
		h.segment<3>(kAtt).setConstant(1e-5);
		h.segment<3>(kPos).setConstant(1e-2);
		h.segment<3>(kMnt).setConstant(1e-5);
		const Eigen::Matrix<double, 2, kStates> Hn = numericH<2>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) {
				Eigen::Vector3d q;
				return cameraMarkModel(x, R_i_s, l_i_ic, mark, &q).h;
			}, false, h);
		// Scale by the range: a metre of position is 1 / range of ray.
		worst.add(m.H * range, Hn * range);
		EXPECT_GT((m.H.block<2, 3>(0, kMnt).norm()), 0.5) << "the mounting turns the ray";
	}
	const char *rows[] = {"ray"};
	worst.print("Camera mark H (x range)", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], 1e-5) << "d(ray)/d(" << kBlockNames[bc] << ")";
	// A mark behind the camera has no model.
	const Case c = randomCase(rng);
	const Eigen::Matrix3d R_i_s = c.R_i_b * rotationShipFromBody().transpose();
	const Eigen::Vector3d behind = c.x.p_e_ei_m - c.x.R_e_i * R_i_s * c.x.R_s_c * Eigen::Vector3d(0, 0, 500);
	Eigen::Vector3d p_c;
	const MeasurementModel<2> m = cameraMarkModel(c.x, R_i_s, Eigen::Vector3d::Zero(), behind, &p_c);
	EXPECT_LT(p_c.z(), 0);
	EXPECT_EQ(m.H.norm(), 0.0);
}

TEST(Jacobians, Horizon)
{
	// The local down in camera axes as the horizon detector's roll and
	// pitch: attitude and mounting; the level's turn with position (1 / R
	// per metre) left out as for the motion sensor.
	std::mt19937 rng(43);
	WorstPerBlock<2> worst;
	int n_used = 0;
	for (int n = 0; n < 4 * kCases && n_used < kCases; n++) {
		Case c = randomCase(rng);
		const Eigen::Matrix3d R_i_s = c.R_i_b * rotationShipFromBody().transpose();
		// A camera near level (the horizon in view): the forward-looking
		// mount turned by up to 20 degrees.
		c.x.R_s_c = expRotation(Eigen::Vector3d::Random() * deg2rad(20.0)) * rotationCameraFromShipForwardLooking().transpose();
		const Eigen::Matrix3d R_e_s = c.x.R_e_i * R_i_s;
		const Geodetic g = ecefToGeodetic(c.x.p_e_ei_m);
		const Eigen::Vector3d d = (R_e_s * c.x.R_s_c).transpose() * rotationEcefFromNed(g.lat_deg, g.lon_deg).col(2);
		if (d.y() < 0.5)
			continue; // a random ship attitude rolled the camera over
		n_used++;
		const MeasurementModel<2> m = horizonModel(c.x, R_i_s);
		EXPECT_NEAR(m.h(1), std::asin(d.z()), 1e-12);
		Eigen::Matrix<double, 2, kStates> Hn = numericH<2>(
			c, [&](const NavState &x, const Eigen::Vector3d &, const Eigen::Vector2d &) { return horizonModel(x, R_i_s).h; },
			true);
		EXPECT_EQ((m.H.block<2, 3>(0, kPos).norm()), 0.0);
		EXPECT_LT((Hn.block<2, 3>(0, kPos).norm()), 2.0 / 6.3e6) << "case " << n;
		Hn.block<2, 3>(0, kPos).setZero();
		worst.add(m.H, Hn);
	}
	EXPECT_EQ(n_used, kCases);
	const char *rows[] = {"r+p"}; // one block of rows: roll and pitch
	worst.print("Horizon H", rows);
	for (int bc = 0; bc < kBlocks; bc++)
		EXPECT_LT(worst.e[0][bc], kTolH) << "roll/pitch d/d(" << kBlockNames[bc] << ")";
}
