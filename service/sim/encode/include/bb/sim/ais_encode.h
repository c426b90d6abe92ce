// SPDX-License-Identifier: MIT
// AIS message encoders (ITU-R M.1371-5) and their IEC 61162-1 AIVDM/AIVDO
// encapsulation, as an AIS transponder sends them to the bridge. Pure
// functions: no I/O, no clocks, no global state; thread-safe.
//
// Conventions (docs/SIM-SENTENCES.md has the per-field table):
// - Inputs are SI and degrees as in nmea_encode.h: positions in degrees,
//   SOG in m/s, angles in degrees, dimensions and draught in metres, UTC as
//   int64 ns since 1970. "Not available" is kNa (NaN) for a double and
//   kNoUtc for a time; each becomes the standard's own code (lat 91, lon 181,
//   SOG 1023, COG 3600, heading 511, ROT -128, dimension 0, draught 0, ETA
//   0/0/24/60). Integer fields without an SI meaning (navigational status,
//   ship type, EPFD, time stamp second, radio status) take the raw code.
// - Out-of-range values saturate at the standard's "or more" code (SOG
//   102.2 kn, dimensions 511/63 m, draught 25.5 m, ROT +-126).
// - Text is 6-bit ASCII: lower case is raised to upper case; any other
//   character outside ' '..'_' (ASCII 32..95) becomes '?'. Fields are
//   truncated to their length and padded with '@'.
// - Every encoder APPENDS the sentences of one message to `out` and returns
//   how many it appended, or a negative errno with `out` unchanged:
//   -EINVAL a code outside its field (MMSI > 999999999, message type,
//   link parameters), -ERANGE |lat| > 90, |lon| > 180, negative speed or
//   size, or an infinity or |value| > 1e9.
#pragma once

#include <bb/sim/nmea_encode.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bb::sim {

// At most this many payload characters per sentence, so that a fragment
// "!AIVDM,n,m,s,c,<60>,f*hh\r\n" stays within 82 bytes.
inline constexpr int kAisMaxPayloadChars = 60;

// MSB-first bit string of one AIS message, one element (0 or 1) per bit.
class AisBits
{
public:
	void put(uint64_t v, int nbits);        // low nbits of v, MSB first
	void putSigned(int64_t v, int nbits);   // two's complement
	// nchars 6-bit characters: s truncated, padded with '@'.
	void putText(std::string_view s, int nchars);
	const std::vector<uint8_t> &bits() const { return bits_; }
	size_t size() const { return bits_.size(); }

private:
	std::vector<uint8_t> bits_;
};

// 6-bit value of one text character (rules above).
uint8_t aisSixbitFromChar(char c);

// What a receiver shows of `s` after 6-bit coding into an nchars field:
// upper case, invalid characters as '?', truncated, ended at the first '@'
// (padding; gpsd stops there too), trailing spaces removed.
std::string aisNormalizeText(std::string_view s, size_t nchars);

// Armours bits into payload characters (v < 40 ? v + 48 : v + 56), padding
// the last sextet with zero fill bits; *fill_bits receives their count 0..5.
std::string aisArmor(const AisBits &bits, int *fill_bits);

// How a message is framed on the presentation interface.
struct AisLink {
	char channel = 'A';            // A or B (also 1 or 2)
	int seq_id = 0;                // 0..9, only in multi-fragment messages
	bool own_ship = false;         // VDO (own ship) instead of VDM
	std::string_view talker = "AI";
};

// Splits the armoured message into fragments of at most
// kAisMaxPayloadChars; fill bits go in the last one (0 in the others).
int aisSentences(const AisBits &bits, const AisLink &link, std::vector<std::string> &out);

// Reference point of the reported position, metres (0 or NaN = unknown).
struct AisDimensions {
	double to_bow_m = 0, to_stern_m = 0, to_port_m = 0, to_starboard_m = 0;
};

// Messages 1, 2, 3: class A position report (168 bits).
struct AisPositionA {
	int type = 1;                   // 1 scheduled, 2 assigned, 3 polled
	int repeat = 0;
	uint32_t mmsi = 0;
	int nav_status = 15;            // 0 under way using engine .. 15 not defined
	double rot_deg_min = kNa;       // starboard positive
	bool rot_from_indicator = true; // false: only +-127 (> 5 deg/30 s) or -128
	double sog_m_s = kNa;
	bool high_accuracy = false;     // position accuracy flag (< 10 m)
	double lat_deg = kNa, lon_deg = kNa;
	double cog_deg = kNa, heading_deg = kNa;
	int utc_second = 60;            // 0..59; 60 n/a, 61 manual, 62 DR, 63 inoperative
	int maneuver = 0;               // 0 n/a, 1 no special, 2 special
	bool raim = false;
	uint32_t radio = 0;             // 19-bit communication state, raw
};
int encodeAisPositionA(const AisPositionA &m, const AisLink &link, std::vector<std::string> &out);

// Message 4: base station report (168 bits). UTC rounded to the second.
struct AisBaseStation {
	int repeat = 0;
	uint32_t mmsi = 0;
	int64_t t_utc_ns = kNoUtc;
	bool high_accuracy = false;
	double lat_deg = kNa, lon_deg = kNa;
	int epfd = 0;                   // 0 undefined, 1 GPS, ... 15 internal GNSS
	bool raim = false;
	uint32_t radio = 0;
};
int encodeAisBaseStation(const AisBaseStation &m, const AisLink &link, std::vector<std::string> &out);

