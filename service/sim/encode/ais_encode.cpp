// SPDX-License-Identifier: MIT
// Field tables: ITU-R M.1371-5 annex 8 (messages 1-5, 9, 18, 19, 21, 24);
// bit offsets are noted per field as [first bit, width].
#include <bb/sim/ais_encode.h>

#include "utc_split.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>

namespace bb::sim {

namespace {

constexpr double kKnot_m_s = 1852.0 / 3600.0;

bool inRange(long long v, long long lo, long long hi) { return v >= lo && v <= hi; }

// Codes shared by several messages. Each returns false for a value the
// field cannot represent (-ERANGE); NaN gives the "not available" code.
struct Kinematics {
	int64_t lat = 91 * 600000, lon = 181 * 600000; // 1/10000 min
	uint32_t sog = 1023, cog = 3600, heading = 511;
};

bool kinematics(double lat_deg, double lon_deg, double sog_m_s, double cog_deg, double heading_deg,
		Kinematics &k)
{
	for (double v : {lat_deg, lon_deg, sog_m_s, cog_deg, heading_deg})
		if (std::isinf(v) || std::fabs(v) > 1e9) // would overflow llround
			return false;
	if (std::fabs(lat_deg) > 90.0 || std::fabs(lon_deg) > 180.0 || sog_m_s < 0)
		return false;
	if (!std::isnan(lat_deg))
		k.lat = std::llround(lat_deg * 600000.0);
	if (!std::isnan(lon_deg))
		k.lon = std::llround(lon_deg * 600000.0);
	// 1022 means "102.2 kn or more".
	if (!std::isnan(sog_m_s))
		k.sog = static_cast<uint32_t>(std::min(1022LL, std::llround(sog_m_s / kKnot_m_s * 10.0)));
	// Round first, then wrap: 359.96 deg is 0.0, not the n/a code 3600.
	auto wrap = [](double v, long long m) { return static_cast<uint32_t>(((std::llround(v) % m) + m) % m); };
	if (!std::isnan(cog_deg))
		k.cog = wrap(cog_deg * 10.0, 3600);
	if (!std::isnan(heading_deg))
		k.heading = wrap(heading_deg, 360);
	return true;
}

// M.1371-5 table 45: ROT_AIS = 4.733 sqrt(ROT deg/min), 0..126 each way
// (126 = 708 deg/min or more); +-127 turning faster than 5 deg per 30 s
// without a turn indicator; -128 no information.
int rotCode(double rot_deg_min, bool from_indicator)
{
	if (std::isnan(rot_deg_min))
		return -128;
	const int sign = rot_deg_min < 0 ? -1 : 1;
	if (!from_indicator)
		return std::fabs(rot_deg_min) > 10.0 ? sign * 127 : -128;
	const long long v = std::llround(4.733 * std::sqrt(std::fabs(rot_deg_min)));
	return sign * static_cast<int>(std::min(126LL, v));
}

bool dimensionsOk(const AisDimensions &d)
{
	for (double v : {d.to_bow_m, d.to_stern_m, d.to_port_m, d.to_starboard_m})
		if (v < 0 || v > 1e9) // also catches +inf
			return false;
	return true;
}

// 30 bits [bow 9, stern 9, port 6, starboard 6]; 511/63 = that much or more.
void putDimensions(AisBits &b, const AisDimensions &d)
{
	auto code = [](double m, long long max) {
		return std::isnan(m) ? 0 : static_cast<uint64_t>(std::min(max, std::llround(m)));
	};
	b.put(code(d.to_bow_m, 511), 9);
	b.put(code(d.to_stern_m, 511), 9);
	b.put(code(d.to_port_m, 63), 6);
	b.put(code(d.to_starboard_m, 63), 6);
}

// [0,6] type, [6,2] repeat, [8,30] MMSI.
void putHeader(AisBits &b, int type, int repeat, uint32_t mmsi)
{
	b.put(type, 6);
	b.put(repeat, 2);
	b.put(mmsi, 30);
}

bool headerOk(int repeat, uint32_t mmsi) { return inRange(repeat, 0, 3) && mmsi <= 999999999u; }

// Text fields longer than the field lose their tail; names also lose
// trailing blanks so that a message 21 extension carries no padding.
std::string trimRight(std::string_view s)
{
	const size_t end = s.find_last_not_of(" @");
	return std::string(end == std::string_view::npos ? std::string_view() : s.substr(0, end + 1));
}

} // namespace

void AisBits::put(uint64_t v, int nbits)
{
	for (int i = nbits - 1; i >= 0; --i)
		bits_.push_back(static_cast<uint8_t>((v >> i) & 1u));
}

void AisBits::putSigned(int64_t v, int nbits)
{
	put(static_cast<uint64_t>(v), nbits);
}

void AisBits::putText(std::string_view s, int nchars)
{
	for (int i = 0; i < nchars; ++i)
		put(static_cast<size_t>(i) < s.size() ? aisSixbitFromChar(s[i]) : 0, 6);
}

uint8_t aisSixbitFromChar(char c)
{
	if (c >= 'a' && c <= 'z')
		c = static_cast<char>(c - 'a' + 'A');
	if (c >= 64 && c <= 95)
		return static_cast<uint8_t>(c - 64);
	if (c >= 32 && c <= 63)
		return static_cast<uint8_t>(c);
	return 63; // '?'
}

std::string aisNormalizeText(std::string_view s, size_t nchars)
{
	std::string r;
	for (size_t i = 0; i < s.size() && i < nchars; ++i) {
		const uint8_t v = aisSixbitFromChar(s[i]);
		if (v == 0)
			break; // '@' ends the text for a receiver (gpsd stops there too)
		r += static_cast<char>(v < 32 ? v + 64 : v);
	}
	return trimRight(r);
}

std::string aisArmor(const AisBits &bits, int *fill_bits)
{
	const std::vector<uint8_t> &b = bits.bits();
	std::string s;
	for (size_t i = 0; i < b.size(); i += 6) {
		unsigned v = 0;
		for (size_t j = i; j < i + 6; ++j)
			v = (v << 1) | (j < b.size() ? b[j] : 0u);
		s += static_cast<char>(v < 40 ? v + 48 : v + 56);
	}
	if (fill_bits)
		*fill_bits = static_cast<int>(s.size() * 6 - b.size());
	return s;
}

// !AIVDM,2,1,3,B,<payload>,0*hh: fragment count, number, sequential message
// id (empty for a single fragment), channel, payload, fill bits.
int aisSentences(const AisBits &bits, const AisLink &link, std::vector<std::string> &out)
{
	const std::string_view t = link.talker;
	if (t.size() != 2 || !std::isupper(static_cast<unsigned char>(t[0])) ||
	    !std::isupper(static_cast<unsigned char>(t[1])) ||
	    std::string_view("AB12").find(link.channel) == std::string_view::npos || link.channel == 0 ||
	    !inRange(link.seq_id, 0, 9) || bits.size() == 0)
		return -EINVAL;
	int fill = 0;
	const std::string payload = aisArmor(bits, &fill);
	const int count = static_cast<int>((payload.size() + kAisMaxPayloadChars - 1) / kAisMaxPayloadChars);
	if (count > 9)
		return -EINVAL;
	const std::string address = std::string(t) + (link.own_ship ? "VDO" : "VDM");
	const std::string seq = count > 1 ? std::string(1, static_cast<char>('0' + link.seq_id)) : std::string();
	std::vector<std::string> frags;
	for (int n = 1; n <= count; ++n) {
		std::string s;
		const int ret = NmeaBuilder('!', address)
					.integer(count)
					.integer(n)
					.text(seq)
					.letter(link.channel)
					.text(std::string_view(payload).substr((n - 1) * kAisMaxPayloadChars, kAisMaxPayloadChars))
					.integer(n == count ? fill : 0)
					.finish(s);
		if (ret < 0)
			return ret;
		frags.push_back(std::move(s));
	}
	out.insert(out.end(), frags.begin(), frags.end());
	return count;
}

int encodeAisPositionA(const AisPositionA &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.type, 1, 3) || !inRange(m.nav_status, 0, 15) ||
	    !inRange(m.utc_second, 0, 63) || !inRange(m.maneuver, 0, 3) || m.radio >= (1u << 19))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, m.sog_m_s, m.cog_deg, m.heading_deg, k) || std::isinf(m.rot_deg_min))
		return -ERANGE;
	AisBits b;
	putHeader(b, m.type, m.repeat, m.mmsi);
	b.put(m.nav_status, 4);                                   // [38,4]
	b.putSigned(rotCode(m.rot_deg_min, m.rot_from_indicator), 8); // [42,8]
	b.put(k.sog, 10);                                         // [50,10]
	b.put(m.high_accuracy, 1);                                // [60,1]
	b.putSigned(k.lon, 28);                                   // [61,28]
	b.putSigned(k.lat, 27);                                   // [89,27]
	b.put(k.cog, 12);                                         // [116,12]
	b.put(k.heading, 9);                                      // [128,9]
	b.put(m.utc_second, 6);                                   // [137,6]
	b.put(m.maneuver, 2);                                     // [143,2]
	b.put(0, 3);                                              // [145,3] spare
	b.put(m.raim, 1);                                         // [148,1]
	b.put(m.radio, 19);                                       // [149,19]
	return aisSentences(b, link, out);
}

