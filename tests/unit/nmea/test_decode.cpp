// SPDX-License-Identifier: MIT
// The typed decoders: a literal sentence in, every field of the struct
// asserted (minmea style), "not available" and void cases included.
// Sentences with a checksum are from the real logs in tests/data/nmea-gpsd
// or gpsd's NMEA documentation; the others are made from the field
// definitions (the decoders do not check checksums: that is the framer's job).
#include <bb/nmea.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

namespace {

constexpr double kDegTol = 1e-9;   // decoded degrees are exact to double rounding
constexpr double kKn = 1852.0 / 3600.0;

int64_t tod(int h, int m, int s, int ms = 0)
{
	return ((int64_t)h * 3600 + m * 60 + s) * 1000000000LL + ms * 1000000LL;
}

template <typename T, typename F> int parse(F fn, const std::string &s, T *out)
{
	std::memset(out, 0x5a, sizeof(*out));   // catch fields left unset
	return fn(s.data(), s.size(), out);
}

int decode(const std::string &s, bb_nmea_message *m)
{
	return bb_nmea_parse(s.data(), s.size(), m);
}

// The optional fields a decodable sentence reads as not available (gpsd's
// tolerance, docs/NMEA.md); ~0u when the sentence is rejected instead.
uint32_t nulledBy(const std::string &s, bb_nmea_message *m = nullptr)
{
	bb_nmea_message local;
	bb_nmea_message *out = m ? m : &local;
	return decode(s, out) == 0 ? out->nulled : ~0u;
}

constexpr uint32_t bit(int field)
{
	return 1u << field;
}

// ---- GGA -------------------------------------------------------------------

TEST(NmeaGga, SkytraqRtkFloatEveryField)
{
	bb_nmea_gga g;
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,003832.000,4404.1271062,N,12118.8438377,W,5,14,"
					   "0.8,1127.630,M,-20.300,M,1.000,0000*74", &g), 0);
	EXPECT_EQ(g.time_ns, tod(0, 38, 32));
	EXPECT_NEAR(g.lat_deg, 44.06878510333333, kDegTol);
	EXPECT_NEAR(g.lon_deg, -121.31406396166666, kDegTol);
	EXPECT_EQ(g.quality, 5);
	EXPECT_EQ(g.nsats, 14);
	EXPECT_FLOAT_EQ(g.hdop, 0.8f);
	EXPECT_FLOAT_EQ(g.alt_msl_m, 1127.63f);
	EXPECT_FLOAT_EQ(g.geoid_sep_m, -20.3f);
	EXPECT_FLOAT_EQ(g.dgps_age_s, 1.0f);
	EXPECT_EQ(g.dgps_station, 0);
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGga, SouthEastHemispheresAndEmptyDgps)
{
	bb_nmea_gga g;
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GNGGA,014035.00,4332.69262,S,17235.48549,E,1,12,0.9,"
					   "25.6,M,11.2,M,,", &g), 0);
	EXPECT_EQ(g.time_ns, tod(1, 40, 35));
	EXPECT_NEAR(g.lat_deg, -43.544877, kDegTol);
	EXPECT_NEAR(g.lon_deg, 172.59142483333332, kDegTol);
	EXPECT_EQ(g.quality, 1);
	EXPECT_EQ(g.nsats, 12);
	EXPECT_FLOAT_EQ(g.hdop, 0.9f);
	EXPECT_FLOAT_EQ(g.alt_msl_m, 25.6f);
	EXPECT_FLOAT_EQ(g.geoid_sep_m, 11.2f);
	EXPECT_TRUE(std::isnan(g.dgps_age_s));
	EXPECT_EQ(g.dgps_station, BB_NMEA_INT_NONE);
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGga, AllEmptyIsNotAvailableNeverZero)
{
	// Hemisphere receiver before its first fix (hemi.log)
	bb_nmea_gga g;
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,,,,,,0,,,,M,,M,,*66", &g), 0);
	EXPECT_EQ(g.time_ns, BB_NMEA_TIME_NONE);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	EXPECT_TRUE(std::isnan(g.lon_deg));
	EXPECT_EQ(g.quality, 0);
	EXPECT_EQ(g.nsats, BB_NMEA_INT_NONE);
	EXPECT_TRUE(std::isnan(g.hdop));
	EXPECT_TRUE(std::isnan(g.alt_msl_m));
	EXPECT_TRUE(std::isnan(g.geoid_sep_m));
	EXPECT_TRUE(std::isnan(g.dgps_age_s));
	EXPECT_EQ(g.dgps_station, BB_NMEA_INT_NONE);
	EXPECT_FALSE(g.valid);
}

TEST(NmeaGga, QualityZeroIsAVoidFixWithoutPosition)
{
	bb_nmea_gga g;
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,123519,4807.038,N,01131.000,E,0,08,0.9,545.4,M,"
					   "46.9,M,,", &g), 0);
	EXPECT_FALSE(g.valid);
	EXPECT_EQ(g.quality, 0);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	EXPECT_TRUE(std::isnan(g.lon_deg));
	EXPECT_TRUE(std::isnan(g.alt_msl_m));
	EXPECT_EQ(g.time_ns, tod(12, 35, 19));
	EXPECT_EQ(g.nsats, 8);
	EXPECT_FLOAT_EQ(g.hdop, 0.9f);
	EXPECT_FLOAT_EQ(g.geoid_sep_m, 46.9f);
	// the same with quality 1 is a fix
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,"
					   "46.9,M,,", &g), 0);
	EXPECT_TRUE(g.valid);
	EXPECT_NEAR(g.lat_deg, 48.1173, kDegTol);
	EXPECT_NEAR(g.lon_deg, 11.516666666666667, kDegTol);
	EXPECT_FLOAT_EQ(g.alt_msl_m, 545.4f);
}

TEST(NmeaGga, ZeroSatellitesIsNoFixExceptDeadReckoning)
{
	bb_nmea_gga g;
	// hemi.log: quality 1 with 00 satellites while the receiver has no fix
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,194050.00,4221.8237733,N,07101.9411707,W,1,00,"
					   "3.3,10.835,M,-33.320,M,,*62", &g), 0);
	EXPECT_FALSE(g.valid);
	EXPECT_EQ(g.nsats, 0);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,194050.00,4221.8237733,N,07101.9411707,W,6,00,"
					   "3.3,10.835,M,-33.320,M,,", &g), 0);
	EXPECT_TRUE(g.valid);
	EXPECT_NEAR(g.lat_deg, 42.0 + 21.8237733 / 60.0, kDegTol);
}

TEST(NmeaGga, EmptyQualityIsNotAFix)
{
	// Firefly-II sends GGA with an empty quality field
	bb_nmea_gga g;
	ASSERT_EQ(parse(bb_nmea_parse_gga, "$GPGGA,005947.00,3715.6616,N,12157.6709,W,,11,0.8,86.0,"
					   "M,-30.1,M,,", &g), 0);
	EXPECT_EQ(g.quality, BB_NMEA_INT_NONE);
	EXPECT_FALSE(g.valid);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	EXPECT_EQ(g.nsats, 11);
}

