// SPDX-License-Identifier: MIT
// The AIS transponder's VDM output: class A reports (types 1 and 5), class B
// (18 and 24 A/B), SAR aircraft (9, every 10 s), aids to navigation (21) and
// safety broadcasts (14, when the scenario says), at the reporting intervals of
// ITU-R M.1371-5 table 1 (class A by speed and turning; class B "CS" 30 s;
// AtoN 3 min; static data 6 min).
#include <bb/sim/ais_encode.h>
#include <bb/sim/talkers.h>

#include <bb/core/frames.h>

#include <cmath>

namespace bb::sim {

namespace {

constexpr double kKnot_m_s = 1852.0 / 3600.0;

std::string join(const std::vector<std::string> &v)
{
	std::string s;
	for (const std::string &x : v)
		s += x;
	return s;
}

AisDimensions dimensions(double length_m, double beam_m)
{
	// Reference point (the GNSS antenna) a third from the bow, on the centreline.
	AisDimensions d;
	d.to_bow_m = std::round(length_m / 3);
	d.to_stern_m = std::round(length_m - d.to_bow_m);
	d.to_port_m = d.to_starboard_m = std::round(beam_m / 2);
	return d;
}

} // namespace

int aisAidType(IalaCategory c)
{
	switch (c) {
	case IalaCategory::kPort: return 24;            // port hand mark (floating)
	case IalaCategory::kStarboard: return 25;       // starboard hand mark
	case IalaCategory::kNorth: return 20;
	case IalaCategory::kEast: return 21;
	case IalaCategory::kSouth: return 22;
	case IalaCategory::kWest: return 23;
	case IalaCategory::kIsolatedDanger: return 28;
	case IalaCategory::kSafeWater: return 29;
	case IalaCategory::kSpecial: return 30;
	}
	return 0;
}

AisTalker::AisTalker(const Scenario &, uint64_t seed, int64_t start_utc_ns)
	: start_utc_ns_(start_utc_ns), rng_(seed, 0x414953 /* "AIS" */)
{
}

double AisTalker::positionInterval_s(AisClass c, double sog_m_s, double rot_rad_s)
{
	if (c == AisClass::kB)
		return sog_m_s > 2 * kKnot_m_s ? 30.0 : 180.0;
	const double kn = sog_m_s / kKnot_m_s;
	const bool turning = std::abs(rot_rad_s) > deg2rad(0.1);
	if (kn < 0.2)
		return 180.0; // at anchor, not moving
	if (kn <= 14)
		return turning ? 10.0 / 3.0 : 10.0;
	if (kn <= 23)
		return turning ? 2.0 : 6.0;
	return 2.0;
}

char AisTalker::nextChannel()
{
	channel_b_ = !channel_b_;
	return channel_b_ ? 'B' : 'A';
}

int AisTalker::nextSeq()
{
	seq_ = (seq_ + 1) % 10;
	return seq_;
}

std::string AisTalker::targetPosition(const Target &t, double t_s, const Geodetic &pos, double sog_m_s,
				      double cog_rad, double heading_rad, double rot_rad_s)
{
	const int second = (int)(((start_utc_ns_ + (int64_t)(t_s * 1e9)) / 1000000000LL) % 60);
	std::vector<std::string> out;
	AisLink link;
	link.channel = nextChannel();
	// The fields class A and class B position reports share.
	auto fill = [&](auto &m) {
		m.mmsi = (uint32_t)t.mmsi;
		m.sog_m_s = sog_m_s;
		m.high_accuracy = true;
		m.lat_deg = pos.lat_deg;
		m.lon_deg = pos.lon_deg;
		m.cog_deg = rad2deg(wrapTwoPi(cog_rad));
		m.heading_deg = std::fmod(std::round(rad2deg(wrapTwoPi(heading_rad))), 360.0);
		m.utc_second = second;
	};
	if (t.ais_class == AisClass::kA) {
		AisPositionA m;
		fill(m);
		m.nav_status = 0; // under way using engine
		m.rot_deg_min = rad2deg(rot_rad_s) * 60.0;
		encodeAisPositionA(m, link, out);
	} else {
		AisPositionB m;
		fill(m);
		encodeAisPositionB(m, link, out);
	}
	return join(out);
}

std::string AisTalker::sarAircraft(const Target &t, double t_s, const Geodetic &pos, double sog_m_s, double cog_rad)
{
	std::vector<std::string> out;
	AisLink link;
	link.channel = nextChannel();
	AisSarAircraft m;
	m.mmsi = (uint32_t)t.mmsi;
	m.altitude_m = t.altitude_m;
	m.sog_m_s = sog_m_s;
	m.high_accuracy = true;
	m.lat_deg = pos.lat_deg;
	m.lon_deg = pos.lon_deg;
	m.cog_deg = rad2deg(wrapTwoPi(cog_rad));
	m.utc_second = (int)(((start_utc_ns_ + (int64_t)(t_s * 1e9)) / 1000000000LL) % 60);
	m.dte_ready = true;
	encodeAisSarAircraft(m, link, out);
	return join(out);
}

std::string AisTalker::targetStatic(const Target &t)
{
	std::vector<std::string> out;
	AisLink link;
	link.channel = nextChannel();
	if (t.ais_class == AisClass::kA) {
		AisStaticVoyage m;
		m.mmsi = (uint32_t)t.mmsi;
		m.callsign = t.callsign;
		m.name = t.name;
		m.ship_type = t.ship_type;
		m.dim = dimensions(t.length_m, t.beam_m);
		m.epfd = 1;
		m.draught_m = std::min(25.0, t.length_m / 18);
		m.destination = "PARANAGUA";
		m.dte_ready = true;
		link.seq_id = nextSeq();
		encodeAisStaticVoyage(m, link, out);
	} else {
		AisStaticB m;
		m.mmsi = (uint32_t)t.mmsi;
		m.name = t.name;
		m.ship_type = t.ship_type;
		m.vendor_id = "BBX";
		m.callsign = t.callsign;
		m.dim = dimensions(t.length_m, t.beam_m);
		m.epfd = 1;
		// Both parts on one channel, one after the other (gpsd pairs them so).
		encodeAisStaticBPartA(m, link, out);
		encodeAisStaticBPartB(m, link, out);
	}
	return join(out);
}

std::string AisTalker::aid(const AidSpec &a, const Geodetic &pos, double t_s)
{
	std::vector<std::string> out;
	AisLink link;
	link.channel = nextChannel();
	AisAidToNav m;
	m.mmsi = (uint32_t)a.mmsi;
	m.aid_type = a.aid_type ? a.aid_type : aisAidType(a.category);
	m.name = a.name;
	m.high_accuracy = true;
	m.lat_deg = pos.lat_deg;
	m.lon_deg = pos.lon_deg;
	m.dim.to_bow_m = m.dim.to_stern_m = m.dim.to_port_m = m.dim.to_starboard_m = std::round(a.diameter_m / 2);
	m.epfd = 7; // surveyed
	m.utc_second = (int)(((start_utc_ns_ + (int64_t)(t_s * 1e9)) / 1000000000LL) % 60);
	m.virtual_aid = a.virtual_aid;
	m.off_position = a.off_position;
	if (a.name.size() > 20) // a name extension: two sentences
		link.seq_id = nextSeq();
	encodeAisAidToNav(m, link, out);
	return join(out);
}

std::string AisTalker::safetyBroadcast(const Target &t, const std::string &text)
{
	std::vector<std::string> out;
	AisLink link;
	link.channel = nextChannel();
	AisSafetyBroadcast m;
	m.mmsi = (uint32_t)t.mmsi;
	m.text = text;
	// More bits than one sentence carries: fragments with a sequence id.
	if (40 + 6 * text.size() > 6 * (size_t)kAisMaxPayloadChars)
		link.seq_id = nextSeq();
	encodeAisSafetyBroadcast(m, link, out);
	return join(out);
}

} // namespace bb::sim