int encodeAisBaseStation(const AisBaseStation &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.epfd, 0, 15) || m.radio >= (1u << 19))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, kNa, kNa, kNa, k))
		return -ERANGE;
	const UtcParts t = splitUtc(m.t_utc_ns, 0);
	if (t.valid && !inRange(t.year, 1, 9999))
		return -ERANGE;
	AisBits b;
	putHeader(b, 4, m.repeat, m.mmsi);
	// [38,14] year, [52,4] month, [56,5] day, [61,5] hour, [66,6] minute,
	// [72,6] second; n/a: 0, 0, 0, 24, 60, 60.
	b.put(t.valid ? t.year : 0, 14);
	b.put(t.valid ? t.month : 0, 4);
	b.put(t.valid ? t.day : 0, 5);
	b.put(t.valid ? t.hour : 24, 5);
	b.put(t.valid ? t.minute : 60, 6);
	b.put(t.valid ? t.second : 60, 6);
	b.put(m.high_accuracy, 1); // [78,1]
	b.putSigned(k.lon, 28);    // [79,28]
	b.putSigned(k.lat, 27);    // [107,27]
	b.put(m.epfd, 4);          // [134,4]
	b.put(0, 10);              // [138,10] spare
	b.put(m.raim, 1);          // [148,1]
	b.put(m.radio, 19);        // [149,19]
	return aisSentences(b, link, out);
}

