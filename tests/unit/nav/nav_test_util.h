// SPDX-License-Identifier: MIT
// Builders for AIS reports, charted aids and positions in the nav tests.
#pragma once

#include <bb/config/config_types.h>
#include <bb/core/geodesy.h>
#include <bb/nav/ageing.h>
#include <bb/nav/target_table.h>
#include <bb/sample.h>

#include <cmath>
#include <cstring>
#include <string>

namespace bb::nav::test {

constexpr uint64_t kSec_ns = 1000000000ull;
constexpr uint64_t kT0_ns = 1000 * kSec_ns; // an arbitrary start on CLOCK_MONOTONIC

// Own ship sits here in most tests (the Solent).
constexpr double kLat0_deg = 50.75;
constexpr double kLon0_deg = -1.10;

// The WGS-84 point EAST_M, NORTH_M from (LAT, LON) in its tangent plane.
inline Geodetic offset(double east_m, double north_m, double lat_deg = kLat0_deg, double lon_deg = kLon0_deg)
{
	const WorldFrame f(Geodetic{lat_deg, lon_deg, 0.0});
	Geodetic g = f.geodeticFromWorld(Eigen::Vector3d(east_m, north_m, 0.0));
	g.h_m = 0.0;
	return g;
}

// A report with every field "not available", as bb_ais_report_fill leaves it.
inline bb_ais_report blankReport(uint8_t kind, uint8_t msg_type, uint32_t mmsi, uint64_t t_ns)
{
	bb_ais_report r;
	std::memset(&r, 0, sizeof(r));
	r.hdr.t_meas_ns = r.hdr.t_rx_ns = t_ns;
	r.hdr.flags = BB_SAMPLE_VALID | BB_SAMPLE_TIME_EST;
	r.mmsi = mmsi;
	r.msg_type = msg_type;
	r.kind = kind;
	r.nav_status = 15;
	r.lat_deg = r.lon_deg = NAN;
	r.sog_m_s = r.cog_rad = r.heading_rad = r.rot_rad_s = NAN;
	r.to_bow_m = r.to_stern_m = r.to_port_m = r.to_starboard_m = NAN;
	return r;
}

inline bb_ais_report position(uint32_t mmsi, uint64_t t_ns, const Geodetic &g, double sog_kn, double cog_deg,
			      uint8_t msg_type = 1, uint8_t nav_status = 0)
{
	bb_ais_report r = blankReport(BB_AIS_POSITION, msg_type, mmsi, t_ns);
	r.lat_deg = g.lat_deg;
	r.lon_deg = g.lon_deg;
	r.sog_m_s = (float)(sog_kn * kKnot_m_s);
	r.cog_rad = (float)(cog_deg * M_PI / 180.0);
	r.nav_status = msg_type == 18 || msg_type == 19 ? 15 : nav_status;
	return r;
}

inline bb_ais_report aid(uint32_t mmsi, uint64_t t_ns, const Geodetic &g, const char *name, uint8_t aid_type = 0)
{
	bb_ais_report r = blankReport(BB_AIS_AID_TO_NAV, 21, mmsi, t_ns);
	r.lat_deg = g.lat_deg;
	r.lon_deg = g.lon_deg;
	r.aid_type = aid_type;
	std::strncpy(r.name, name, sizeof(r.name) - 1);
	return r;
}

inline ChartedAid charted(const std::string &name, const Geodetic &g, AidType type = AidType::kLateralPort,
			  double height_m = 3.0)
{
	ChartedAid a;
	a.name = name;
	a.lat_deg = g.lat_deg;
	a.lon_deg = g.lon_deg;
	a.type = type;
	a.region = IalaRegion::kA;
	a.height_m = height_m;
	return a;
}

inline OwnShip ownAt(const Geodetic &g, double v_north_m_s = 0.0, double v_east_m_s = 0.0)
{
	OwnShip o;
	o.lat_deg = g.lat_deg;
	o.lon_deg = g.lon_deg;
	o.vel_north_m_s = v_north_m_s;
	o.vel_east_m_s = v_east_m_s;
	return o;
}

inline OwnShip ownAtOrigin(double v_north_m_s = 0.0, double v_east_m_s = 0.0)
{
	return ownAt(Geodetic{kLat0_deg, kLon0_deg, 0.0}, v_north_m_s, v_east_m_s);
}

} // namespace bb::nav::test
