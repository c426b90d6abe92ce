// SPDX-License-Identifier: MIT
// The simulated NMEA talkers: a GNSS receiver, a heading sensor, a speed
// log, a motion sensor, an AIS transponder and a radar (ARPA). Each turns
// the truth at its own epochs into the sentences the real device would send (service/sim/encode), with its error model and the
// faults a scenario asks for. They decide what to say; UartLine delivers it.
#pragma once

#include <bb/core/geodesy.h>
#include <bb/sim/rng.h>
#include <bb/sim/scenario.h>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace bb::sim {

// What a talker reported at an epoch (for the ground truth channel).
struct GnssReport {
	bool valid = false;
	Geodetic reported;             // antenna position as reported
	Eigen::Vector3d error_n_m;     // reported minus true antenna position, NED
};

class GnssTalker
{
public:
	GnssTalker(const GnssSpec &spec, uint64_t seed, int64_t start_utc_ns);

	// Epoch k is at k / rate_hz seconds (receivers align fixes to UTC).
	double epochTime_s(uint64_t k) const { return (double)k / spec_.rate_hz; }

	// The sentences of the fix at t_s for the true antenna position and
	// velocity (NED); *rep says what was reported.
	std::string sentences(double t_s, const Geodetic &antenna, const Eigen::Vector3d &v_n_m_s, GnssReport *rep);

private:
	GnssSpec spec_;
	Rng rng_;
	int64_t start_utc_ns_;
	Eigen::Vector3d err_n_m_ = Eigen::Vector3d::Zero();
	double last_t_s_ = -1;
};

class HeadingTalker
{
public:
	HeadingTalker(const HeadingSpec &spec, uint64_t seed);
	double epochTime_s(uint64_t k) const { return (double)k / spec_.rate_hz; }
	// *reported_true_deg: the true heading the sentence amounts to;
	// rot_rad_s: the heading's true rate, for ROT.
	std::string sentences(double t_s, double heading_true_rad, double rot_rad_s, double *reported_true_deg);

private:
	HeadingSpec spec_;
	Rng rng_;
	double last_deg_ = -1;
	double last_rot_deg_min_ = NAN;
};

// A speed log: VHW with the speed through water along the heading, its
// white error and calibration (scale) error.
class SpeedLogTalker
{
public:
	SpeedLogTalker(const SpeedLogSpec &spec, uint64_t seed);
	double epochTime_s(uint64_t k) const { return (double)k / spec_.rate_hz; }
	// *reported_kn: the speed the sentence says.
	std::string sentences(double stw_m_s, double heading_true_rad, double *reported_kn);

private:
	SpeedLogSpec spec_;
	Rng rng_;
};

// The ship's motion sensor: PASHR, XDR or PHTRO with roll, pitch (and
// heave, heading) carrying white errors and a slow bias per axis.
class MruTalker
{
public:
	MruTalker(const MruSpec &spec, uint64_t seed, int64_t start_utc_ns);
	double epochTime_s(uint64_t k) const { return (double)k / spec_.rate_hz; }
	// The sentence for the truth at t_s (roll, pitch, heading in radians,
	// heave in metres up).
	std::string sentences(double t_s, double roll_rad, double pitch_rad, double heading_rad, double heave_m);

private:
	MruSpec spec_;
	Rng rng_;
	int64_t start_utc_ns_;
	double bias_deg_[2] = {0, 0};
	double last_t_s_ = -1;
};

// What the radar reported of a target (range and bearing as sent).
struct RadarReport {
	double range_m = 0, bearing_deg = 0;
};

// A radar's ARPA: TTM (and TLL if asked) of one tracked target per call.
class RadarTalker
{
public:
	RadarTalker(const RadarSpec &spec, uint64_t seed, int64_t start_utc_ns);
	// Turn k is at k * interval_s.
	double turnTime_s(uint64_t k) const { return (double)k * spec_.interval_s; }
	// Target `number` seen at t_s from own ship's reference point; the
	// velocities are over ground, north-east.
	std::string sentences(int number, double t_s, const Geodetic &own, const Eigen::Vector2d &own_v_ne_m_s,
			      const Geodetic &target, const Eigen::Vector2d &target_v_ne_m_s, RadarReport *rep);

private:
	RadarSpec spec_;
	Rng rng_;
	int64_t start_utc_ns_;
};

// An ECDIS: own ship's planned route as WPL + RTE, and the leg it steers
// (RMB) with the cross-track error of the true position.
class EcdisTalker
{
public:
	EcdisTalker(const EcdisSpec &spec, std::vector<Geodetic> waypoints);
	// Every WPL, then the RTE group (as many ids a sentence as fit).
	std::string routeSentences() const;
	// The RMB for own ship at @own moving at @v_ne_m_s (over ground); the
	// leg advances when own ship passes the perpendicular at its end.
	std::string rmb(const Geodetic &own, const Eigen::Vector2d &v_ne_m_s);
	static std::string waypointId(size_t i) { return "WP" + std::to_string(i + 1); }

private:
	EcdisSpec spec_;
	std::vector<Geodetic> wps_;
	size_t leg_ = 0;
};

// AIS: position and static reports of the targets, type 21 of the aids.
class AisTalker
{
public:
	AisTalker(const Scenario &s, uint64_t seed, int64_t start_utc_ns);

	// Next report time of a station after t_s (classes A and B at their
	// IMO intervals for their speed; aids every 3 min; statics every 6 min).
	static double positionInterval_s(AisClass c, double sog_m_s, double rot_rad_s);

	std::string targetPosition(const Target &t, double t_s, const Geodetic &pos, double sog_m_s, double cog_rad,
				   double heading_rad, double rot_rad_s);
	std::string targetStatic(const Target &t);
	// Type 9 of a SAR aircraft (every 10 s, M.1371-5 table 1).
	std::string sarAircraft(const Target &t, double t_s, const Geodetic &pos, double sog_m_s, double cog_rad);
	std::string aid(const AidSpec &a, const Geodetic &pos, double t_s);
	// Type 14, a safety related broadcast of TEXT from target T.
	std::string safetyBroadcast(const Target &t, const std::string &text);

private:
	char nextChannel();
	int nextSeq();
	int64_t start_utc_ns_;
	Rng rng_;
	int seq_ = 0;
	bool channel_b_ = false;
};

// The AIS aid type code (M.1371 table 75) of an IALA category on a floating aid.
int aisAidType(IalaCategory c);

} // namespace bb::sim
