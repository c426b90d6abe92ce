// SPDX-License-Identifier: MIT
#include <bb/sim/nmea_encode.h>

#include "utc_split.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace bb::sim {

namespace {

constexpr double kKnot_m_s = 1852.0 / 3600.0;

bool validTalker(std::string_view t)
{
	return t.size() == 2 && t[0] >= 'A' && t[0] <= 'Z' && t[1] >= 'A' && t[1] <= 'Z';
}

// NaN is "not available"; infinities and magnitudes that would overflow the
// integer rounding are caller errors.
bool badValue(double v) { return std::isinf(v) || std::fabs(v) > 1e9; }

long long pow10i(int n)
{
	long long p = 1;
	while (n-- > 0)
		p *= 10;
	return p;
}

// An angle rounded to `decimals` and then wrapped into [0, period): rounding
// first so that 359.96 with one decimal becomes 0.0, never 360.0.
double wrapRounded(double deg, int decimals, int period)
{
	if (std::isnan(deg))
		return deg;
	const long long scale = pow10i(decimals), m = period * scale;
	long long u = std::llround(deg * static_cast<double>(scale)) % m;
	if (u < 0)
		u += m;
	return static_cast<double>(u) / static_cast<double>(scale);
}

// ddmm.mmmmm,N or dddmm.mmmmm,E (two fields), or two null fields for NaN.
// Rounded in integer units of the last minute digit, so 59.999996' carries
// into the degrees.
void appendLatLon(NmeaBuilder &b, double deg, int deg_digits, int decimals, char pos, char neg)
{
	if (std::isnan(deg)) {
		b.empty().empty();
		return;
	}
	const long long scale = pow10i(decimals);
	const long long u = std::llround(std::fabs(deg) * 60.0 * static_cast<double>(scale));
	const long long whole = u / (60 * scale), rem = u % (60 * scale);
	char buf[80];
	std::snprintf(buf, sizeof(buf), "%0*lld%02lld.%0*lld", deg_digits, whole, rem / scale,
		      decimals, rem % scale);
	b.text(buf).letter(deg < 0 && u != 0 ? neg : pos);
}

// hhmmss.ss, or a null field.
void appendTime(NmeaBuilder &b, const UtcParts &t, int decimals)
{
	if (!t.valid) {
		b.empty();
		return;
	}
	char buf[24];
	int n = std::snprintf(buf, sizeof(buf), "%02d%02d%02d", t.hour, t.minute, t.second);
	if (decimals > 0)
		std::snprintf(buf + n, sizeof(buf) - n, ".%0*lld", decimals, t.fraction);
	b.text(buf);
}

// A value and its sign letter (HDG deviation/variation, RMC variation).
void appendSigned(NmeaBuilder &b, double v, int decimals, char pos, char neg)
{
	if (std::isnan(v))
		b.empty().empty();
	else
		b.fixed(std::fabs(v), decimals).letter(v < 0 && std::fabs(v) * pow10i(decimals) >= 0.5 ? neg : pos);
}

bool validStyle(const NmeaStyle &s)
{
	return s.time_decimals >= 0 && s.time_decimals <= 3 && s.minute_decimals >= 4 &&
	       s.minute_decimals <= 7 && s.heading_decimals >= 0 && s.heading_decimals <= 3;
}

// A mode or status letter: one of `set`, or 0 for a null field.
bool letterOk(char c, std::string_view set) { return c == 0 || set.find(c) != std::string_view::npos; }

size_t maxLen(const NmeaStyle &s) { return s.limit_82 ? kNmeaMaxSentence : SIZE_MAX; }

bool validLatLon(double lat, double lon)
{
	return !(std::fabs(lat) > 90.0) && !(std::fabs(lon) > 180.0) && !badValue(lat) && !badValue(lon);
}

std::string address(std::string_view talker, const char *formatter)
{
	return std::string(talker) + formatter;
}

// Heading-only sentences: HDT "x.x,T", HDM "x.x,M", THS "x.x,a".
int headingSentence(const char *formatter, double deg, char letter, std::string_view talker,
		    std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style))
		return -EINVAL;
	if (badValue(deg))
		return -ERANGE;
	return NmeaBuilder('$', address(talker, formatter))
		.fixed(wrapRounded(deg, style.heading_decimals, 360), style.heading_decimals)
		.letter(letter)
		.finish(out, maxLen(style));
}

} // namespace

