// SPDX-License-Identifier: MIT
// The simulator's encoders of an AIS SAR aircraft (type 9) and of a radar's
// tracked targets (TTM, TLL) read back by the box's own decoders
// (bb_ais_decode, bb_nmea_parse), field by field, and type 9 also by gpsd's
// gpsdecode (skipped when it is not installed).
#include <bb/sim/ais_encode.h>
#include <bb/sim/nmea_encode.h>

#include <bb/ais.h>
#include <bb/nmea.h>

#include "sentence_check.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <sstream>

using namespace bb::sim;

namespace {

constexpr double kKn = 1852.0 / 3600.0;
constexpr int64_t kNoon = 1780315200LL * 1000000000LL + 250000000LL; // 2026-06-01T12:00:00.25Z

// The assembled and decoded message of the sentences in `s`.
bool decodeAis(const std::vector<std::string> &s, bb_ais_msg *m)
{
	bb_ais_assembler a;
	bb_ais_assembler_init(&a, 0);
	bb_ais_payload pl;
	int r = 0;
	for (const std::string &x : s) {
		std::string t = x.substr(0, x.size() - 2); // without CR LF
		r = bb_ais_assembler_push(&a, t.c_str(), t.size(), 0, &pl);
		if (r < 0)
			return false;
	}
	return r == 1 && bb_ais_decode(&pl, m, nullptr) == 0;
}

AisSarAircraft rescue()
{
	AisSarAircraft m;
	m.mmsi = 111710021;
	m.altitude_m = 300.4;
	m.sog_m_s = 90 * kKn;
	m.high_accuracy = true;
	m.lat_deg = -25.5123456;
	m.lon_deg = -48.4876543;
	m.cog_deg = 271.36;
	m.utc_second = 42;
	m.altitude_barometric = true;
	m.regional = 0x55;
	m.dte_ready = true;
	m.assigned = true;
	m.raim = true;
	m.radio = 0xABCDE;
	return m;
}

} // namespace

TEST(SarAircraftEncode, OurDecoderReadsBackEveryField)
{
	// GIVEN a SAR aircraft report with every field set
	const AisSarAircraft m = rescue();
	std::vector<std::string> out;
	// WHEN it is encoded and decoded by bb_ais
	ASSERT_EQ(encodeAisSarAircraft(m, AisLink{}, out), 1);
	EXPECT_EQ(bbtest::sentenceProblem(out[0]), "") << out[0];
	bb_ais_msg d{};
	ASSERT_TRUE(decodeAis(out, &d)) << out[0];
	// THEN each field is as sent, within its resolution
	EXPECT_EQ(d.type, 9);
	EXPECT_EQ(d.mmsi, m.mmsi);
	EXPECT_EQ(d.sar.altitude_raw, 300);
	EXPECT_FLOAT_EQ(d.sar.altitude_m, 300);
	EXPECT_FLOAT_EQ(d.sar.sog_kn, 90);
	EXPECT_EQ(d.sar.accuracy, 1);
	EXPECT_NEAR(d.sar.lat_deg, m.lat_deg, 1.0 / 600000);
	EXPECT_NEAR(d.sar.lon_deg, m.lon_deg, 1.0 / 600000);
	EXPECT_NEAR(d.sar.cog_deg, 271.4, 1e-4);
	EXPECT_EQ(d.sar.has_second, 1);
	EXPECT_EQ(d.sar.second, 42);
	EXPECT_EQ(d.sar.altitude_sensor, 1);
	EXPECT_EQ(d.sar.regional, 0x80 | 0x55); // the sensor bit, then the 7 regional bits
	EXPECT_EQ(d.sar.dte, 0);                // 0: ready
	EXPECT_EQ(d.sar.assigned, 1);
	EXPECT_EQ(d.sar.raim, 1);
	EXPECT_EQ(d.sar.radio, 0xABCDEu);
	// AND the report the nav layer gets is an aircraft at its altitude
	bb_ais_report r{};
	ASSERT_EQ(bb_ais_report_fill(&d, &r), 0);
	EXPECT_EQ(r.kind, BB_AIS_SAR_AIRCRAFT);
	EXPECT_FLOAT_EQ(r.altitude_m, 300);
}

