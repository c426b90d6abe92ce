// SPDX-License-Identifier: MIT
// NMEA 0183 (v4.10 field layout) sentence encoders for the simulator: values
// in, the exact bytes a GNSS receiver, gyro or magnetic compass would send
// out. Pure functions: no I/O, no clocks, no global state; thread-safe.
//
// Conventions (docs/SIM-SENTENCES.md has the per-field table):
// - "Not available": a double field set to kNa (NaN), an integer field left
//   as std::nullopt, a time set to kNoUtc. Each is written as an empty field,
//   and so is its unit or hemisphere letter (GGA "M", lat "N"/"S").
// - Inputs are SI and degrees: lat/lon in degrees (north/east positive),
//   speeds in m/s (converted to knots and km/h here), angles in degrees, UTC
//   as int64 ns since 1970-01-01 (leap seconds not counted, as time_t).
// - Every encoder APPENDS one sentence ("$...*hh\r\n") to `out` and returns
//   its length in bytes, or a negative errno; on error `out` is unchanged.
//   Errors: -EINVAL talker not two upper-case letters, a code (fix
//   quality, mode letter) outside its set, or a style value out of range;
//   -ERANGE a value that the field cannot represent: |lat| > 90,
//   |lon| > 180, a negative speed or sigma, |variation| > 180, an infinity
//   or |value| > 1e9, or a sentence longer than 82 bytes (unless
//   style.limit_82 is false).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

namespace bb::sim {

inline constexpr double kNa = std::numeric_limits<double>::quiet_NaN();
inline constexpr int64_t kNoUtc = std::numeric_limits<int64_t>::min();

// NMEA 0183 caps a sentence at 82 characters including "$" and "\r\n".
inline constexpr size_t kNmeaMaxSentence = 82;

// Precision of the fields whose resolution differs between devices. The
// defaults are those of a u-blox M8 receiver and a 0.1 deg gyro compass.
struct NmeaStyle {
	int time_decimals = 2;    // hhmmss.ss: 0..3
	int minute_decimals = 5;  // ddmm.mmmmm: 4..7 (5 resolves 1.9 cm)
	int heading_decimals = 1; // HDT/THS/HDG/HDM heading: 0..3
	// Refuse (-ERANGE) a sentence longer than 82 bytes. Some high-precision
	// receivers send longer ones (a Skytraq GGA with 7 minute decimals is
	// 93 bytes); false writes them as such a receiver would.
	bool limit_82 = true;
};

// XOR of every byte of `body` (the text between "$"/"!" and "*").
uint8_t nmeaChecksum(std::string_view body);

// Appends comma-separated fields and frames the sentence. Used by every
// encoder here and by the AIS armouring; exposed for sentences not covered.
class NmeaBuilder
{
public:
	// start is '$' (parametric) or '!' (encapsulated, AIS); address is the
	// talker plus formatter, e.g. "GPGGA".
	NmeaBuilder(char start, std::string_view address);

	NmeaBuilder &empty();                  // ",": a null field
	NmeaBuilder &text(std::string_view s); // "," then s verbatim
	NmeaBuilder &letter(char c);           // "," then c, or a null field if c == 0
	// "," then v with `decimals` fraction digits, or a null field for NaN.
	// A value that rounds to zero is written without a minus sign.
	NmeaBuilder &fixed(double v, int decimals);
	// "," then v zero-padded to `width` digits, or a null field for nullopt.
	NmeaBuilder &integer(std::optional<int> v, int width = 1);