uint8_t nmeaChecksum(std::string_view body)
{
	uint8_t c = 0;
	for (char ch : body)
		c ^= static_cast<uint8_t>(ch);
	return c;
}

NmeaBuilder::NmeaBuilder(char start, std::string_view address) : s_(1, start)
{
	s_.append(address);
}

NmeaBuilder &NmeaBuilder::empty()
{
	s_ += ',';
	return *this;
}

NmeaBuilder &NmeaBuilder::text(std::string_view s)
{
	s_ += ',';
	s_.append(s);
	return *this;
}

NmeaBuilder &NmeaBuilder::letter(char c)
{
	s_ += ',';
	if (c)
		s_ += c;
	return *this;
}

NmeaBuilder &NmeaBuilder::fixed(double v, int decimals)
{
	if (std::isnan(v))
		return empty();
	char buf[48];
	std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
	const char *p = buf;
	// "-0.00" is legal C but reads as a sign flip to some parsers.
	if (*p == '-' && std::string_view(p + 1).find_first_not_of("0.") == std::string_view::npos)
		++p;
	return text(p);
}

NmeaBuilder &NmeaBuilder::integer(std::optional<int> v, int width)
{
	if (!v)
		return empty();
	char buf[24];
	std::snprintf(buf, sizeof(buf), "%0*d", width, *v);
	return text(buf);
}

int NmeaBuilder::finish(std::string &out, size_t max_len) const
{
	const size_t len = s_.size() + 5; // "*hh\r\n"
	if (len > max_len)
		return -ERANGE;
	char tail[8];
	std::snprintf(tail, sizeof(tail), "*%02X\r\n", nmeaChecksum(std::string_view(s_).substr(1)));
	out.append(s_).append(tail);
	return static_cast<int>(len);
}

// $GPGGA,213950.00,5250.53669,N,00542.34920,E,1,09,1.03,-6.0,M,45.8,M,,*7B
//   time, lat, N/S, lon, E/W, quality, satellites, HDOP, altitude MSL, M,
//   geoid separation, M, age of differential (s), station id.
int encodeGga(const GgaFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style) || f.fix_quality < 0 || f.fix_quality > 8 ||
	    (f.satellites && (*f.satellites < 0 || *f.satellites > 99)) ||
	    (f.dgps_station && (*f.dgps_station < 0 || *f.dgps_station > 1023)))
		return -EINVAL;
	if (!validLatLon(f.lat_deg, f.lon_deg) || badValue(f.hdop) || badValue(f.alt_msl_m) ||
	    badValue(f.geoid_sep_m) || badValue(f.dgps_age_s))
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "GGA"));
	appendTime(b, splitUtc(f.t_utc_ns, style.time_decimals), style.time_decimals);
	appendLatLon(b, f.lat_deg, 2, style.minute_decimals, 'N', 'S');
	appendLatLon(b, f.lon_deg, 3, style.minute_decimals, 'E', 'W');
	b.integer(f.fix_quality).integer(f.satellites, 2);
	b.fixed(f.hdop, 2);
	b.fixed(f.alt_msl_m, 1).letter(std::isnan(f.alt_msl_m) ? 0 : 'M');
	b.fixed(f.geoid_sep_m, 1).letter(std::isnan(f.geoid_sep_m) ? 0 : 'M');
	b.fixed(f.dgps_age_s, 1);
	b.integer(f.dgps_station, 4);
	return b.finish(out, maxLen(style));
}

