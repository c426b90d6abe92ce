// SPDX-License-Identifier: MIT
#include <bb/sim/nmea_encode.h>
#include <bb/sim/talkers.h>

#include <bb/core/frames.h>

#include <cmath>

namespace bb::sim {

MruTalker::MruTalker(const MruSpec &spec, uint64_t seed, int64_t start_utc_ns)
	: spec_(spec), rng_(seed, 0x4d525520 /* "MRU " */), start_utc_ns_(start_utc_ns)
{
	// The slow error starts anywhere in its stationary spread.
	for (double &b : bias_deg_)
		b = spec_.bias_sigma_deg * rng_.normal();
}

std::string MruTalker::sentences(double t_s, double roll_rad, double pitch_rad, double heading_rad, double heave_m)
{
	// First-order Gauss-Markov bias, exact discretisation over the step.
	if (last_t_s_ >= 0 && t_s > last_t_s_) {
		const double a = std::exp(-(t_s - last_t_s_) / spec_.bias_tau_s);
		for (double &b : bias_deg_)
			b = a * b + spec_.bias_sigma_deg * std::sqrt(1.0 - a * a) * rng_.normal();
	}
	last_t_s_ = t_s;
	const double roll = rad2deg(roll_rad) + bias_deg_[0] + spec_.sigma_deg * rng_.normal();
	const double pitch = rad2deg(pitch_rad) + bias_deg_[1] + spec_.sigma_deg * rng_.normal();
	std::string out;
	switch (spec_.sentence) {
	case MruSentence::kPashr: {
		PashrFields f;
		f.t_utc_ns = start_utc_ns_ + (int64_t)std::llround(t_s * 1e9);
		f.roll_deg = roll;
		f.pitch_deg = pitch;
		f.heave_m = heave_m + spec_.heave_sigma_m * rng_.normal();
		if (spec_.heading)
			f.heading_true_deg =
				rad2deg(wrapTwoPi(heading_rad + deg2rad(spec_.heading_sigma_deg) * rng_.normal()));
		if (spec_.send_sigmas) {
			f.sigma_roll_deg = f.sigma_pitch_deg = std::hypot(spec_.sigma_deg, spec_.bias_sigma_deg);
			if (spec_.heading)
				f.sigma_heading_deg = spec_.heading_sigma_deg;
		}
		f.aiding = 1;
		f.imu_status = 1;
		encodePashr(f, out);
		break;
	}
	case MruSentence::kXdr:
		encodeXdrAttitude(pitch, roll, spec_.talker, out);
		break;
	case MruSentence::kPhtro:
		encodePhtro(pitch, roll, out);
		break;
	}
	return out;
}

} // namespace bb::sim