TEST(SarAircraftEncode, NotAvailableAndSaturatedCodes)
{
	AisSarAircraft m;
	m.mmsi = 111000001;
	std::vector<std::string> out;
	ASSERT_EQ(encodeAisSarAircraft(m, AisLink{}, out), 1);
	bb_ais_msg d{};
	ASSERT_TRUE(decodeAis(out, &d));
	EXPECT_EQ(d.sar.altitude_raw, 4095);
	EXPECT_TRUE(std::isnan(d.sar.altitude_m));
	EXPECT_TRUE(std::isnan(d.sar.sog_kn));
	EXPECT_TRUE(std::isnan(d.sar.cog_deg));
	EXPECT_TRUE(std::isnan(d.sar.lat_deg));
	EXPECT_EQ(d.sar.has_second, 0);
	m.altitude_m = 9000;
	m.sog_m_s = 2000 * kKn;
	out.clear();
	ASSERT_EQ(encodeAisSarAircraft(m, AisLink{}, out), 1);
	ASSERT_TRUE(decodeAis(out, &d));
	EXPECT_EQ(d.sar.altitude_raw, 4094);
	EXPECT_FLOAT_EQ(d.sar.sog_kn, 1022);
	// Errors leave the output unchanged.
	out.clear();
	m.altitude_m = -1;
	EXPECT_EQ(encodeAisSarAircraft(m, AisLink{}, out), -ERANGE);
	m.altitude_m = INFINITY;
	EXPECT_EQ(encodeAisSarAircraft(m, AisLink{}, out), -ERANGE);
	m.altitude_m = 10;
	m.regional = 128;
	EXPECT_EQ(encodeAisSarAircraft(m, AisLink{}, out), -EINVAL);
	m.regional = 0;
	m.radio = 1u << 20;
	EXPECT_EQ(encodeAisSarAircraft(m, AisLink{}, out), -EINVAL);
	EXPECT_TRUE(out.empty());
}

TEST(SarAircraftEncode, GpsdecodeAgrees)
{
	if (!bbtest::haveTool("gpsdecode"))
		GTEST_SKIP() << "gpsdecode (Debian gpsd-clients) not installed";
	// GIVEN the report above, WHEN gpsdecode -u -j reads it (raw codes)
	const AisSarAircraft m = rescue();
	std::vector<std::string> out;
	ASSERT_EQ(encodeAisSarAircraft(m, AisLink{}, out), 1);
	int status = -1;
	const std::string js = bbtest::runWithInput("gpsdecode -u -j", out[0], &status);
	ASSERT_EQ(status, 0);
	bbtest::Json j;
	ASSERT_TRUE(bbtest::parseJsonLine(js.substr(0, js.find('\n')), j)) << js;
	// THEN it reads the same codes
	SCOPED_TRACE(js);
	EXPECT_EQ(j["type"], "9");
	EXPECT_EQ(j["mmsi"], "111710021");
	EXPECT_EQ(j["alt"], "300");
	EXPECT_EQ(j["speed"], "90");
	EXPECT_EQ(j["accuracy"], "true");
	EXPECT_EQ(std::stol(j["lat"]), std::lround(m.lat_deg * 600000));
	EXPECT_EQ(std::stol(j["lon"]), std::lround(m.lon_deg * 600000));
	EXPECT_EQ(j["course"], "2714");
	EXPECT_EQ(j["second"], "42");
	EXPECT_EQ(j["dte"], "0");
	// gpsd 3.22 prints no assigned flag for type 9 (as for 18 and 21):
	// the test above checks that bit.
	EXPECT_EQ(j.count("assigned"), 0u);
	EXPECT_EQ(j["raim"], "true");
	EXPECT_EQ(j["radio"], std::to_string(0xABCDE));
}