// $GPRMC,213950.00,A,5250.53669,N,00542.34920,E,0.020,,070420,,,A*7D
//   time, status, lat, N/S, lon, E/W, SOG (kn), COG (true), date ddmmyy,
//   magnetic variation, E/W, mode [, navigational status (v4.10)].
int encodeRmc(const RmcFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style) || !letterOk(f.mode, "ADEFMNPRS") ||
	    !letterOk(f.nav_status, "SCUV"))
		return -EINVAL;
	if (!validLatLon(f.lat_deg, f.lon_deg) || f.sog_m_s < 0 || badValue(f.sog_m_s) ||
	    badValue(f.cog_true_deg) || badValue(f.mag_var_deg) || std::fabs(f.mag_var_deg) > 180.0)
		return -ERANGE;
	const UtcParts t = splitUtc(f.t_utc_ns, style.time_decimals);
	NmeaBuilder b('$', address(talker, "RMC"));
	appendTime(b, t, style.time_decimals);
	b.letter(f.valid ? 'A' : 'V');
	appendLatLon(b, f.lat_deg, 2, style.minute_decimals, 'N', 'S');
	appendLatLon(b, f.lon_deg, 3, style.minute_decimals, 'E', 'W');
	b.fixed(f.sog_m_s / kKnot_m_s, 3).fixed(wrapRounded(f.cog_true_deg, 2, 360), 2);
	if (t.valid) {
		char date[16];
		std::snprintf(date, sizeof(date), "%02d%02d%02d", t.day, t.month, t.year % 100);
		b.text(date);
	} else {
		b.empty();
	}
	appendSigned(b, f.mag_var_deg, 1, 'E', 'W');
	b.letter(f.mode);
	if (f.nav_status)
		b.letter(f.nav_status);
	return b.finish(out, maxLen(style));
}

// $GPVTG,,T,,M,0.020,N,0.038,K,A*2A
//   COG true, T, COG magnetic, M, SOG knots, N, SOG km/h, K, mode.
int encodeVtg(const VtgFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style) || !letterOk(f.mode, "ADEMNS"))
		return -EINVAL;
	if (f.sog_m_s < 0 || badValue(f.sog_m_s) || badValue(f.cog_true_deg) || badValue(f.cog_mag_deg))
		return -ERANGE;
	const bool any = !std::isnan(f.cog_true_deg) || !std::isnan(f.cog_mag_deg) || !std::isnan(f.sog_m_s);
	NmeaBuilder b('$', address(talker, "VTG"));
	b.fixed(wrapRounded(f.cog_true_deg, 2, 360), 2).letter(any ? 'T' : 0);
	b.fixed(wrapRounded(f.cog_mag_deg, 2, 360), 2).letter(any ? 'M' : 0);
	b.fixed(f.sog_m_s / kKnot_m_s, 3).letter(any ? 'N' : 0);
	b.fixed(f.sog_m_s * 3.6, 3).letter(any ? 'K' : 0);
	b.letter(f.mode);
	return b.finish(out, maxLen(style));
}

// $GPGST,213950.12,0.006,0.023,0.020,93.6,0.023,0.020,0.031*60
//   time, RMS, semi-major, semi-minor, orientation, lat sigma, lon sigma,
//   alt sigma.
int encodeGst(const GstFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style))
		return -EINVAL;
	for (double v : {f.rms_m, f.semi_major_m, f.semi_minor_m, f.lat_sigma_m, f.lon_sigma_m, f.alt_sigma_m})
		if (v < 0 || badValue(v))
			return -ERANGE;
	if (badValue(f.orientation_deg))
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "GST"));
	appendTime(b, splitUtc(f.t_utc_ns, style.time_decimals), style.time_decimals);
	b.fixed(f.rms_m, 3).fixed(f.semi_major_m, 3).fixed(f.semi_minor_m, 3);
	b.fixed(wrapRounded(f.orientation_deg, 1, 180), 1);
	b.fixed(f.lat_sigma_m, 3).fixed(f.lon_sigma_m, 3).fixed(f.alt_sigma_m, 3);
	return b.finish(out, maxLen(style));
}

