// SPDX-License-Identifier: MIT
// The GNSS receiver: GGA, RMC (+VTG, GST, ZDA) per epoch. Position errors are
// first-order Gauss-Markov per axis (the slowly wandering error of a real
// receiver, not white noise), velocity errors white. In an outage the
// receiver keeps talking with empty fields and a void status, as real ones
// do; a jump offsets the reported position, a spoofer's drift walks the
// position and velocity away together.
#include <bb/sim/nmea_encode.h>
#include <bb/sim/talkers.h>

#include <bb/core/frames.h>

#include <cmath>

namespace bb::sim {

namespace {

bool inside(const std::vector<TimeWindow> &w, double t)
{
	for (const TimeWindow &x : w)
		if (t >= x.start_s && t < x.start_s + x.duration_s)
			return true;
	return false;
}

} // namespace

GnssTalker::GnssTalker(const GnssSpec &spec, uint64_t seed, int64_t start_utc_ns)
	: spec_(spec), rng_(seed, 0x474e5353 /* "GNSS" */), start_utc_ns_(start_utc_ns)
{
	// Start the error process in its stationary distribution.
	err_n_m_ = Eigen::Vector3d(spec.horizontal_sigma_m * rng_.normal(), spec.horizontal_sigma_m * rng_.normal(),
				   spec.vertical_sigma_m * rng_.normal());
}

std::string GnssTalker::sentences(double t_s, const Geodetic &antenna, const Eigen::Vector3d &v_n_m_s,
				  GnssReport *rep)
{
	// Propagate the Gauss-Markov error to this epoch.
	if (last_t_s_ >= 0) {
		const double dt = t_s - last_t_s_;
		const double phi = spec_.correlation_time_s > 0 ? std::exp(-dt / spec_.correlation_time_s) : 0.0;
		const double q = std::sqrt(1 - phi * phi);
		err_n_m_.x() = phi * err_n_m_.x() + q * spec_.horizontal_sigma_m * rng_.normal();
		err_n_m_.y() = phi * err_n_m_.y() + q * spec_.horizontal_sigma_m * rng_.normal();
		err_n_m_.z() = phi * err_n_m_.z() + q * spec_.vertical_sigma_m * rng_.normal();
	}
	last_t_s_ = t_s;
	const Eigen::Vector3d v_err(spec_.velocity_sigma_m_s * rng_.normal(), spec_.velocity_sigma_m_s * rng_.normal(),
				    spec_.velocity_sigma_m_s * rng_.normal());

	Eigen::Vector3d err = err_n_m_, v_drift = Eigen::Vector3d::Zero();
	for (const GnssJump &j : spec_.jumps)
		if (t_s >= j.start_s && t_s < j.start_s + j.duration_s)
			err += Eigen::Vector3d(j.north_m, j.east_m, 0);
	for (const GnssDrift &d : spec_.drifts)
		if (t_s >= d.start_s && t_s < d.start_s + d.duration_s) {
			// Speed ramps up linearly over ramp_s, then holds: the offset
			// is its integral.
			const double u = t_s - d.start_s, r = std::max(d.ramp_s, 1e-9);
			const double f = u < r ? u / r : 1.0;
			const double s = u < r ? 0.5 * u * u / r : u - 0.5 * r;
			const Eigen::Vector3d rate(d.north_m_s, d.east_m_s, 0);
			err += s * rate;
			v_drift += f * rate;
		}
	const bool valid = !inside(spec_.outages, t_s);
	const double RN = meridianRadius_m(antenna.lat_deg), RE = transverseRadius_m(antenna.lat_deg);
	Geodetic g = antenna;
	g.lat_deg += rad2deg(err.x() / RN);
	g.lon_deg += rad2deg(err.y() / (RE * std::cos(deg2rad(antenna.lat_deg))));
	g.h_m -= err.z();
	rep->valid = valid;
	rep->reported = g;
	rep->error_n_m = err;

	const int64_t utc = start_utc_ns_ + (int64_t)std::llround(t_s * 1e9);
	const Eigen::Vector3d v = v_n_m_s + v_err + v_drift;
	const double sog = std::hypot(v.x(), v.y());
	const double cog = rad2deg(wrapTwoPi(std::atan2(v.y(), v.x())));
	const std::string talker = spec_.talker;
	std::string out;

	GgaFields gga;
	gga.t_utc_ns = utc;
	RmcFields rmc;
	rmc.t_utc_ns = utc;
	VtgFields vtg;
	if (valid) {
		gga.lat_deg = rmc.lat_deg = g.lat_deg;
		gga.lon_deg = rmc.lon_deg = g.lon_deg;
		gga.fix_quality = 1;
		gga.satellites = 14;
		gga.hdop = 0.8;
		// The simulated sea is the ellipsoid: mean sea level and the geoid
		// coincide with it (documented in docs/SIMULATOR.md).
		gga.alt_msl_m = g.h_m;
		gga.geoid_sep_m = 0.0;
		rmc.valid = true;
		rmc.sog_m_s = vtg.sog_m_s = sog;
		// A receiver reports no course when it hardly moves.
		if (sog > 0.1)
			rmc.cog_true_deg = vtg.cog_true_deg = cog;
		rmc.mode = vtg.mode = 'A';
	} else {
		gga.satellites = 0;
		rmc.mode = vtg.mode = 'N';
	}
	encodeGga(gga, talker, out);
	encodeRmc(rmc, talker, out);
	if (spec_.vtg)
		encodeVtg(vtg, talker, out);
	if (spec_.gst && valid) {
		GstFields gst;
		gst.t_utc_ns = utc;
		gst.rms_m = spec_.horizontal_sigma_m;
		gst.semi_major_m = gst.semi_minor_m = spec_.horizontal_sigma_m;
		gst.orientation_deg = 0;
		gst.lat_sigma_m = gst.lon_sigma_m = spec_.horizontal_sigma_m;
		gst.alt_sigma_m = spec_.vertical_sigma_m;
		encodeGst(gst, talker, out);
	}
	if (spec_.zda && (utc % 1000000000LL) == 0) {
		ZdaFields zda;
		zda.t_utc_ns = utc;
		encodeZda(zda, talker, out);
	}
	return out;
}

HeadingTalker::HeadingTalker(const HeadingSpec &spec, uint64_t seed)
	: spec_(spec), rng_(seed, 0x48445447 /* "HDTG" */)
{
}

std::string HeadingTalker::sentences(double t_s, double heading_true_rad, double rot_rad_s, double *reported_true_deg)
{
	double deg = rad2deg(wrapTwoPi(heading_true_rad)) + spec_.sigma_deg * rng_.normal();
	const bool frozen = inAnyWindow(spec_.freezes, t_s);
	if (frozen && last_deg_ >= 0)
		deg = last_deg_;
	deg = std::fmod(deg + 360.0, 360.0);
	last_deg_ = deg;
	*reported_true_deg = deg;
	std::string out;
	switch (spec_.sentence) {
	case HeadingSentence::kThs:
		encodeThs(deg, 'A', spec_.talker, out);
		break;
	case HeadingSentence::kHdt:
		encodeHdt(deg, spec_.talker, out);
		break;
	case HeadingSentence::kHdg: {
		// true = sensor + deviation + variation (all east positive).
		HdgFields f;
		f.sensor_heading_deg = std::fmod(deg - spec_.deviation_deg - spec_.variation_deg + 720.0, 360.0);
		f.deviation_deg = spec_.deviation_deg;
		f.variation_deg = spec_.variation_deg;
		encodeHdg(f, spec_.talker, out);
		break;
	}
	}
	if (spec_.rot) {
		// Its own noise draw after the heading's: a scenario without ROT
		// keeps its heading noise sequence. A frozen sensor repeats it.
		double deg_min = (rad2deg(rot_rad_s) + spec_.rot_sigma_deg_s * rng_.normal()) * 60.0;
		if (frozen && !std::isnan(last_rot_deg_min_))
			deg_min = last_rot_deg_min_;
		last_rot_deg_min_ = deg_min;
		encodeRot(deg_min, true, spec_.talker, out);
	}
	return out;
}

} // namespace bb::sim