int encodeAisStaticVoyage(const AisStaticVoyage &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.ais_version, 0, 3) || m.imo >= (1u << 30) ||
	    !inRange(m.ship_type, 0, 255) || !inRange(m.epfd, 0, 15))
		return -EINVAL;
	if (!dimensionsOk(m.dim) || m.draught_m < 0 || m.draught_m > 1e9)
		return -ERANGE;
	const UtcParts eta = splitUtc(m.eta_utc_ns, -1);
	AisBits b;
	putHeader(b, 5, m.repeat, m.mmsi);
	b.put(m.ais_version, 2);          // [38,2]
	b.put(m.imo, 30);                 // [40,30]
	b.putText(m.callsign, 7);         // [70,42]
	b.putText(m.name, 20);            // [112,120]
	b.put(m.ship_type, 8);            // [232,8]
	putDimensions(b, m.dim);          // [240,30]
	b.put(m.epfd, 4);                 // [270,4]
	b.put(eta.valid ? eta.month : 0, 4);  // [274,4]
	b.put(eta.valid ? eta.day : 0, 5);    // [278,5]
	b.put(eta.valid ? eta.hour : 24, 5);  // [283,5]
	b.put(eta.valid ? eta.minute : 60, 6); // [288,6]
	b.put(std::isnan(m.draught_m) ? 0 : std::min(255LL, std::llround(m.draught_m * 10.0)), 8); // [294,8]
	b.putText(m.destination, 20);     // [302,120]
	b.put(!m.dte_ready, 1);           // [422,1]
	b.put(0, 1);                      // [423,1] spare
	return aisSentences(b, link, out);
}