// $GNZDA,003832.000,29,03,2022,00,00*48
//   time, day, month, year, local zone hours, local zone minutes.
int encodeZda(const ZdaFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style))
		return -EINVAL;
	if (f.zone_offset_min && std::abs(*f.zone_offset_min) >= 14 * 60)
		return -ERANGE;
	const UtcParts t = splitUtc(f.t_utc_ns, style.time_decimals);
	NmeaBuilder b('$', address(talker, "ZDA"));
	appendTime(b, t, style.time_decimals);
	if (t.valid)
		b.integer(t.day, 2).integer(t.month, 2).integer(t.year, 4);
	else
		b.empty().empty().empty();
	if (f.zone_offset_min) {
		const int z = *f.zone_offset_min, h = std::abs(z) / 60, m = std::abs(z) % 60;
		char hours[16];
		std::snprintf(hours, sizeof(hours), "%s%02d", z < 0 ? "-" : "", h);
		b.text(hours).integer(m, 2);
	} else {
		b.empty().empty();
	}
	return b.finish(out, maxLen(style));
}

int encodeHdt(double heading_true_deg, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	return headingSentence("HDT", heading_true_deg, 'T', talker, out, style);
}

int encodeHdm(double heading_mag_deg, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	return headingSentence("HDM", heading_mag_deg, 'M', talker, out, style);
}

int encodeThs(double heading_true_deg, char mode, std::string_view talker, std::string &out,
	      const NmeaStyle &style)
{
	if (mode == 0 || !letterOk(mode, "AEMSV"))
		return -EINVAL;
	return headingSentence("THS", heading_true_deg, mode, talker, out, style);
}

// $HCHDG,98.3,0.0,E,12.6,W*57
//   magnetic sensor heading, deviation, E/W, variation, E/W.
int encodeHdg(const HdgFields &f, std::string_view talker, std::string &out, const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style))
		return -EINVAL;
	if (badValue(f.sensor_heading_deg) || badValue(f.deviation_deg) || badValue(f.variation_deg) ||
	    std::fabs(f.deviation_deg) > 180.0 || std::fabs(f.variation_deg) > 180.0)
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "HDG"));
	b.fixed(wrapRounded(f.sensor_heading_deg, style.heading_decimals, 360), style.heading_decimals);
	appendSigned(b, f.deviation_deg, 1, 'E', 'W');
	appendSigned(b, f.variation_deg, 1, 'E', 'W');
	return b.finish(out, maxLen(style));
}

// $HEROT,-12.3,A*36   rate of turn (deg/min, negative = to port), status.
int encodeRot(double rate_deg_min, bool valid, std::string_view talker, std::string &out)
{
	if (!validTalker(talker))
		return -EINVAL;
	if (badValue(rate_deg_min))
		return -ERANGE;
	return NmeaBuilder('$', address(talker, "ROT")).fixed(rate_deg_min, 1).letter(valid ? 'A' : 'V').finish(out);
}

int encodePashr(const PashrFields &f, std::string &out)
{
	if (badValue(f.heading_true_deg) || std::isnan(f.roll_deg) || std::isnan(f.pitch_deg) || badValue(f.roll_deg) ||
	    badValue(f.pitch_deg) || badValue(f.heave_m))
		return -ERANGE;
	const UtcParts t = splitUtc(f.t_utc_ns, 3);
	NmeaBuilder b('$', "PASHR");
	appendTime(b, t, 3);
	if (std::isnan(f.heading_true_deg))
		b.empty();
	else
		b.fixed(wrapRounded(f.heading_true_deg, 2, 360), 2);
	b.letter('T').fixed(f.roll_deg, 2).fixed(f.pitch_deg, 2).fixed(f.heave_m, 2);
	b.fixed(f.sigma_roll_deg, 3).fixed(f.sigma_pitch_deg, 3).fixed(f.sigma_heading_deg, 3);
	b.integer(f.aiding).integer(f.imu_status);
	return b.finish(out);
}