TEST(NmeaGga, Rejections)
{
	bb_nmea_gga g;
	const std::string tail = ",1,08,0.9,545.4,M,46.9,M,,";
	auto p = [&](const std::string &s) { return parse(bb_nmea_parse_gga, s, &g); };
	EXPECT_EQ(p("$GPGGA,123519,4807.038,X,01131.000,E" + tail), -EPROTO);   // hemisphere letter
	EXPECT_EQ(p("$GPGGA,123519,4807.038,,01131.000,E" + tail), -EPROTO);    // no hemisphere
	EXPECT_EQ(p("$GPGGA,123519,4807.038,N,01131.000,N" + tail), -EPROTO);   // lon with N
	EXPECT_EQ(p("$GPGGA,123519,-4807.038,N,01131.000,E" + tail), -EPROTO);  // signed ddmm
	EXPECT_EQ(nulledBy("$GPGGA,12a519,4807.038,N,01131.000,E" + tail), bit(1)); // time: optional
	EXPECT_EQ(nulledBy("$GPGGA,12351,4807.038,N,01131.000,E" + tail), bit(1));  // short time
	EXPECT_EQ(p("$GPGGA,123519,48.07.038,N,01131.000,E" + tail), -EPROTO);  // two dots
	EXPECT_EQ(nulledBy("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,F,46.9,M,,"), bit(10));
	EXPECT_EQ(p("$GPGGA,123519,4807.038,N,01131.000,E"), -EPROTO);      // stops before its quality
	EXPECT_EQ(nulledBy("$GPGGA,123519,4807.038,N,01131.000,E,1,08"), 0u); // stops early: the rest n/a
	EXPECT_EQ(p("$GPGGA,123519,4860.000,N,01131.000,E" + tail), -ERANGE);   // minutes 60
	EXPECT_EQ(p("$GPGGA,123519,9000.001,N,01131.000,E" + tail), -ERANGE);   // > 90 deg
	EXPECT_EQ(p("$GPGGA,123519,9100.000,N,01131.000,E" + tail), -ERANGE);
	EXPECT_EQ(p("$GPGGA,123519,4807.038,N,18000.001,E" + tail), -ERANGE);   // > 180 deg
	EXPECT_EQ(nulledBy("$GPGGA,243519,4807.038,N,01131.000,E" + tail), bit(1)); // hour 24
	EXPECT_EQ(nulledBy("$GPGGA,126019,4807.038,N,01131.000,E" + tail), bit(1)); // minute 60
	EXPECT_EQ(p("$GPGGA,123519,4807.038,N,01131.000,E,9,08,0.9,545.4,M,46.9,M,,"), -ERANGE);
	EXPECT_EQ(nulledBy("$GPGGA,123519,4807.038,N,01131.000,E,1,08,-0.9,545.4,M,46.9,M,,"), bit(8));
	EXPECT_EQ(p("$GPRMC,123519,4807.038,N,01131.000,E" + tail), -ENOMSG);   // not a GGA
	// the limits themselves are fine, and so is a leap second
	ASSERT_EQ(p("$GPGGA,235960.999,9000.000,S,18000.000,W" + tail), 0);
	EXPECT_EQ(g.lat_deg, -90.0);
	EXPECT_EQ(g.lon_deg, -180.0);
	EXPECT_EQ(g.time_ns, tod(23, 59, 60, 999));
}

// ---- RMC -------------------------------------------------------------------

TEST(NmeaRmc, SkytraqNmea41EveryField)
{
	bb_nmea_rmc r;
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GNRMC,003832.000,A,4404.1271062,N,12118.8438377,W,000.0,"
					   "171.0,290322,,,F,V*10", &r), 0);
	EXPECT_EQ(r.time_ns, tod(0, 38, 32));
	EXPECT_EQ(r.date.year, 2022);
	EXPECT_EQ(r.date.month, 3);
	EXPECT_EQ(r.date.day, 29);
	EXPECT_EQ(r.status, 'A');
	EXPECT_NEAR(r.lat_deg, 44.06878510333333, kDegTol);
	EXPECT_NEAR(r.lon_deg, -121.31406396166666, kDegTol);
	EXPECT_EQ(r.sog_m_s, 0.0f);
	EXPECT_FLOAT_EQ(r.cog_deg, 171.0f);
	EXPECT_TRUE(std::isnan(r.variation_deg));
	EXPECT_EQ(r.mode, 'F');
	EXPECT_EQ(r.nav_status, 'V');
	EXPECT_TRUE(r.valid);
}

TEST(NmeaRmc, Ac12WestVariationAndKnots)
{
	bb_nmea_rmc r;
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GPRMC,193221.00,A,2037.7279,N,08704.0848,W,00.1,201.8,"
					   "231207,01,W,A*2D", &r), 0);
	EXPECT_EQ(r.time_ns, tod(19, 32, 21));
	EXPECT_EQ(r.date.year, 2007);
	EXPECT_EQ(r.date.month, 12);
	EXPECT_EQ(r.date.day, 23);
	EXPECT_NEAR(r.lat_deg, 20.628798333333332, kDegTol);
	EXPECT_NEAR(r.lon_deg, -87.06808, kDegTol);
	EXPECT_FLOAT_EQ(r.sog_m_s, (float)(0.1 * kKn));
	EXPECT_FLOAT_EQ(r.cog_deg, 201.8f);
	EXPECT_FLOAT_EQ(r.variation_deg, -1.0f);
	EXPECT_EQ(r.mode, 'A');
	EXPECT_EQ(r.nav_status, '\0');
	EXPECT_TRUE(r.valid);
}

TEST(NmeaRmc, Nmea20WithoutModeField)
{
	bb_nmea_rmc r;
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GPRMC,005947.00,A,3715.6616,N,12157.6709,W,0.0,0.0,"
					   "080710,,*2F", &r), 0);
	EXPECT_EQ(r.mode, '\0');
	EXPECT_EQ(r.date.year, 2010);
	EXPECT_TRUE(r.valid);
	EXPECT_EQ(r.cog_deg, 0.0f);
}

TEST(NmeaRmc, StatusVoidKeepsTimeNotPosition)
{
	bb_nmea_rmc r;
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GPRMC,123519,V,4807.038,N,01131.000,E,022.4,084.4,230394,"
					   "003.1,E", &r), 0);
	EXPECT_FALSE(r.valid);
	EXPECT_EQ(r.status, 'V');
	EXPECT_TRUE(std::isnan(r.lat_deg));
	EXPECT_TRUE(std::isnan(r.lon_deg));
	EXPECT_TRUE(std::isnan(r.sog_m_s));
	EXPECT_TRUE(std::isnan(r.cog_deg));
	EXPECT_EQ(r.time_ns, tod(12, 35, 19));
	EXPECT_EQ(r.date.year, 1994);    // two-digit years >= 80 are 19xx
	EXPECT_FLOAT_EQ(r.variation_deg, 3.1f);
}

TEST(NmeaRmc, ModeNotValidIsVoid)
{
	bb_nmea_rmc r;
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,"
					   "003.1,W,N", &r), 0);
	EXPECT_FALSE(r.valid);
	EXPECT_EQ(r.mode, 'N');
	EXPECT_TRUE(std::isnan(r.lat_deg));
	ASSERT_EQ(parse(bb_nmea_parse_rmc, "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,"
					   "003.1,W,D", &r), 0);
	EXPECT_TRUE(r.valid);
	EXPECT_FLOAT_EQ(r.sog_m_s, (float)(22.4 * kKn));
}

TEST(NmeaRmc, Rejections)
{
	bb_nmea_rmc r;
	auto p = [&](const std::string &s) { return parse(bb_nmea_parse_rmc, s, &r); };
	const std::string head = "$GPRMC,123519,A,4807.038,N,01131.000,E,";
	EXPECT_EQ(nulledBy(head + "-1.0,084.4,230394,003.1,W"), bit(7));     // negative speed
	EXPECT_EQ(nulledBy(head + "022.4,361.0,230394,003.1,W"), bit(8));    // course >= 360 + tol
	EXPECT_EQ(nulledBy(head + "022.4,-0.1,230394,003.1,W"), bit(8));
	EXPECT_EQ(nulledBy(head + "022.4,084.4,320394,003.1,W"), bit(9));    // day 32
	EXPECT_EQ(nulledBy(head + "022.4,084.4,231394,003.1,W"), bit(9));    // month 13
	EXPECT_EQ(nulledBy(head + "022.4,084.4,23039,003.1,W"), bit(9));     // five-digit date
	EXPECT_EQ(nulledBy(head + "022.4,084.4,230394,003.1,X"), bit(10));   // variation letter
	EXPECT_EQ(nulledBy(head + "022.4,084.4,230394,003.1,"), bit(10));    // variation without sign
	EXPECT_EQ(nulledBy(head + "022.4,084.4,230394,003.1,W,Z"), bit(12)); // mode letter
	EXPECT_EQ(p("$GPRMC,123519,X,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"), -EPROTO);
	EXPECT_EQ(p("$GPRMC,123519,A,4807.038,N,01131.000"), -EPROTO);  // stops in the position
	EXPECT_EQ(nulledBy(head + "022.4,084.4,230394"), 0u);           // stops early: the rest n/a
	// a course of exactly 360 (some receivers) wraps to 0
	ASSERT_EQ(p(head + "022.4,360.0,230394,003.1,W"), 0);
	EXPECT_EQ(r.cog_deg, 0.0f);
}

// ---- GLL, VTG --------------------------------------------------------------