int encodeAisPositionB(const AisPositionB &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.utc_second, 0, 63) || m.radio >= (1u << 20))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, m.sog_m_s, m.cog_deg, m.heading_deg, k))
		return -ERANGE;
	AisBits b;
	putHeader(b, 18, m.repeat, m.mmsi);
	b.put(0, 8);               // [38,8] reserved for regional use
	b.put(k.sog, 10);          // [46,10]
	b.put(m.high_accuracy, 1); // [56,1]
	b.putSigned(k.lon, 28);    // [57,28]
	b.putSigned(k.lat, 27);    // [85,27]
	b.put(k.cog, 12);          // [112,12]
	b.put(k.heading, 9);       // [124,9]
	b.put(m.utc_second, 6);    // [133,6]
	b.put(0, 2);               // [139,2] regional
	b.put(m.cs_unit, 1);       // [141,1] .. [147,1] flags
	b.put(m.display, 1);
	b.put(m.dsc, 1);
	b.put(m.band, 1);
	b.put(m.msg22, 1);
	b.put(m.assigned, 1);
	b.put(m.raim, 1);
	b.put(m.radio, 20);        // [148,20] selector flag + state
	return aisSentences(b, link, out);
}

int encodeAisExtendedB(const AisExtendedB &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.utc_second, 0, 63) || !inRange(m.ship_type, 0, 255) ||
	    !inRange(m.epfd, 0, 15))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, m.sog_m_s, m.cog_deg, m.heading_deg, k) || !dimensionsOk(m.dim))
		return -ERANGE;
	AisBits b;
	putHeader(b, 19, m.repeat, m.mmsi);
	b.put(0, 8);               // [38,8] reserved
	b.put(k.sog, 10);          // [46,10]
	b.put(m.high_accuracy, 1); // [56,1]
	b.putSigned(k.lon, 28);    // [57,28]
	b.putSigned(k.lat, 27);    // [85,27]
	b.put(k.cog, 12);          // [112,12]
	b.put(k.heading, 9);       // [124,9]
	b.put(m.utc_second, 6);    // [133,6]
	b.put(0, 4);               // [139,4] regional
	b.putText(m.name, 20);     // [143,120]
	b.put(m.ship_type, 8);     // [263,8]
	putDimensions(b, m.dim);   // [271,30]
	b.put(m.epfd, 4);          // [301,4]
	b.put(m.raim, 1);          // [305,1]
	b.put(!m.dte_ready, 1);    // [306,1]
	b.put(m.assigned, 1);      // [307,1]
	b.put(0, 4);               // [308,4] spare
	return aisSentences(b, link, out);
}

int encodeAisStaticBPartA(const AisStaticB &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi))
		return -EINVAL;
	AisBits b;
	putHeader(b, 24, m.repeat, m.mmsi);
	b.put(0, 2);           // [38,2] part number A
	b.putText(m.name, 20); // [40,120]
	return aisSentences(b, link, out);
}

int encodeAisStaticBPartB(const AisStaticB &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.ship_type, 0, 255) || !inRange(m.unit_model, 0, 15) ||
	    m.serial >= (1u << 20) || m.mothership_mmsi > 999999999u || !inRange(m.epfd, 0, 15))
		return -EINVAL;
	if (!dimensionsOk(m.dim))
		return -ERANGE;
	AisBits b;
	putHeader(b, 24, m.repeat, m.mmsi);
	b.put(1, 2);                // [38,2] part number B
	b.put(m.ship_type, 8);      // [40,8]
	b.putText(m.vendor_id, 3);  // [48,18] manufacturer
	b.put(m.unit_model, 4);     // [66,4]
	b.put(m.serial, 20);        // [70,20]
	b.putText(m.callsign, 7);   // [90,42]
	if (m.mothership_mmsi)
		b.put(m.mothership_mmsi, 30); // [132,30] instead of the dimensions
	else
		putDimensions(b, m.dim);
	b.put(m.epfd, 4);           // [162,4]
	b.put(0, 2);                // [166,2] spare
	return aisSentences(b, link, out);
}