int encodeXdrAttitude(double pitch_deg, double roll_deg, std::string_view talker, std::string &out)
{
	if (!validTalker(talker))
		return -EINVAL;
	if (badValue(pitch_deg) || badValue(roll_deg))
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "XDR"));
	b.letter('A').fixed(pitch_deg, 3).letter('D').text("PTCH");
	b.letter('A').fixed(roll_deg, 3).letter('D').text("ROLL");
	return b.finish(out);
}

int encodePhtro(double pitch_deg, double roll_deg, std::string &out)
{
	if (std::isnan(pitch_deg) || std::isnan(roll_deg) || badValue(pitch_deg) || badValue(roll_deg))
		return -ERANGE;
	NmeaBuilder b('$', "PHTRO");
	b.fixed(std::fabs(pitch_deg), 2).letter(pitch_deg >= 0 ? 'M' : 'P');
	b.fixed(std::fabs(roll_deg), 2).letter(roll_deg >= 0 ? 'T' : 'B');
	return b.finish(out);
}

// $VWVHW,231.4,T,,M,10.05,N,18.61,K*6E
int encodeVhw(double heading_true_deg, double speed_kn, std::string_view talker, std::string &out,
	      const NmeaStyle &style)
{
	if (!validTalker(talker) || !validStyle(style))
		return -EINVAL;
	if (std::isnan(speed_kn) || badValue(speed_kn) || speed_kn < 0 || badValue(heading_true_deg))
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "VHW"));
	if (std::isnan(heading_true_deg))
		b.empty();
	else
		b.fixed(wrapRounded(heading_true_deg, style.heading_decimals, 360), style.heading_decimals);
	b.letter('T').empty().letter('M');
	b.fixed(speed_kn, 2).letter('N').fixed(speed_kn * 1.852, 2).letter('K');
	return b.finish(out, maxLen(style));
}

namespace {

constexpr double kNm_m = 1852.0;

// A target name NMEA can carry: no field or sentence delimiters.
bool validTargetName(std::string_view n)
{
	if (n.size() > 24)
		return false;
	for (char c : n)
		if (c < 32 || c > 126 || c == ',' || c == '*' || c == '$' || c == '!' || c == '\\')
			return false;
	return true;
}

bool validTargetCodes(int number, char status, std::string_view name)
{
	return number >= 0 && number <= 999 && (status == 'L' || status == 'Q' || status == 'T') &&
	       validTargetName(name);
}

} // namespace

int encodeTtm(const TtmFields &f, std::string_view talker, std::string &out)
{
	if (!validTalker(talker) || !validTargetCodes(f.number, f.status, f.name) ||
	    (f.acquisition != 0 && f.acquisition != 'A' && f.acquisition != 'M' && f.acquisition != 'R'))
		return -EINVAL;
	for (double v : {f.distance_m, f.bearing_deg, f.speed_m_s, f.course_deg, f.cpa_m, f.tcpa_s})
		if (badValue(v))
			return -ERANGE;
	if (std::isnan(f.distance_m) || std::isnan(f.bearing_deg) || f.distance_m < 0 || f.speed_m_s < 0 ||
	    f.cpa_m < 0)
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "TTM"));
	b.integer(f.number, 2).fixed(f.distance_m / kNm_m, 2);
	b.fixed(wrapRounded(f.bearing_deg, 1, 360), 1).letter(f.bearing_true ? 'T' : 'R');
	b.fixed(f.speed_m_s / kKnot_m_s, 1).fixed(wrapRounded(f.course_deg, 1, 360), 1);
	b.letter(f.course_true ? 'T' : 'R');
	b.fixed(f.cpa_m / kNm_m, 2).fixed(f.tcpa_s / 60.0, 1).letter('N');
	b.text(f.name).letter(f.status).letter(f.reference ? 'R' : 0);
	appendTime(b, splitUtc(f.t_utc_ns, 2), 2);
	b.letter(f.acquisition);
	return b.finish(out);
}