TEST(TtmEncode, OurParserReadsBackEveryField)
{
	// GIVEN a tracked target with every field set
	TtmFields f;
	f.number = 7;
	f.distance_m = 2.345 * 1852;
	f.bearing_deg = 359.97; // rounds to 0.0, never 360.0
	f.speed_m_s = 12.34 * kKn;
	f.course_deg = 234.56;
	f.cpa_m = 0.12 * 1852;
	f.tcpa_s = -3.4 * 60;
	f.name = "TGT07";
	f.status = 'T';
	f.reference = true;
	f.t_utc_ns = kNoon;
	f.acquisition = 'M';
	std::string s;
	// WHEN it is encoded and parsed by bb_nmea
	ASSERT_GT(encodeTtm(f, "RA", s), 0);
	EXPECT_EQ(s, "$RATTM,07,2.35,0.0,T,12.3,234.6,T,0.12,-3.4,N,TGT07,T,R,120000.25,M*04\r\n");
	bb_nmea_message m{};
	ASSERT_EQ(bb_nmea_parse(s.c_str(), s.size() - 2, &m), 0) << s;
	// THEN each field is as sent, within its resolution
	ASSERT_EQ(m.type, BB_NMEA_TTM);
	EXPECT_EQ(m.ttm.number, 7);
	EXPECT_NEAR(m.ttm.distance_m, 2.35 * 1852, 0.1);
	EXPECT_NEAR(m.ttm.bearing_deg, 0.0, 1e-4);
	EXPECT_EQ(m.ttm.bearing_ref, 'T');
	EXPECT_NEAR(m.ttm.speed_m_s, 12.3 * kKn, 1e-4);
	EXPECT_NEAR(m.ttm.course_deg, 234.6, 1e-4);
	EXPECT_EQ(m.ttm.course_ref, 'T');
	EXPECT_NEAR(m.ttm.cpa_m, 0.12 * 1852, 0.1);
	EXPECT_NEAR(m.ttm.tcpa_s, -3.4 * 60, 1e-3);
	EXPECT_STREQ(m.ttm.name, "TGT07");
	EXPECT_EQ(m.ttm.status, 'T');
	EXPECT_EQ(m.ttm.reference, 'R');
	EXPECT_EQ(m.ttm.time_ns, 12LL * 3600 * 1000000000LL + 250000000LL);
	EXPECT_EQ(m.ttm.acquisition, 'M');
}

TEST(TtmEncode, OptionalFieldsEmptyAndErrors)
{
	TtmFields f;
	f.number = 123;
	f.distance_m = 500;
	f.bearing_deg = 45;
	f.bearing_true = false;
	f.course_true = false;
	f.acquisition = 0;
	std::string s;
	ASSERT_GT(encodeTtm(f, "RA", s), 0);
	EXPECT_EQ(s.substr(0, s.find('*')), "$RATTM,123,0.27,45.0,R,,,R,,,N,,T,,,");
	bb_nmea_message m{};
	ASSERT_EQ(bb_nmea_parse(s.c_str(), s.size() - 2, &m), 0) << s;
	EXPECT_EQ(m.ttm.number, 123);
	EXPECT_EQ(m.ttm.bearing_ref, 'R');
	EXPECT_TRUE(std::isnan(m.ttm.speed_m_s));
	EXPECT_TRUE(std::isnan(m.ttm.cpa_m));
	s.clear();
	f.number = 1000;
	EXPECT_EQ(encodeTtm(f, "RA", s), -EINVAL);
	f.number = 1;
	f.name = "A,B";
	EXPECT_EQ(encodeTtm(f, "RA", s), -EINVAL);
	f.name = "";
	f.status = 'X';
	EXPECT_EQ(encodeTtm(f, "RA", s), -EINVAL);
	f.status = 'L';
	f.distance_m = kNa;
	EXPECT_EQ(encodeTtm(f, "RA", s), -ERANGE);
	f.distance_m = -1;
	EXPECT_EQ(encodeTtm(f, "RA", s), -ERANGE);
	f.distance_m = 1;
	f.speed_m_s = INFINITY;
	EXPECT_EQ(encodeTtm(f, "RA", s), -ERANGE);
	EXPECT_EQ(encodeTtm(TtmFields{}, "ra", s), -EINVAL);
	EXPECT_TRUE(s.empty());
}