TEST(NmeaGll, TritonEveryField)
{
	bb_nmea_gll g;
	ASSERT_EQ(parse(bb_nmea_parse_gll, "$GPGLL,2638.1726,N,08011.3892,W,030129.000,A,A*47", &g), 0);
	EXPECT_NEAR(g.lat_deg, 26.63621, kDegTol);
	EXPECT_NEAR(g.lon_deg, -80.18982, kDegTol);
	EXPECT_EQ(g.time_ns, tod(3, 1, 29));
	EXPECT_EQ(g.status, 'A');
	EXPECT_EQ(g.mode, 'A');
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGll, VoidStatusAndMode)
{
	bb_nmea_gll g;
	ASSERT_EQ(parse(bb_nmea_parse_gll, "$GPGLL,2638.1726,N,08011.3892,W,030129.000,V,N", &g), 0);
	EXPECT_FALSE(g.valid);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	EXPECT_TRUE(std::isnan(g.lon_deg));
	EXPECT_EQ(g.status, 'V');
	EXPECT_EQ(g.time_ns, tod(3, 1, 29));
	ASSERT_EQ(parse(bb_nmea_parse_gll, "$GPGLL,2638.1726,N,08011.3892,W,030129.000,A,N", &g), 0);
	EXPECT_FALSE(g.valid);
	ASSERT_EQ(parse(bb_nmea_parse_gll, "$GPGLL,,,,,,V,N*64", &g), 0);
	EXPECT_FALSE(g.valid);
	EXPECT_EQ(g.time_ns, BB_NMEA_TIME_NONE);
}

TEST(NmeaVtg, PolarRxEveryField)
{
	bb_nmea_vtg v;
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,339.1,T,333.5,M,0.1,N,0.1,K,A*2D", &v), 0);
	EXPECT_FLOAT_EQ(v.cog_true_deg, 339.1f);
	EXPECT_FLOAT_EQ(v.cog_mag_deg, 333.5f);
	EXPECT_FLOAT_EQ(v.sog_m_s, (float)(0.1 * kKn));
	EXPECT_EQ(v.mode, 'A');
	EXPECT_TRUE(v.valid);
}

TEST(NmeaVtg, KilometresPerHourWhenKnotsEmpty)
{
	bb_nmea_vtg v;
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,,T,,M,,N,36.0,K,D", &v), 0);
	EXPECT_FLOAT_EQ(v.sog_m_s, 10.0f);
	EXPECT_TRUE(std::isnan(v.cog_true_deg));
	EXPECT_TRUE(std::isnan(v.cog_mag_deg));
	EXPECT_TRUE(v.valid);
	// NMEA 2.0 (no mode field): valid
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K", &v), 0);
	EXPECT_EQ(v.mode, '\0');
	EXPECT_TRUE(v.valid);
	EXPECT_FLOAT_EQ(v.sog_m_s, (float)(5.5 * kKn));
}

TEST(NmeaVtg, ModeNotValid)
{
	bb_nmea_vtg v;
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,,T,,M,,N,,K,N*2C", &v), 0);
	EXPECT_FALSE(v.valid);
	EXPECT_TRUE(std::isnan(v.sog_m_s));
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,N", &v), 0);
	EXPECT_FALSE(v.valid);
	EXPECT_TRUE(std::isnan(v.sog_m_s));
	EXPECT_TRUE(std::isnan(v.cog_true_deg));
	EXPECT_EQ(nulledBy("$GPVTG,054.7,M,034.4,M,005.5,N,010.2,K"), bit(2)); // course not true
	ASSERT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,054.7,T,034.4,M,-5.5,N,010.2,K", &v), 0);
	EXPECT_FLOAT_EQ(v.sog_m_s, (float)(10.2 / 3.6)); // the knots field nulled, km/h stands
	EXPECT_EQ(nulledBy("$GPVTG,054.7,T,034.4,M,-5.5,N,010.2,K"), bit(5));
	EXPECT_EQ(parse(bb_nmea_parse_vtg, "$GPVTG,054.7,005.5,010.2", &v), -EPROTO); // pre-2.0
}

// ---- GSA, GST, GNS, ZDA ------------------------------------------------------

TEST(NmeaGsa, SkytraqWithSystemId)
{
	bb_nmea_gsa g;
	ASSERT_EQ(parse(bb_nmea_parse_gsa, "$GNGSA,A,3,05,12,25,29,,,,,,,,,1.7,0.8,1.6,1*32", &g), 0);
	EXPECT_EQ(g.sel_mode, 'A');
	EXPECT_EQ(g.fix_type, 3);
	ASSERT_EQ(g.nsats, 4);
	EXPECT_EQ(g.sat_id[0], 5);
	EXPECT_EQ(g.sat_id[1], 12);
	EXPECT_EQ(g.sat_id[2], 25);
	EXPECT_EQ(g.sat_id[3], 29);
	EXPECT_EQ(g.sat_id[4], 0);
	EXPECT_FLOAT_EQ(g.pdop, 1.7f);
	EXPECT_FLOAT_EQ(g.hdop, 0.8f);
	EXPECT_FLOAT_EQ(g.vdop, 1.6f);
	EXPECT_EQ(g.system_id, 1);
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGsa, NoFixAndNoSystemId)
{
	bb_nmea_gsa g;
	ASSERT_EQ(parse(bb_nmea_parse_gsa, "$GPGSA,A,1,,,,,,,,,,,,,,,", &g), 0);
	EXPECT_EQ(g.fix_type, 1);
	EXPECT_EQ(g.nsats, 0);
	EXPECT_TRUE(std::isnan(g.pdop));
	EXPECT_TRUE(std::isnan(g.hdop));
	EXPECT_TRUE(std::isnan(g.vdop));
	EXPECT_EQ(g.system_id, BB_NMEA_INT_NONE);
	EXPECT_FALSE(g.valid);
	EXPECT_EQ(parse(bb_nmea_parse_gsa, "$GPGSA,A,4,,,,,,,,,,,,,,,", &g), -ERANGE);
	EXPECT_EQ(parse(bb_nmea_parse_gsa, "$GPGSA,A,0,,,,,,,,,,,,,,,", &g), -ERANGE);
	EXPECT_EQ(nulledBy("$GPGSA,X,3,,,,,,,,,,,,,,,"), bit(1));
	EXPECT_EQ(parse(bb_nmea_parse_gsa, "$GPGSA,A,4,,,,,,,,,,,,,,,", &g), -ERANGE); // the fix type is essential
}

TEST(NmeaGst, PolarRxEveryField)
{
	bb_nmea_gst g;
	ASSERT_EQ(parse(bb_nmea_parse_gst, "$GPGST,112257.00,0.387,317.719,3.872,1.791,317.563,10.659,"
					   "180.746*61", &g), 0);
	EXPECT_EQ(g.time_ns, tod(11, 22, 57));
	EXPECT_FLOAT_EQ(g.rms_m, 0.387f);
	EXPECT_FLOAT_EQ(g.major_m, 317.719f);
	EXPECT_FLOAT_EQ(g.minor_m, 3.872f);
	EXPECT_FLOAT_EQ(g.orient_deg, 1.791f);
	EXPECT_FLOAT_EQ(g.lat_sd_m, 317.563f);
	EXPECT_FLOAT_EQ(g.lon_sd_m, 10.659f);
	EXPECT_FLOAT_EQ(g.alt_sd_m, 180.746f);
	ASSERT_EQ(parse(bb_nmea_parse_gst, "$GPGST,112257.00,,,,,,,", &g), 0);
	EXPECT_TRUE(std::isnan(g.rms_m));
	EXPECT_TRUE(std::isnan(g.orient_deg));
	EXPECT_TRUE(std::isnan(g.alt_sd_m));
	EXPECT_EQ(nulledBy("$GPGST,112257.00,0.387,317.719,3.872,1.791,-1.0,10.659,180.746"), bit(6));
}