int encodeTll(const TllFields &f, std::string_view talker, std::string &out)
{
	if (!validTalker(talker) || !validTargetCodes(f.number, f.status, f.name))
		return -EINVAL;
	if (std::isnan(f.lat_deg) || std::isnan(f.lon_deg) || badValue(f.lat_deg) || badValue(f.lon_deg) ||
	    std::fabs(f.lat_deg) > 90 || std::fabs(f.lon_deg) > 180)
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "TLL"));
	b.integer(f.number, 2);
	appendLatLon(b, f.lat_deg, 2, 4, 'N', 'S');
	appendLatLon(b, f.lon_deg, 3, 4, 'E', 'W');
	b.text(f.name);
	appendTime(b, splitUtc(f.t_utc_ns, 2), 2);
	b.letter(f.status).letter(f.reference ? 'R' : 0);
	return b.finish(out);
}

} // namespace bb::sim

namespace bb::sim {

int encodeWpl(double lat_deg, double lon_deg, std::string_view id, std::string_view talker, std::string &out)
{
	if (!validTalker(talker) || id.empty() || !validTargetName(id))
		return -EINVAL;
	if (std::isnan(lat_deg) || std::isnan(lon_deg) || badValue(lat_deg) || badValue(lon_deg) ||
	    std::fabs(lat_deg) > 90 || std::fabs(lon_deg) > 180)
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "WPL"));
	appendLatLon(b, lat_deg, 2, 4, 'N', 'S');
	appendLatLon(b, lon_deg, 3, 4, 'E', 'W');
	b.text(id);
	return b.finish(out);
}

int encodeRte(int total, int number, bool working, std::string_view route_id,
	      const std::vector<std::string> &ids, std::string_view talker, std::string &out)
{
	if (!validTalker(talker) || total < 1 || total > 99 || number < 1 || number > total ||
	    !validTargetName(route_id) || ids.empty())
		return -EINVAL;
	NmeaBuilder b('$', address(talker, "RTE"));
	b.integer(total, 1).integer(number, 1).letter(working ? 'w' : 'c').text(route_id);
	for (const std::string &id : ids) {
		if (id.empty() || !validTargetName(id))
			return -EINVAL;
		b.text(id);
	}
	const int ret = b.finish(out);
	return ret == -ERANGE ? -E2BIG : ret; // longer than a sentence may be
}

int encodeRmb(const RmbFields &f, std::string_view talker, std::string &out)
{
	if (!validTalker(talker) || !validTargetName(f.origin_id) || !validTargetName(f.dest_id))
		return -EINVAL;
	for (double v : {f.xte_m, f.range_m, f.bearing_deg, f.closing_m_s, f.dest_lat_deg, f.dest_lon_deg})
		if (badValue(v))
			return -ERANGE;
	if (std::isnan(f.dest_lat_deg) || std::isnan(f.dest_lon_deg) || std::fabs(f.dest_lat_deg) > 90 ||
	    std::fabs(f.dest_lon_deg) > 180 || f.range_m < 0)
		return -ERANGE;
	NmeaBuilder b('$', address(talker, "RMB"));
	b.letter('A').fixed(std::fabs(f.xte_m) / kNm_m, 3); // 1.9 m: 2 decimals would be 18.5 m steps
	b.letter(std::isnan(f.xte_m) ? 0 : f.xte_m > 0 ? 'L' : 'R');
	b.text(f.origin_id).text(f.dest_id);
	appendLatLon(b, f.dest_lat_deg, 2, 4, 'N', 'S');
	appendLatLon(b, f.dest_lon_deg, 3, 4, 'E', 'W');
	b.fixed(f.range_m / kNm_m, 2).fixed(wrapRounded(f.bearing_deg, 1, 360), 1);
	b.fixed(f.closing_m_s / kKnot_m_s, 1).letter(f.arrived ? 'A' : 'V').letter('A');
	return b.finish(out);
}

} // namespace bb::sim