TEST(TllEncode, OurParserReadsBackEveryField)
{
	TllFields f;
	f.number = 11;
	f.lat_deg = -25.5123456;
	f.lon_deg = -48.4876543;
	f.name = "TGT11";
	f.t_utc_ns = kNoon;
	f.status = 'Q';
	std::string s;
	ASSERT_GT(encodeTll(f, "RA", s), 0);
	EXPECT_EQ(s.substr(0, s.find('*')), "$RATLL,11,2530.7407,S,04829.2593,W,TGT11,120000.25,Q,");
	bb_nmea_message m{};
	ASSERT_EQ(bb_nmea_parse(s.c_str(), s.size() - 2, &m), 0) << s;
	ASSERT_EQ(m.type, BB_NMEA_TLL);
	EXPECT_EQ(m.tll.number, 11);
	EXPECT_NEAR(m.tll.lat_deg, f.lat_deg, 1e-4 / 60);
	EXPECT_NEAR(m.tll.lon_deg, f.lon_deg, 1e-4 / 60);
	EXPECT_STREQ(m.tll.name, "TGT11");
	EXPECT_EQ(m.tll.time_ns, 12LL * 3600 * 1000000000LL + 250000000LL);
	EXPECT_EQ(m.tll.status, 'Q');
	s.clear();
	f.lat_deg = 91;
	EXPECT_EQ(encodeTll(f, "RA", s), -ERANGE);
	EXPECT_TRUE(s.empty());
}

TEST(SafetyBroadcastEncode, OurDecoderReadsBackTheText)
{
	// A type 14 as long as five slots allow, in three sentences, and a short one.
	AisSafetyBroadcast m;
	m.mmsi = 710001234;
	m.text = "BUOY CANAL 5 ADRIFT, NAVIGATE WITH CAUTION. " + std::string(117, 'X');
	ASSERT_EQ(m.text.size(), 161u);
	AisLink link;
	link.seq_id = 3;
	std::vector<std::string> s;
	ASSERT_EQ(encodeAisSafetyBroadcast(m, link, s), 3); // 40 + 966 bits: 168 payload characters
	EXPECT_EQ(s.size(), 3u);
	bb_ais_msg d;
	ASSERT_TRUE(decodeAis(s, &d));
	EXPECT_EQ(d.type, 14);
	EXPECT_EQ(d.mmsi, 710001234u);
	EXPECT_EQ(d.safety.dest_mmsi, 0u);
	EXPECT_STREQ(d.safety.text, m.text.c_str());
	s.clear();
	m.text = "DIVERS DOWN";
	ASSERT_EQ(encodeAisSafetyBroadcast(m, AisLink{}, s), 1);
	ASSERT_TRUE(decodeAis(s, &d));
	EXPECT_STREQ(d.safety.text, "DIVERS DOWN");
	// Empty or beyond five slots: refused, nothing written.
	s.clear();
	m.text = "";
	EXPECT_EQ(encodeAisSafetyBroadcast(m, AisLink{}, s), -ERANGE);
	m.text = std::string(162, 'X');
	EXPECT_EQ(encodeAisSafetyBroadcast(m, AisLink{}, s), -ERANGE);
	EXPECT_TRUE(s.empty());
}