TEST(NmeaGns, PolarRxTwoConstellations)
{
	bb_nmea_gns g;
	ASSERT_EQ(parse(bb_nmea_parse_gns, "$GPGNS,112257.00,3844.24011,N,00908.43828,W,AN,03,10.5,,,,"
					   "*57", &g), 0);
	EXPECT_EQ(g.time_ns, tod(11, 22, 57));
	EXPECT_NEAR(g.lat_deg, 38.73733516666667, kDegTol);
	EXPECT_NEAR(g.lon_deg, -9.140638, kDegTol);
	EXPECT_STREQ(g.mode, "AN");
	EXPECT_EQ(g.nsats, 3);
	EXPECT_FLOAT_EQ(g.hdop, 10.5f);
	EXPECT_TRUE(std::isnan(g.alt_msl_m));
	EXPECT_TRUE(std::isnan(g.geoid_sep_m));
	EXPECT_TRUE(std::isnan(g.dgps_age_s));
	EXPECT_EQ(g.dgps_station, BB_NMEA_INT_NONE);
	EXPECT_EQ(g.nav_status, '\0');
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGns, Nmea41EveryField)
{
	// the example of gpsd's NMEA.html
	bb_nmea_gns g;
	ASSERT_EQ(parse(bb_nmea_parse_gns, "$GPGNS,224749.00,3333.4268304,N,11153.3538273,W,D,19,0.6,"
					   "406.110,-26.294,6.0,0138,S,*6A", &g), 0);
	EXPECT_EQ(g.time_ns, tod(22, 47, 49));
	EXPECT_NEAR(g.lat_deg, 33.55711384, kDegTol);
	EXPECT_NEAR(g.lon_deg, -111.889230455, kDegTol);
	EXPECT_STREQ(g.mode, "D");
	EXPECT_EQ(g.nsats, 19);
	EXPECT_FLOAT_EQ(g.hdop, 0.6f);
	EXPECT_FLOAT_EQ(g.alt_msl_m, 406.11f);
	EXPECT_FLOAT_EQ(g.geoid_sep_m, -26.294f);
	EXPECT_FLOAT_EQ(g.dgps_age_s, 6.0f);
	EXPECT_EQ(g.dgps_station, 138);
	EXPECT_EQ(g.nav_status, 'S');
	EXPECT_TRUE(g.valid);
}

TEST(NmeaGns, AllModesNotValid)
{
	bb_nmea_gns g;
	ASSERT_EQ(parse(bb_nmea_parse_gns, "$GNGNS,112257.00,3844.24011,N,00908.43828,W,NNN,00,,,,,",
			&g), 0);
	EXPECT_FALSE(g.valid);
	EXPECT_TRUE(std::isnan(g.lat_deg));
	EXPECT_STREQ(g.mode, "NNN");
	EXPECT_EQ(parse(bb_nmea_parse_gns, "$GNGNS,112257.00,3844.24011,N,00908.43828,W,AX,03,,,,,",
			&g), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_gns, "$GNGNS,112257.00,3844.24011,N,00908.43828,W,"
					   "AAAAAAAAA,03,,,,,", &g), -EPROTO);
}

TEST(NmeaZda, FireflyEveryField)
{
	bb_nmea_zda z;
	ASSERT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,005947.00,08,07,2010,+00,00*4E", &z), 0);
	EXPECT_EQ(z.time_ns, tod(0, 59, 47));
	EXPECT_EQ(z.date.day, 8);
	EXPECT_EQ(z.date.month, 7);
	EXPECT_EQ(z.date.year, 2010);
	EXPECT_TRUE(z.has_zone);
	EXPECT_EQ(z.zone_hours, 0);
	EXPECT_EQ(z.zone_minutes, 0);
	ASSERT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,201530.00,04,07,2002,-05,30", &z), 0);
	EXPECT_EQ(z.zone_hours, -5);
	EXPECT_EQ(z.zone_minutes, 30);
	ASSERT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,112257.00,22,03,2012,,*66", &z), 0);
	EXPECT_FALSE(z.has_zone);
	EXPECT_EQ(z.date.year, 2012);
	ASSERT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,,,,,,", &z), 0);
	EXPECT_EQ(z.time_ns, BB_NMEA_TIME_NONE);
	EXPECT_EQ(z.date.year, 0);
	EXPECT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,201530.00,04,,2002,,", &z), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,201530.00,04,07,02,,", &z), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,201530.00,04,13,2002,,", &z), -ERANGE);
	ASSERT_EQ(parse(bb_nmea_parse_zda, "$GPZDA,201530.00,04,07,2002,14,00", &z), 0);
	EXPECT_FALSE(z.has_zone); // zone 14 h does not exist: n/a, the date stands
	EXPECT_EQ(z.date.year, 2002);
	EXPECT_EQ(nulledBy("$GPZDA,201530.00,04,07,2002,14,00"), bit(5));
}

// ---- headings --------------------------------------------------------------

TEST(NmeaHdt, HemisphereAndEmpty)
{
	bb_nmea_hdt h;
	ASSERT_EQ(parse(bb_nmea_parse_hdt, "$GPHDT,274.07,T*03", &h), 0);
	EXPECT_FLOAT_EQ(h.heading_deg, 274.07f);
	ASSERT_EQ(parse(bb_nmea_parse_hdt, "$GPHDT,,T*1B", &h), 0);
	EXPECT_TRUE(std::isnan(h.heading_deg));
	ASSERT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,360.0,T", &h), 0);
	EXPECT_EQ(h.heading_deg, 0.0f);
	ASSERT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,360.4,T", &h), 0);   // within the tolerance
	EXPECT_NEAR(h.heading_deg, 0.4f, 1e-4);
	EXPECT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,360.6,T", &h), -ERANGE);
	EXPECT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,-0.1,T", &h), -ERANGE);
	EXPECT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,274.07,M", &h), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_hdt, "$HEHDT,274.07", &h), -EPROTO);
}

TEST(NmeaHdm, Magnetic)
{
	bb_nmea_hdm h;
	ASSERT_EQ(parse(bb_nmea_parse_hdm, "$HCHDM,238.5,M*25", &h), 0);
	EXPECT_FLOAT_EQ(h.heading_deg, 238.5f);
	EXPECT_EQ(parse(bb_nmea_parse_hdm, "$HCHDM,238.5,T", &h), -EPROTO);
}

TEST(NmeaHdg, EachSignFromItsOwnLetter)
{
	bb_nmea_hdg h;
	// gpsd's NMEA.html example: deviation 0.0 E, variation 12.6 W
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,98.3,0.0,E,12.6,W*57", &h), 0);
	EXPECT_FLOAT_EQ(h.sensor_heading_deg, 98.3f);
	EXPECT_EQ(h.deviation_deg, 0.0f);
	EXPECT_FLOAT_EQ(h.variation_deg, -12.6f);
	// deviation west, variation east
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,2.5,W,7.1,E", &h), 0);
	EXPECT_FLOAT_EQ(h.sensor_heading_deg, 101.1f);
	EXPECT_FLOAT_EQ(h.deviation_deg, -2.5f);
	EXPECT_FLOAT_EQ(h.variation_deg, 7.1f);
	// deviation east, variation west
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,2.5,E,7.1,W", &h), 0);
	EXPECT_FLOAT_EQ(h.deviation_deg, 2.5f);
	EXPECT_FLOAT_EQ(h.variation_deg, -7.1f);
	// both east, both west
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,2.5,E,7.1,E", &h), 0);
	EXPECT_FLOAT_EQ(h.deviation_deg, 2.5f);
	EXPECT_FLOAT_EQ(h.variation_deg, 7.1f);
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,2.5,W,7.1,W", &h), 0);
	EXPECT_FLOAT_EQ(h.deviation_deg, -2.5f);
	EXPECT_FLOAT_EQ(h.variation_deg, -7.1f);
	// deviation not available
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,,,7.1,W", &h), 0);
	EXPECT_TRUE(std::isnan(h.deviation_deg));
	EXPECT_FLOAT_EQ(h.variation_deg, -7.1f);
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,,,,,", &h), 0);
	EXPECT_TRUE(std::isnan(h.sensor_heading_deg));
	EXPECT_TRUE(std::isnan(h.deviation_deg));
	EXPECT_TRUE(std::isnan(h.variation_deg));
	// a value without its letter, a wrong letter, a signed magnitude
	EXPECT_EQ(nulledBy("$HCHDG,101.1,2.5,,7.1,W"), bit(2));
	EXPECT_EQ(nulledBy("$HCHDG,101.1,2.5,E,7.1,N"), bit(4));
	ASSERT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,101.1,-2.5,E,7.1,W", &h), 0);
	EXPECT_TRUE(std::isnan(h.deviation_deg)); // n/a, so true heading cannot be made
	EXPECT_FLOAT_EQ(h.variation_deg, -7.1f);
	EXPECT_EQ(nulledBy("$HCHDG,101.1,-2.5,E,7.1,W"), bit(2));
	EXPECT_EQ(nulledBy("$HCHDG,101.1,2.5,E,180.1,W"), bit(4));
	EXPECT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,361.1,2.5,E,18.1,W", &h), -ERANGE); // the heading is essential
	EXPECT_EQ(parse(bb_nmea_parse_hdg, "$HCHDG,400.0,2.5,E,7.1,W", &h), -ERANGE);
}