int encodeAisSarAircraft(const AisSarAircraft &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.utc_second, 0, 63) || !inRange(m.regional, 0, 127) ||
	    m.radio >= (1u << 20))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, kNa, m.cog_deg, kNa, k) || std::isinf(m.sog_m_s) ||
	    std::fabs(m.sog_m_s) > 1e9 || m.sog_m_s < 0 || std::isinf(m.altitude_m) ||
	    std::fabs(m.altitude_m) > 1e9 || m.altitude_m < 0)
		return -ERANGE;
	// Whole knots and metres, not the 0.1 kn of the ship reports.
	const uint64_t sog = std::isnan(m.sog_m_s) ? 1023 : std::min(1022LL, std::llround(m.sog_m_s / kKnot_m_s));
	const uint64_t alt = std::isnan(m.altitude_m) ? 4095 : std::min(4094LL, std::llround(m.altitude_m));
	AisBits b;
	putHeader(b, 9, m.repeat, m.mmsi);
	b.put(alt, 12);                   // [38,12]
	b.put(sog, 10);                   // [50,10]
	b.put(m.high_accuracy, 1);        // [60,1]
	b.putSigned(k.lon, 28);           // [61,28]
	b.putSigned(k.lat, 27);           // [89,27]
	b.put(k.cog, 12);                 // [116,12]
	b.put(m.utc_second, 6);           // [128,6]
	b.put(m.altitude_barometric, 1);  // [134,1] altitude sensor
	b.put(m.regional, 7);             // [135,7]
	b.put(!m.dte_ready, 1);           // [142,1]
	b.put(0, 3);                      // [143,3] spare
	b.put(m.assigned, 1);             // [146,1]
	b.put(m.raim, 1);                 // [147,1]
	b.put(m.radio, 20);               // [148,20]
	return aisSentences(b, link, out);
}

int encodeAisAidToNav(const AisAidToNav &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi) || !inRange(m.aid_type, 0, 31) || !inRange(m.epfd, 0, 15) ||
	    !inRange(m.utc_second, 0, 63) || !inRange(m.regional, 0, 255))
		return -EINVAL;
	Kinematics k;
	if (!kinematics(m.lat_deg, m.lon_deg, kNa, kNa, kNa, k) || !dimensionsOk(m.dim))
		return -ERANGE;
	const std::string name = trimRight(m.name);
	AisBits b;
	putHeader(b, 21, m.repeat, m.mmsi);
	b.put(m.aid_type, 5);      // [38,5]
	b.putText(name, 20);       // [43,120]
	b.put(m.high_accuracy, 1); // [163,1]
	b.putSigned(k.lon, 28);    // [164,28]
	b.putSigned(k.lat, 27);    // [192,27]
	putDimensions(b, m.dim);   // [219,30]
	b.put(m.epfd, 4);          // [249,4]
	b.put(m.utc_second, 6);    // [253,6]
	b.put(m.off_position, 1);  // [259,1]
	b.put(m.regional, 8);      // [260,8]
	b.put(m.raim, 1);          // [268,1]
	b.put(m.virtual_aid, 1);   // [269,1]
	b.put(m.assigned, 1);      // [270,1]
	b.put(0, 1);               // [271,1] spare
	if (name.size() > 20) {
		// [272, 6n] name extension (n <= 14), then spare to a byte boundary.
		const size_t n = std::min<size_t>(name.size() - 20, 14);
		b.putText(std::string_view(name).substr(20, n), static_cast<int>(n));
		b.put(0, static_cast<int>((8 - b.size() % 8) % 8));
	}
	return aisSentences(b, link, out);
}

int encodeAisSafetyBroadcast(const AisSafetyBroadcast &m, const AisLink &link, std::vector<std::string> &out)
{
	if (!headerOk(m.repeat, m.mmsi))
		return -EINVAL;
	if (m.text.empty() || m.text.size() > 161)
		return -ERANGE;
	AisBits b;
	putHeader(b, 14, m.repeat, m.mmsi);
	b.put(0, 2);                                          // [38,2] spare
	b.putText(m.text, static_cast<int>(m.text.size())); // [40,6n]
	return aisSentences(b, link, out);
}

} // namespace bb::sim