// Message 5: static and voyage related data (424 bits: 2 fragments, 2 fill bits).
struct AisStaticVoyage {
	int repeat = 0;
	uint32_t mmsi = 0;
	int ais_version = 2;            // 0 M.1371-1, 1 -3, 2 -5 or later
	uint32_t imo = 0;               // 0 n/a
	std::string callsign;           // 7 chars
	std::string name;               // 20 chars
	int ship_type = 0;              // 0 n/a, 1..99 (M.1371 table 53)
	AisDimensions dim;
	int epfd = 0;
	int64_t eta_utc_ns = kNoUtc;    // year ignored; rounded to the minute
	double draught_m = kNa;         // 0.1 m resolution
	std::string destination;        // 20 chars
	bool dte_ready = false;         // data terminal ready (DTE bit 0)
};
int encodeAisStaticVoyage(const AisStaticVoyage &m, const AisLink &link, std::vector<std::string> &out);

// Message 18: class B position report (168 bits).
struct AisPositionB {
	int repeat = 0;
	uint32_t mmsi = 0;
	double sog_m_s = kNa;
	bool high_accuracy = false;
	double lat_deg = kNa, lon_deg = kNa;
	double cog_deg = kNa, heading_deg = kNa;
	int utc_second = 60;
	bool cs_unit = true, display = false, dsc = false, band = true, msg22 = false;
	bool assigned = false, raim = false;
	// Selector flag (bit 19) + 19-bit state; the default is what M.1371-5
	// prescribes for a class B "CS" unit: 1, 1100000000000000110.
	uint32_t radio = 0xE0006;
};
int encodeAisPositionB(const AisPositionB &m, const AisLink &link, std::vector<std::string> &out);

// Message 19: extended class B position report (312 bits).
struct AisExtendedB {
	int repeat = 0;
	uint32_t mmsi = 0;
	double sog_m_s = kNa;
	bool high_accuracy = false;
	double lat_deg = kNa, lon_deg = kNa;
	double cog_deg = kNa, heading_deg = kNa;
	int utc_second = 60;
	std::string name;               // 20 chars
	int ship_type = 0;
	AisDimensions dim;
	int epfd = 0;
	bool raim = false, dte_ready = false, assigned = false;
};
int encodeAisExtendedB(const AisExtendedB &m, const AisLink &link, std::vector<std::string> &out);

// Message 24: class B static data, part A (160 bits) and part B (168 bits).
struct AisStaticB {
	int repeat = 0;
	uint32_t mmsi = 0;
	std::string name;               // part A, 20 chars
	int ship_type = 0;              // part B from here on
	std::string vendor_id;          // manufacturer, 3 chars
	int unit_model = 0;             // 4 bits
	uint32_t serial = 0;            // 20 bits
	std::string callsign;           // 7 chars
	AisDimensions dim;
	uint32_t mothership_mmsi = 0;   // auxiliary craft (MMSI 98xxxxxxx): sent instead of dim
	int epfd = 0;
};
int encodeAisStaticBPartA(const AisStaticB &m, const AisLink &link, std::vector<std::string> &out);
int encodeAisStaticBPartB(const AisStaticB &m, const AisLink &link, std::vector<std::string> &out);

// Message 9: standard SAR aircraft position report (168 bits). SOG is in
// 1 kn steps (1022: 1022 kn or more), altitude in 1 m steps (4094: that or
// more; NaN: 4095 n/a); negative altitudes are -ERANGE.
struct AisSarAircraft {
	int repeat = 0;
	uint32_t mmsi = 0;              // 111MIDxxx for an aircraft
	double altitude_m = kNa;
	double sog_m_s = kNa;
	bool high_accuracy = false;
	double lat_deg = kNa, lon_deg = kNa;
	double cog_deg = kNa;
	int utc_second = 60;
	bool altitude_barometric = false; // altitude sensor bit: 0 GNSS, 1 barometric
	int regional = 0;               // the 7 regional bits after it
	bool dte_ready = false;         // DTE bit 0
	bool assigned = false, raim = false;
	uint32_t radio = 0;             // 20 bits: selector flag + state, raw
};
int encodeAisSarAircraft(const AisSarAircraft &m, const AisLink &link, std::vector<std::string> &out);

// Message 21: aid-to-navigation report, 272 bits plus the name extension
// (name characters 21..34, 6 bits each, then 0/2/4/6 spare bits so that the
// message ends on a byte boundary, M.1371-5 table 74): 272..360 bits.
struct AisAidToNav {
	int repeat = 0;
	uint32_t mmsi = 0;
	int aid_type = 0;               // 0 n/a .. 31 (M.1371 table 75)
	std::string name;               // up to 34 chars; trailing spaces dropped
	bool high_accuracy = false;
	double lat_deg = kNa, lon_deg = kNa;
	AisDimensions dim;
	int epfd = 0;
	int utc_second = 60;
	bool off_position = false;
	int regional = 0;               // 8 bits
	bool raim = false, virtual_aid = false, assigned = false;
};
int encodeAisAidToNav(const AisAidToNav &m, const AisLink &link, std::vector<std::string> &out);

// Message 14: safety related broadcast, 40 bits and 6 bits a character
// (M.1371-5 table 62), 1..161 characters; longer or empty is -ERANGE.
struct AisSafetyBroadcast {
	int repeat = 0;
	uint32_t mmsi = 0;
	std::string text;
};
int encodeAisSafetyBroadcast(const AisSafetyBroadcast &m, const AisLink &link, std::vector<std::string> &out);

} // namespace bb::sim