TEST(NmeaThs, SkytraqAndVoid)
{
	bb_nmea_ths t;
	ASSERT_EQ(parse(bb_nmea_parse_ths, "$GNTHS,244.28,A*11", &t), 0);
	EXPECT_FLOAT_EQ(t.heading_deg, 244.28f);
	EXPECT_EQ(t.mode, 'A');
	EXPECT_TRUE(t.valid);
	ASSERT_EQ(parse(bb_nmea_parse_ths, "$GNTHS,244.28,E", &t), 0);   // dead reckoning: usable
	EXPECT_TRUE(t.valid);
	ASSERT_EQ(parse(bb_nmea_parse_ths, "$GNTHS,244.28,V", &t), 0);
	EXPECT_FALSE(t.valid);
	EXPECT_EQ(t.mode, 'V');
	EXPECT_TRUE(std::isnan(t.heading_deg));
	ASSERT_EQ(parse(bb_nmea_parse_ths, "$GNTHS,,V", &t), 0);
	EXPECT_FALSE(t.valid);
	EXPECT_EQ(parse(bb_nmea_parse_ths, "$GNTHS,244.28,X", &t), -EPROTO);
}

TEST(NmeaRot, RateAndStatus)
{
	bb_nmea_rot r;
	ASSERT_EQ(parse(bb_nmea_parse_rot, "$HEROT,-0.3,A*05", &r), 0);
	EXPECT_FLOAT_EQ(r.rot_deg_min, -0.3f);
	EXPECT_EQ(r.status, 'A');
	EXPECT_TRUE(r.valid);
	ASSERT_EQ(parse(bb_nmea_parse_rot, "$HEROT,12.5,V", &r), 0);
	EXPECT_FALSE(r.valid);
	EXPECT_TRUE(std::isnan(r.rot_deg_min));
	EXPECT_EQ(r.status, 'V');
	ASSERT_EQ(parse(bb_nmea_parse_rot, "$HEROT,,A", &r), 0);
	EXPECT_FALSE(r.valid);
	EXPECT_EQ(parse(bb_nmea_parse_rot, "$HEROT,1500.0,A", &r), -ERANGE);
	EXPECT_EQ(parse(bb_nmea_parse_rot, "$HEROT,12.5,X", &r), -EPROTO);
}

TEST(NmeaVhw, EveryField)
{
	bb_nmea_vhw v;
	ASSERT_EQ(parse(bb_nmea_parse_vhw, "$IIVHW,245.1,T,245.9,M,000.01,N,000.02,K*55", &v), 0);
	EXPECT_FLOAT_EQ(v.heading_true_deg, 245.1f);
	EXPECT_FLOAT_EQ(v.heading_mag_deg, 245.9f);
	EXPECT_FLOAT_EQ(v.stw_m_s, (float)(0.01 * kKn));   // knots preferred over km/h
	ASSERT_EQ(parse(bb_nmea_parse_vhw, "$IIVHW,,T,,M,,N,18.0,K", &v), 0);
	EXPECT_TRUE(std::isnan(v.heading_true_deg));
	EXPECT_TRUE(std::isnan(v.heading_mag_deg));
	EXPECT_FLOAT_EQ(v.stw_m_s, 5.0f);
	EXPECT_EQ(nulledBy("$IIVHW,245.1,T,245.9,M,-1.0,N,,K"), bit(5));
	ASSERT_EQ(parse(bb_nmea_parse_vhw, "$IIVHW,245.1,T,245.9,T,1.0,N,,K", &v), 0);
	EXPECT_TRUE(std::isnan(v.heading_mag_deg)); // a magnetic heading marked true: n/a
	EXPECT_FLOAT_EQ(v.stw_m_s, (float)(1.0 * kKn));
	EXPECT_EQ(nulledBy("$IIVHW,245.1,T,245.9,T,1.0,N,,K"), bit(4));
}

// ---- dispatch --------------------------------------------------------------

TEST(NmeaDispatch, TypesAndTalkers)
{
	bb_nmea_message m;
	ASSERT_EQ(decode("$GNTHS,244.28,A*11", &m), 0);
	EXPECT_EQ(m.type, BB_NMEA_THS);
	EXPECT_EQ(m.reject, BB_NMEA_OK);
	EXPECT_STREQ(m.talker, "GN");
	EXPECT_FLOAT_EQ(m.ths.heading_deg, 244.28f);
	EXPECT_STREQ(bb_nmea_type_name(m.type), "THS");

	// any two-character talker of letters and digits: an ECDIS, a sounder,
	// a radar, a user-configured U0
	for (const char *t : {"GP", "GL", "GA", "GB", "BD", "GN", "GQ", "HE", "HC", "HN", "II",
			      "IN", "AI", "AB", "VW", "TI", "EC", "SD", "RA", "WI", "XX", "U0", "G1"}) {
		ASSERT_EQ(decode(std::string("$") + t + "HDT,274.07,T", &m), 0) << t;
		EXPECT_EQ(m.type, BB_NMEA_HDT);
		EXPECT_STREQ(m.talker, t);
	}
	for (const char *t : {"gp", "G-", "G ", "\x7f\x7f"}) {
		EXPECT_EQ(decode(std::string("$") + t + "HDT,274.07,T", &m), -ENOMSG) << t;
		EXPECT_EQ(m.reject, BB_NMEA_REJ_UNKNOWN_TALKER);
		EXPECT_EQ(m.type, BB_NMEA_NONE);
	}
}