	// Appends "*hh\r\n" and the sentence to `out`; returns its length, or
	// -ERANGE (out unchanged) if it would exceed max_len bytes.
	int finish(std::string &out, size_t max_len = kNmeaMaxSentence) const;

private:
	std::string s_;
};

// GGA, fix data. Example (void fix):
//   $GPGGA,123519.00,,,,,0,00,99.99,,,,,,*6B
struct GgaFields {
	int64_t t_utc_ns = kNoUtc;
	double lat_deg = kNa, lon_deg = kNa;
	int fix_quality = 0;             // 0 invalid .. 8 simulator (GGA table)
	std::optional<int> satellites;   // in use, 0..99, written as 2 digits
	double hdop = kNa;
	double alt_msl_m = kNa;          // antenna altitude above mean sea level
	double geoid_sep_m = kNa;        // geoid above the WGS-84 ellipsoid
	double dgps_age_s = kNa;
	std::optional<int> dgps_station; // 0..1023, written as 4 digits
};
int encodeGga(const GgaFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// RMC, recommended minimum. Example:
//   $GPRMC,213950.00,A,5250.53669,N,00542.34920,E,0.020,,070420,,,A*7D
struct RmcFields {
	int64_t t_utc_ns = kNoUtc;   // also gives the date field (ddmmyy)
	bool valid = false;          // status A (true) / V
	double lat_deg = kNa, lon_deg = kNa;
	double sog_m_s = kNa;        // written in knots
	double cog_true_deg = kNa;   // wrapped to [0, 360)
	double mag_var_deg = kNa;    // east positive; written as magnitude + E/W
	char mode = 'A';             // A D E F M N P R S; 0 = null field
	char nav_status = 0;         // v4.10 S C U V; 0 = field omitted (v2.3..4.00 layout)
};
int encodeRmc(const RmcFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// VTG, course and speed over ground. Example:
//   $GPVTG,,T,,M,0.020,N,0.038,K,A*2A
// Unit letters are written whenever any of the four values is available
// (u-blox behaviour); with none available they are null too: $GPVTG,,,,,,,,,N.
struct VtgFields {
	double cog_true_deg = kNa, cog_mag_deg = kNa;
	double sog_m_s = kNa;        // written in knots and in km/h
	char mode = 'A';             // A D E M N S; 0 = null field
};
int encodeVtg(const VtgFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// GST, pseudorange error statistics (all 1-sigma, metres). Example:
//   $GPGST,213950.12,0.006,0.023,0.020,93.6,0.023,0.020,0.031*60
struct GstFields {
	int64_t t_utc_ns = kNoUtc;
	double rms_m = kNa;              // RMS of the pseudorange residuals
	double semi_major_m = kNa, semi_minor_m = kNa;
	double orientation_deg = kNa;    // semi-major axis from true north; written mod 180
	double lat_sigma_m = kNa, lon_sigma_m = kNa, alt_sigma_m = kNa;
};
int encodeGst(const GstFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// ZDA, time and date. Example: $GNZDA,003832.000,29,03,2022,00,00*48
struct ZdaFields {
	int64_t t_utc_ns = kNoUtc;       // kNoUtc: every field null
	// Local time minus UTC (+60 for CET). NMEA's own wording is ambiguous
	// and some devices invert it; we write the common receiver convention:
	// hours with the sign, minutes as magnitude ("-03,30" = UTC-3:30).
	std::optional<int> zone_offset_min = 0; // -13:59..+13:59; nullopt = null fields
};
int encodeZda(const ZdaFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// HDT, true heading. Example: $GNHDT,244.28,T*13 (heading_decimals 2)
int encodeHdt(double heading_true_deg, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// THS, true heading and status. Example: $GNTHS,244.28,A*11
// mode: A autonomous, E estimated (dead reckoning), M manual, S simulator,
// V not valid.
int encodeThs(double heading_true_deg, char mode, std::string_view talker,
	      std::string &out, const NmeaStyle &style = {});

// HDG, heading, deviation and variation. Example: $HCHDG,98.3,0.0,E,12.6,W*57
// Magnetic = sensor + deviation; true = magnetic + variation.
struct HdgFields {
	double sensor_heading_deg = kNa; // magnetic sensor heading, [0, 360)
	double deviation_deg = kNa;      // east positive; magnitude + E/W
	double variation_deg = kNa;      // east positive; magnitude + E/W
};
int encodeHdg(const HdgFields &f, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// HDM, magnetic heading (deprecated by NMEA, still sent). $HCHDM,98.3,M*1B
int encodeHdm(double heading_mag_deg, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// ROT, rate of turn in deg/min, negative = bow turning to port, one
// decimal. valid: status A / V. Example: $HEROT,-12.3,A*36
int encodeRot(double rate_deg_min, bool valid, std::string_view talker,
	      std::string &out);

// VHW, water speed and heading: $VWVHW,231.4,T,,M,10.05,N,18.61,K*6E
// Speed through water in knots and km/h (two decimals), the true heading
// when known (kNa: empty), no magnetic heading.
int encodeVhw(double heading_true_deg, double speed_kn, std::string_view talker, std::string &out,
	      const NmeaStyle &style = {});

// PASHR, attitude of a motion sensor or INS (Trimble/Applanix/OxTS layout):
//   $PASHR,204132.000,10.51,T,0.39,-0.79,-0.84,0.151,0.075,0.555,1,0*hh
// time (three decimals), true heading (kNa: empty, with its 'T' kept),
// roll (starboard down positive), pitch (bow up), heave (up), two decimals;
// the sigmas (kNa: empty), aiding and IMU status flags (nullopt: empty).
struct PashrFields {
	int64_t t_utc_ns = 0;
	double heading_true_deg = kNa;
	double roll_deg = 0, pitch_deg = 0, heave_m = kNa;
	double sigma_roll_deg = kNa, sigma_pitch_deg = kNa, sigma_heading_deg = kNa;
	std::optional<int> aiding, imu_status;
};
int encodePashr(const PashrFields &f, std::string &out);

// XDR with two angular transducers, pitch and roll in degrees (three
// decimals), as pypilot and Airmar send them: $APXDR,A,0.135,D,PTCH,A,3.861,D,ROLL*hh
int encodeXdrAttitude(double pitch_deg, double roll_deg, std::string_view talker, std::string &out);

// PHTRO, pitch and roll with sign letters (iXblue Octans): $PHTRO,1.25,M,2.50,T*hh
// (M bow up / P bow down; T port up, that is starboard down / B port down).
int encodePhtro(double pitch_deg, double roll_deg, std::string &out);

// TTM, a radar's (ARPA) tracked target, in the field layout that
// drivers/nmea/decode_radar.c reads:
//   $RATTM,11,1.23,123.4,T,12.3,234.5,T,0.12,-3.4,N,TGT11,T,,123456.00,A*hh
// number (2 digits at least), distance (nautical miles, 2 decimals),
// bearing (1 decimal) and its T/R, speed (knots, 1 decimal), course (1
// decimal) and its T/R, CPA (NM, 2 decimals), TCPA (minutes, 1 decimal,
// negative: past), unit N, name, status, reference ("R" or empty), UTC of
// the data (2 decimals), acquisition. kNa speed, course, CPA, TCPA: empty.
struct TtmFields {
	int number = 0;                  // 0..999
	double distance_m = kNa;         // required
	double bearing_deg = kNa;        // required; wrapped to [0, 360)
	bool bearing_true = true;        // T, else R (relative to the heading)
	double speed_m_s = kNa;
	double course_deg = kNa;
	bool course_true = true;         // true motion (T), else relative (R)
	double cpa_m = kNa;
	double tcpa_s = kNa;
	std::string_view name;           // 6-bit-free text, at most 24 chars, no ',' '*' '$' '!'
	char status = 'T';               // L lost, Q acquiring, T tracking
	bool reference = false;          // a reference target (R)
	int64_t t_utc_ns = kNoUtc;
	char acquisition = 'A';          // A automatic, M manual, R reported; 0 = null field
};
int encodeTtm(const TtmFields &f, std::string_view talker, std::string &out);

// TLL, a tracked target's position (4 minute decimals, 0.2 m):
//   $RATLL,11,4917.2400,N,12309.5700,W,TGT11,123456.00,T,*hh
struct TllFields {
	int number = 0;
	double lat_deg = kNa, lon_deg = kNa; // required
	std::string_view name;
	int64_t t_utc_ns = kNoUtc;
	char status = 'T';
	bool reference = false;
};
int encodeTll(const TllFields &f, std::string_view talker, std::string &out);

// WPL, a waypoint's position (4 minute decimals, 0.2 m), in the layout
// drivers/nmea/decode_route.c reads:
//   $ECWPL,4716.8900,N,12226.2800,W,WP4*hh
// @id: at most 24 characters, no ',' '*' '$' '!' '\\'. -EINVAL for a bad
// talker or id, -ERANGE for a position off the globe.
int encodeWpl(double lat_deg, double lon_deg, std::string_view id, std::string_view talker, std::string &out);

// RTE, one sentence of a route's waypoint ids:
//   $ECRTE,2,1,c,INBOUND,WP1,WP2,WP3*hh
// @total sentences, this one @number (1-based, <= total, <= 99), @working
// 'w' (from the waypoint last passed) else 'c' (the complete route).
// -EINVAL for bad numbers or ids, -E2BIG when the sentence would exceed
// 82 characters (send fewer ids in each).
int encodeRte(int total, int number, bool working, std::string_view route_id,
	      const std::vector<std::string> &ids, std::string_view talker, std::string &out);

// RMB, the leg the ECDIS steers:
//   $ECRMB,A,0.010,L,WP4,WP5,4716.5600,N,12225.5600,W,0.52,124.0,5.0,V,A*hh
// status A, XTE (NM, 3 decimals; the side to steer: L when the ship is to
// starboard of the track), origin and destination ids, the destination,
// its range (NM, 2 decimals) and true bearing (1 decimal), the closing
// speed (kn, 1 decimal), arrival A/V, mode A.
struct RmbFields {
	double xte_m = kNa;          // > 0: own ship to starboard of the track (steer L)
	std::string_view origin_id, dest_id;
	double dest_lat_deg = kNa, dest_lon_deg = kNa; // required
	double range_m = kNa, bearing_deg = kNa, closing_m_s = kNa;
	bool arrived = false;
};
int encodeRmb(const RmbFields &f, std::string_view talker, std::string &out);

} // namespace bb::sim