TEST(NmeaDispatch, EveryRejectionReason)
{
	bb_nmea_message m;
	EXPECT_EQ(decode("$PGRME,15.0,M,45.0,M,25.0,M*1C", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_PROPRIETARY);
	EXPECT_STREQ(m.talker, "P");
	EXPECT_EQ(decode("$PSTI,030,003832.000,A", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_PROPRIETARY);
	EXPECT_EQ(decode("$GPGRS,003832.000,1,0.5,-0.3", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_UNKNOWN_SENTENCE);
	EXPECT_EQ(decode("!AIVDM,1,1,,A,13aEOK?P00PD2wVMdLDRhgvL289?,0", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_UNKNOWN_SENTENCE);
	EXPECT_STREQ(m.talker, "AI");
	EXPECT_EQ(decode("$GPGGAX,1", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_UNKNOWN_SENTENCE);
	EXPECT_EQ(decode("$", &m), -ENOMSG);
	EXPECT_EQ(decode("$GPGGA,123519,4807.038,N", &m), -EPROTO);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_MALFORMED);
	EXPECT_EQ(m.type, BB_NMEA_NONE);
	EXPECT_EQ(decode("$GPHDT,27x.0,T", &m), -EPROTO);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_MALFORMED);
	EXPECT_EQ(decode("$GPHDT,370.0,T", &m), -ERANGE);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_OUT_OF_RANGE);
	EXPECT_EQ(bb_nmea_parse(nullptr, 0, &m), -EINVAL);
}

TEST(NmeaDispatch, TextEndsAtChecksumOrLineEnd)
{
	bb_nmea_message m;
	ASSERT_EQ(decode("$GPHDT,274.07,T*03\r\n", &m), 0);
	EXPECT_FLOAT_EQ(m.hdt.heading_deg, 274.07f);
	std::string s = "$GPHDT,274.07,T,garbage";
	ASSERT_EQ(bb_nmea_parse(s.data(), 15, &m), 0);   // LEN bounds the read
	EXPECT_FLOAT_EQ(m.hdt.heading_deg, 274.07f);
}

// ---- time ------------------------------------------------------------------

TEST(NmeaTime, UtcFromDateAndTimeOfDay)
{
	bb_nmea_date d{2010, 7, 8};
	int64_t t = 0;
	ASSERT_EQ(bb_nmea_utc_ns(&d, tod(0, 59, 47, 250), &t), 0);
	EXPECT_EQ(t, 1278550787LL * 1000000000LL + 250000000LL);
	d = {2024, 2, 29};
	ASSERT_EQ(bb_nmea_utc_ns(&d, tod(23, 59, 59), &t), 0);
	EXPECT_EQ(t, 1709251199LL * 1000000000LL);
	d = {1970, 1, 1};
	ASSERT_EQ(bb_nmea_utc_ns(&d, 0, &t), 0);
	EXPECT_EQ(t, 0);
	d = {2023, 2, 29};
	EXPECT_EQ(bb_nmea_utc_ns(&d, 0, &t), -ERANGE);
	d = {2100, 2, 29};
	EXPECT_EQ(bb_nmea_utc_ns(&d, 0, &t), -ERANGE);
	d = {2000, 2, 29};
	EXPECT_EQ(bb_nmea_utc_ns(&d, 0, &t), 0);
	d = {2023, 4, 31};
	EXPECT_EQ(bb_nmea_utc_ns(&d, 0, &t), -ERANGE);
	d = {0, 0, 0};
	EXPECT_EQ(bb_nmea_utc_ns(&d, 0, &t), -EINVAL);
	d = {2010, 7, 8};
	EXPECT_EQ(bb_nmea_utc_ns(&d, BB_NMEA_TIME_NONE, &t), -EINVAL);
}

// ---- adapters to bb/sample.h -----------------------------------------------

TEST(NmeaToSample, MergeOneEpochIntoAFix)
{
	// GIVEN the GGA, RMC, GST of one epoch
	bb_gnss_fix fix;
	bb_nmea_message m;
	bb_nmea_gnss_fix_init(&fix, 5000000000ULL, 120000000ULL);
	EXPECT_EQ(fix.hdr.t_rx_ns, 5000000000ULL);
	EXPECT_EQ(fix.hdr.t_meas_ns, 4880000000ULL);
	EXPECT_EQ(fix.hdr.flags, BB_SAMPLE_TIME_EST);
	EXPECT_EQ(fix.t_utc_ns, BB_UTC_UNKNOWN);
	EXPECT_TRUE(std::isnan(fix.lat_deg));
	EXPECT_TRUE(std::isnan(fix.vel_ned_m_s[2]));
	EXPECT_EQ(fix.fix_quality, BB_GNSS_NO_FIX);

	ASSERT_EQ(decode("$GPGGA,003832.000,4404.1271062,N,12118.8438377,W,5,14,0.8,1127.630,M,"
			 "-20.300,M,1.000,0000*74", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	ASSERT_EQ(decode("$GNRMC,003832.000,A,4404.1271062,N,12118.8438377,W,010.0,090.0,290322,,,"
			 "F,V", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	ASSERT_EQ(decode("$GPGST,003832.000,0.387,3.0,2.0,1.791,3.0,4.0,5.0", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	// THEN every field of the shared sample is set, in SI units
	EXPECT_EQ(fix.hdr.flags, BB_SAMPLE_TIME_EST | BB_SAMPLE_VALID);
	EXPECT_EQ(fix.t_utc_ns, 1648514312LL * 1000000000LL);
	EXPECT_NEAR(fix.lat_deg, 44.06878510333333, kDegTol);
	EXPECT_NEAR(fix.lon_deg, -121.31406396166666, kDegTol);
	EXPECT_FLOAT_EQ(fix.alt_msl_m, 1127.63f);
	EXPECT_FLOAT_EQ(fix.geoid_sep_m, -20.3f);
	EXPECT_FLOAT_EQ(fix.sog_m_s, (float)(10.0 * kKn));
	EXPECT_FLOAT_EQ(fix.cog_rad, (float)(M_PI / 2));
	EXPECT_NEAR(fix.vel_ned_m_s[0], 0.0f, 1e-6);
	EXPECT_FLOAT_EQ(fix.vel_ned_m_s[1], (float)(10.0 * kKn));
	EXPECT_TRUE(std::isnan(fix.vel_ned_m_s[2]));
	EXPECT_FLOAT_EQ(fix.hacc_m, 5.0f);
	EXPECT_FLOAT_EQ(fix.vacc_m, 5.0f);
	EXPECT_FLOAT_EQ(fix.hdop, 0.8f);
	EXPECT_EQ(fix.fix_quality, BB_GNSS_RTK_FLOAT);   // from GGA, RMC does not override
	EXPECT_EQ(fix.nsats, 14);
}

TEST(NmeaToSample, VoidMessagesChangeNothing)
{
	bb_gnss_fix fix;
	bb_nmea_message m;
	bb_nmea_gnss_fix_init(&fix, 100, 200);
	EXPECT_EQ(fix.hdr.t_meas_ns, 0u);   // clamped, not wrapped
	ASSERT_EQ(decode("$GPGGA,123519,4807.038,N,01131.000,E,0,08,0.9,545.4,M,46.9,M,,", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	ASSERT_EQ(decode("$GPRMC,123519,V,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	EXPECT_EQ(fix.hdr.flags, BB_SAMPLE_TIME_EST);
	EXPECT_TRUE(std::isnan(fix.lat_deg));
	EXPECT_TRUE(std::isnan(fix.sog_m_s));
	EXPECT_EQ(fix.t_utc_ns, BB_UTC_UNKNOWN);
	// RMC alone gives the quality from its mode; VTG gives motion
	ASSERT_EQ(decode("$GPRMC,123519,A,4807.038,N,01131.000,E,,,230394,003.1,W,D", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	EXPECT_EQ(fix.fix_quality, BB_GNSS_DGNSS);
	EXPECT_TRUE(std::isnan(fix.sog_m_s));
	ASSERT_EQ(decode("$GPVTG,180.0,T,,M,2.0,N,,K,D", &m), 0);
	ASSERT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), 0);
	EXPECT_FLOAT_EQ(fix.sog_m_s, (float)(2.0 * kKn));
	EXPECT_FLOAT_EQ(fix.vel_ned_m_s[0], (float)(-2.0 * kKn));
	ASSERT_EQ(decode("$GPHDT,274.07,T", &m), 0);
	EXPECT_EQ(bb_nmea_gnss_fix_merge(&fix, &m), -ENOMSG);
}

TEST(NmeaToSample, Headings)
{
	bb_heading h;
	bb_nmea_message m;
	ASSERT_EQ(decode("$HCHDG,98.3,1.5,W,12.6,E", &m), 0);
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_EQ(h.hdr.t_rx_ns, 1000u);
	EXPECT_EQ(h.hdr.t_meas_ns, 990u);
	EXPECT_EQ(h.hdr.flags, BB_SAMPLE_TIME_EST | BB_SAMPLE_VALID);
	EXPECT_EQ(h.reference, BB_HEADING_MAGNETIC);
	EXPECT_FLOAT_EQ(h.heading_rad, (float)(98.3 * M_PI / 180));
	EXPECT_FLOAT_EQ(h.deviation_rad, (float)(-1.5 * M_PI / 180));
	EXPECT_FLOAT_EQ(h.variation_rad, (float)(12.6 * M_PI / 180));
	EXPECT_TRUE(std::isnan(h.rot_rad_s));

	ASSERT_EQ(decode("$GNTHS,244.28,A*11", &m), 0);
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_EQ(h.reference, BB_HEADING_TRUE);
	EXPECT_FLOAT_EQ(h.heading_rad, (float)(244.28 * M_PI / 180));
	EXPECT_TRUE(std::isnan(h.deviation_rad));
	EXPECT_TRUE(std::isnan(h.variation_rad));

	ASSERT_EQ(decode("$GNTHS,244.28,V", &m), 0);
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_EQ(h.hdr.flags, BB_SAMPLE_TIME_EST);   // not valid
	EXPECT_TRUE(std::isnan(h.heading_rad));

	ASSERT_EQ(decode("$HCHDM,238.5,M*25", &m), 0);
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_EQ(h.reference, BB_HEADING_MAGNETIC);
	EXPECT_FLOAT_EQ(h.heading_rad, (float)(238.5 * M_PI / 180));
	EXPECT_TRUE(std::isnan(h.deviation_rad));

	ASSERT_EQ(decode("$GPHDT,359.9999,T", &m), 0);
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_LT(h.heading_rad, (float)(2 * M_PI));
	EXPECT_EQ(h.reference, BB_HEADING_TRUE);

	ASSERT_EQ(decode("$HEROT,-0.3,A", &m), 0);
	EXPECT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), -ENOMSG);
	ASSERT_EQ(decode("$VWVHW,231.4,T,,M,10.05,N,18.61,K", &m), 0);
	EXPECT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), -ENOMSG); // a log's heading is not a heading sensor's
}

TEST(NmeaToSample, RateOfTurn)
{
	bb_rate_of_turn r;
	bb_nmea_message m;
	ASSERT_EQ(decode("$HEROT,-12.3,A", &m), 0);
	ASSERT_EQ(bb_nmea_rate_of_turn_from(&m, 1000, 10, &r), 0);
	EXPECT_EQ(r.hdr.t_meas_ns, 990u);
	EXPECT_EQ(r.hdr.flags, BB_SAMPLE_TIME_EST | BB_SAMPLE_VALID);
	EXPECT_FLOAT_EQ(r.rot_rad_s, (float)(-12.3 / 60 * M_PI / 180)); // to port
	ASSERT_EQ(decode("$HEROT,5.0,V", &m), 0);
	ASSERT_EQ(bb_nmea_rate_of_turn_from(&m, 1000, 10, &r), 0);
	EXPECT_EQ(r.hdr.flags, BB_SAMPLE_TIME_EST); // status V: not valid
	ASSERT_EQ(decode("$HEHDT,90.0,T", &m), 0);
	EXPECT_EQ(bb_nmea_rate_of_turn_from(&m, 1000, 10, &r), -ENOMSG);
}

TEST(NmeaToSample, WaterSpeed)
{
	bb_water_speed w;
	bb_nmea_message m;
	ASSERT_EQ(decode("$VWVHW,231.4,T,,M,10.05,N,18.61,K", &m), 0);
	ASSERT_EQ(bb_nmea_water_speed_from(&m, 1000, 10, &w), 0);
	EXPECT_EQ(w.hdr.t_rx_ns, 1000u);
	EXPECT_EQ(w.hdr.t_meas_ns, 990u);
	EXPECT_EQ(w.hdr.flags, BB_SAMPLE_TIME_EST | BB_SAMPLE_VALID);
	EXPECT_FLOAT_EQ(w.longitudinal_m_s, (float)(10.05 * kKn));
	EXPECT_TRUE(std::isnan(w.transverse_m_s));
	EXPECT_FLOAT_EQ(w.heading_true_rad, (float)(231.4 * M_PI / 180));

	// No speed in either unit: a sample, not valid.
	ASSERT_EQ(decode("$VWVHW,,T,,M,,N,,K", &m), 0);
	ASSERT_EQ(bb_nmea_water_speed_from(&m, 1000, 10, &w), 0);
	EXPECT_EQ(w.hdr.flags, BB_SAMPLE_TIME_EST);
	EXPECT_TRUE(std::isnan(w.heading_true_rad));

	ASSERT_EQ(decode("$GNTHS,244.28,A*11", &m), 0);
	EXPECT_EQ(bb_nmea_water_speed_from(&m, 1000, 10, &w), -ENOMSG);
	EXPECT_EQ(bb_nmea_water_speed_from(nullptr, 1000, 10, &w), -EINVAL);
}

// ---- JSON Lines ------------------------------------------------------------

TEST(NmeaJson, FixedFormat)
{
	bb_nmea_sentence s{};
	bb_nmea_message m;
	char buf[BB_NMEA_JSON_MAX];
	std::string text = "$HCHDG,98.3,0.0,E,12.6,W*57";
	s.text = text.c_str();
	s.len = text.size();
	s.start = '$';
	s.has_checksum = true;
	std::strcpy(s.address, "HCHDG");
	ASSERT_EQ(bb_nmea_decode(&s, &m), 0);
	int n = bb_nmea_format_json(&s, &m, buf, sizeof(buf));
	EXPECT_STREQ(buf, "{\"address\":\"HCHDG\",\"reject\":null,\"type\":\"HDG\",\"talker\":\"HC\","
			  "\"sensor_heading_deg\":98.300,\"deviation_deg\":0.000,"
			  "\"variation_deg\":-12.600}");
	EXPECT_EQ(n, (int)std::strlen(buf));
	EXPECT_EQ(bb_nmea_format_json(&s, &m, buf, 20), -ENOSPC);

	text = "$GPGGA,,,,,,0,,,,M,,M,,*66";
	s.text = text.c_str();
	s.len = text.size();
	std::strcpy(s.address, "GPGGA");
	ASSERT_EQ(bb_nmea_decode(&s, &m), 0);
	ASSERT_GT(bb_nmea_format_json(&s, &m, buf, sizeof(buf)), 0);
	EXPECT_STREQ(buf, "{\"address\":\"GPGGA\",\"reject\":null,\"type\":\"GGA\",\"talker\":\"GP\","
			  "\"time\":null,\"lat_deg\":null,\"lon_deg\":null,\"quality\":0,\"nsats\":null,"
			  "\"hdop\":null,\"alt_msl_m\":null,\"geoid_sep_m\":null,\"dgps_age_s\":null,"
			  "\"dgps_station\":null,\"valid\":false}");

	s.reject = BB_NMEA_REJ_TRUNCATED;
	text = "$GPGGA,030130";
	s.text = text.c_str();
	ASSERT_GT(bb_nmea_format_json(&s, nullptr, buf, sizeof(buf)), 0);
	EXPECT_STREQ(buf, "{\"address\":\"GPGGA\",\"reject\":\"truncated\",\"text\":\"$GPGGA,030130\"}");
}

// The JSON of BODY (without '$' and checksum) as a sentence of ADDRESS.
static std::string jsonOf(const std::string &body, const char *address)
{
	uint8_t cs = 0;
	for (char ch : body)
		cs ^= (uint8_t)ch;
	char tail[8];
	std::snprintf(tail, sizeof tail, "*%02X", cs);
	const std::string text = "$" + body + tail;
	bb_nmea_sentence s{};
	bb_nmea_message m;
	s.text = text.c_str();
	s.len = text.size();
	s.start = '$';
	s.has_checksum = true;
	std::strcpy(s.address, address);
	char buf[BB_NMEA_JSON_MAX];
	EXPECT_EQ(bb_nmea_decode(&s, &m), 0) << text;
	EXPECT_GT(bb_nmea_format_json(&s, &m, buf, sizeof(buf)), 0);
	return buf;
}

TEST(NmeaJson, DigitCountsAtEveryPowerOfTen)
{
	// Where an integer's digit count changes (9 -> 10, 99 -> 100), on
	// headings and on 1e-9 deg positions (11 -> 12 digits at 100 deg).
	const struct {
		const char *body, *address, *want;
	} cases[] = {
		{"HCHDG,0,,,,", "HCHDG", "\"sensor_heading_deg\":0.000"},
		{"HCHDG,9.999,,,,", "HCHDG", "\"sensor_heading_deg\":9.999"},
		{"HCHDG,10,,,,", "HCHDG", "\"sensor_heading_deg\":10.000"},
		{"HCHDG,99.999,,,,", "HCHDG", "\"sensor_heading_deg\":99.999"},
		{"HCHDG,100,,,,", "HCHDG", "\"sensor_heading_deg\":100.000"},
		{"HCHDG,359.999,,,,", "HCHDG", "\"sensor_heading_deg\":359.999"},
		{"GPGLL,4807.2254257,N,00959.99999994,E,000000.00,A,R", "GPGLL", "\"lon_deg\":9.999999999"},
		{"GPGLL,4807.2254257,N,01000.0000000,E,000000.00,A,R", "GPGLL", "\"lon_deg\":10.000000000"},
		{"GPGLL,4807.2254257,N,09959.99999994,W,000000.00,A,R", "GPGLL", "\"lon_deg\":-99.999999999"},
		{"GPGLL,4807.2254257,N,10000.0000000,W,000000.00,A,R", "GPGLL", "\"lon_deg\":-100.000000000"},
	};
	for (const auto &c : cases) {
		const std::string json = jsonOf(c.body, c.address);
		EXPECT_NE(json.find(c.want), std::string::npos) << json;
	}
}

// ---- motion sensors: PASHR, XDR, PHTRO ---------------------------------------

TEST(NmeaPashr, EveryFieldAndTheShortLayout)
{
	bb_nmea_pashr p;
	// OxTS RT (tests/data/nmea-gpsd/rst39.log)
	ASSERT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,204132.040,010.99,T,+00.41,-00.75,-00.84,0.151,0.088,0.569,1,0*0D", &p), 0);
	EXPECT_EQ(p.time_ns, tod(20, 41, 32, 40));
	EXPECT_FLOAT_EQ(p.heading_true_deg, 10.99f);
	EXPECT_FLOAT_EQ(p.roll_deg, 0.41f);
	EXPECT_FLOAT_EQ(p.pitch_deg, -0.75f);
	EXPECT_FLOAT_EQ(p.heave_m, -0.84f);
	EXPECT_FLOAT_EQ(p.sigma_roll_deg, 0.151f);
	EXPECT_FLOAT_EQ(p.sigma_pitch_deg, 0.088f);
	EXPECT_FLOAT_EQ(p.sigma_heading_deg, 0.569f);
	EXPECT_EQ(p.aiding, 1);
	EXPECT_EQ(p.imu_status, 0);
	// An older unit stops after the pitch; a unit without GNSS heading
	// leaves it empty.
	ASSERT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,,T,-2.50,1.25", &p), 0);
	EXPECT_TRUE(std::isnan(p.heading_true_deg));
	EXPECT_FLOAT_EQ(p.roll_deg, -2.5f);
	EXPECT_TRUE(std::isnan(p.heave_m));
	EXPECT_TRUE(std::isnan(p.sigma_roll_deg));
	EXPECT_EQ(p.aiding, BB_NMEA_INT_NONE);
}

TEST(NmeaPashr, AbsurdOrBrokenFieldsAreRejected)
{
	bb_nmea_pashr p;
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,10.0,T,181.0,1.0", &p), -ERANGE);   // roll
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,10.0,T,1.0,91.0", &p), -ERANGE);    // pitch
	EXPECT_EQ(nulledBy("$PASHR,120000.00,10.0,T,1.0,1.0,250.0"), bit(6)); // heave
	EXPECT_EQ(nulledBy("$PASHR,120000.00,10.0,T,1.0,1.0,0,-0.1"), bit(7)); // sigma
	EXPECT_EQ(nulledBy("$PASHR,120000.00,10.0,T,1.0,1.0,0,0.1,0.1,0.1,3"), bit(10)); // aiding
	ASSERT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,10.0,M,1.0,1.0", &p), 0);      // not true
	EXPECT_TRUE(std::isnan(p.heading_true_deg));
	EXPECT_FLOAT_EQ(p.roll_deg, 1.0f);
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,10.0,T,1.x,1.0", &p), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$PASHR,120000.00,10.0,T,1.0", &p), -EPROTO);          // too few
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$PASHX,120000.00,10.0,T,1.0,1.0", &p), -ENOMSG);
	EXPECT_EQ(parse(bb_nmea_parse_pashr, "$GPASHR,120000.00,10.0,T,1.0,1.0", &p), -ENOMSG);
	// Through the dispatcher: a proprietary sentence we decode, and one we do not.
	bb_nmea_message m;
	ASSERT_EQ(decode("$PASHR,120000.00,10.0,T,1.0,1.0", &m), 0);
	EXPECT_EQ(m.type, BB_NMEA_PASHR);
	EXPECT_STREQ(bb_nmea_type_name(m.type), "PASHR");
	EXPECT_STREQ(m.talker, "P");
	EXPECT_EQ(decode("$PGRME,15.0,M,45.0,M,25.0,M*1C", &m), -ENOMSG);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_PROPRIETARY);
	EXPECT_EQ(decode("$PASHR,120000.00,10.0,T,1.0,95.0", &m), -ERANGE);
	EXPECT_EQ(m.reject, BB_NMEA_REJ_OUT_OF_RANGE);
}

TEST(NmeaXdr, TransducersAndTheirLimits)
{
	bb_nmea_xdr x;
	// pypilot (tests/data/nmea-gpsd/pypilot.log)
	ASSERT_EQ(parse(bb_nmea_parse_xdr, "$APXDR,A,3.861,D,ROLL*65", &x), 0);
	ASSERT_EQ(x.n, 1);
	EXPECT_EQ(x.m[0].type, 'A');
	EXPECT_FLOAT_EQ(x.m[0].value, 3.861f);
	EXPECT_EQ(x.m[0].unit, 'D');
	EXPECT_STREQ(x.m[0].name, "ROLL");
	ASSERT_EQ(parse(bb_nmea_parse_xdr, "$IIXDR,C,19.5,C,AIRTEMP,A,-1.5,D,PTCH,P,1.013,B,BARO_WITH_A_LONG_NAME", &x), 0);
	ASSERT_EQ(x.n, 3);
	EXPECT_STREQ(x.m[2].name, "BARO_WITH_A"); // truncated to the struct's 11 characters
	EXPECT_FLOAT_EQ(x.m[1].value, -1.5f);
	EXPECT_EQ(parse(bb_nmea_parse_xdr, "$IIXDR,A,1.0,D", &x), -EPROTO);           // a partial quadruplet
	EXPECT_EQ(parse(bb_nmea_parse_xdr, "$IIXDR,A,1.0,D,ROLL,A", &x), -EPROTO);
	ASSERT_EQ(parse(bb_nmea_parse_xdr, "$IIXDR,A,1.x,D,ROLL,A,2.0,D,PTCH", &x), 0);
	EXPECT_TRUE(std::isnan(x.m[0].value)); // one bad value: that transducer n/a
	EXPECT_FLOAT_EQ(x.m[1].value, 2.0f);
	EXPECT_EQ(nulledBy("$IIXDR,A,1.x,D,ROLL,A,2.0,D,PTCH"), bit(2));
}

TEST(NmeaPhtro, SignLettersBecomeSigns)
{
	bb_nmea_phtro p;
	ASSERT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,1.25,M,2.50,T", &p), 0);
	EXPECT_FLOAT_EQ(p.pitch_deg, 1.25f);   // bow up
	EXPECT_FLOAT_EQ(p.roll_deg, 2.5f);     // port up: starboard down
	ASSERT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,1.25,P,2.50,B", &p), 0);
	EXPECT_FLOAT_EQ(p.pitch_deg, -1.25f);
	EXPECT_FLOAT_EQ(p.roll_deg, -2.5f);
	EXPECT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,1.25,,2.50,T", &p), -EPROTO);   // a magnitude without a sign
	EXPECT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,1.25,X,2.50,T", &p), -EPROTO);
	EXPECT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,-1.25,M,2.50,T", &p), -ERANGE); // signed and lettered
	EXPECT_EQ(parse(bb_nmea_parse_phtro, "$PHTRO,1.25,M,200.0,T", &p), -ERANGE);
}

TEST(NmeaToSample, AttitudeFromEachSentence)
{
	bb_attitude a;
	bb_nmea_message m;
	const float d2r = (float)(M_PI / 180);
	ASSERT_EQ(decode("$PASHR,204132.000,010.51,T,+00.39,-00.79,-00.84,0.151,0.075,0.555,1,0*03", &m), 0);
	ASSERT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), 0);
	EXPECT_EQ(a.hdr.t_meas_ns, 990u);
	EXPECT_EQ(a.hdr.flags, BB_SAMPLE_TIME_EST | BB_SAMPLE_VALID);
	EXPECT_FLOAT_EQ(a.roll_rad, 0.39f * d2r);
	EXPECT_FLOAT_EQ(a.pitch_rad, -0.79f * d2r);
	EXPECT_FLOAT_EQ(a.heave_m, -0.84f);
	EXPECT_FLOAT_EQ(a.sigma_roll_rad, 0.151f * d2r);
	EXPECT_EQ(a.aiding, 1);
	EXPECT_EQ(a.imu_status, 0);
	// Its heading is a heading sample's.
	bb_heading h;
	ASSERT_EQ(bb_nmea_heading_from(&m, 1000, 10, &h), 0);
	EXPECT_EQ(h.reference, BB_HEADING_TRUE);
	EXPECT_FLOAT_EQ(h.heading_rad, 10.51f * d2r);

	ASSERT_EQ(decode("$APXDR,A,0.135,D,PTCH*7C", &m), 0);
	ASSERT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), 0);
	EXPECT_FLOAT_EQ(a.pitch_rad, 0.135f * d2r);
	EXPECT_TRUE(std::isnan(a.roll_rad));
	EXPECT_EQ(a.aiding, BB_ATTITUDE_FLAG_UNKNOWN);
	ASSERT_EQ(decode("$IIXDR,C,19.5,C,AIRTEMP", &m), 0);
	EXPECT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), -ENOMSG);   // not an attitude
	ASSERT_EQ(decode("$IIXDR,A,5.0,R,ROLL", &m), 0);
	EXPECT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), -ENOMSG);   // not in degrees

	ASSERT_EQ(decode("$PHTRO,1.25,P,2.50,B", &m), 0);
	ASSERT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), 0);
	EXPECT_FLOAT_EQ(a.pitch_rad, -1.25f * d2r);
	EXPECT_FLOAT_EQ(a.roll_rad, -2.5f * d2r);
	EXPECT_TRUE(std::isnan(a.heave_m));

	ASSERT_EQ(decode("$HEHDT,90.0,T", &m), 0);
	EXPECT_EQ(bb_nmea_attitude_from(&m, 1000, 10, &a), -ENOMSG);
}

} // namespace
