// SPDX-License-Identifier: MIT
// An ECDIS on NMEA 0183: the route it has loaded (WPL for each waypoint,
// then RTE) and the leg it steers (RMB). Distances in a plane tangent at
// own ship: the legs it reports on are a few kilometres, where the plane
// is centimetres from the ellipsoid.
#include <bb/sim/nmea_encode.h>
#include <bb/sim/talkers.h>

#include <bb/core/frames.h>

#include <cmath>

namespace bb::sim {

namespace {

// @p north and east of @o, metres.
Eigen::Vector2d northEast(const Geodetic &o, const Geodetic &p)
{
	return {deg2rad(p.lat_deg - o.lat_deg) * meridianRadius_m(o.lat_deg),
		deg2rad(p.lon_deg - o.lon_deg) * transverseRadius_m(o.lat_deg) * std::cos(deg2rad(o.lat_deg))};
}

} // namespace

EcdisTalker::EcdisTalker(const EcdisSpec &spec, std::vector<Geodetic> waypoints)
	: spec_(spec), wps_(std::move(waypoints))
{
}

std::string EcdisTalker::routeSentences() const
{
	std::string out;
	for (size_t i = 0; i < wps_.size(); i++)
		encodeWpl(wps_[i].lat_deg, wps_[i].lon_deg, waypointId(i), spec_.talker, out);
	// Ids a sentence: "$ECRTE,n,n,c,<id>" then ",WPnnn" each, within 82.
	const size_t head = 14 + spec_.route_id.size(), per = 6;
	const size_t fit = std::max<size_t>(1, (79 - 3 - head) / per);
	const int total = (int)((wps_.size() + fit - 1) / fit);
	for (int n = 0; n < total; n++) {
		std::vector<std::string> ids;
		for (size_t i = (size_t)n * fit; i < std::min(wps_.size(), (size_t)(n + 1) * fit); i++)
			ids.push_back(waypointId(i));
		encodeRte(total, n + 1, false, spec_.route_id, ids, spec_.talker, out);
	}
	return out;
}

std::string EcdisTalker::rmb(const Geodetic &own, const Eigen::Vector2d &v_ne_m_s)
{
	if (wps_.size() < 2)
		return "";
	// Past the perpendicular at the leg's end: the next leg.
	while (leg_ + 2 < wps_.size()) {
		const Eigen::Vector2d a = northEast(own, wps_[leg_]), b = northEast(own, wps_[leg_ + 1]);
		if ((b - a).dot(-b) < 0) // own ship (the origin) is not yet abeam of b
			break;
		leg_++;
	}
	const Eigen::Vector2d a = northEast(own, wps_[leg_]), b = northEast(own, wps_[leg_ + 1]);
	const Eigen::Vector2d d = (b - a).normalized();
	RmbFields f;
	// Own ship is at the origin: its offset from the track, > 0 to starboard.
	const Eigen::Vector2d p = -a;
	f.xte_m = d.x() * p.y() - d.y() * p.x();
	const std::string origin = waypointId(leg_), dest = waypointId(leg_ + 1);
	f.origin_id = origin;
	f.dest_id = dest;
	f.dest_lat_deg = wps_[leg_ + 1].lat_deg;
	f.dest_lon_deg = wps_[leg_ + 1].lon_deg;
	f.range_m = b.norm();
	f.bearing_deg = rad2deg(wrapTwoPi(std::atan2(b.y(), b.x())));
	f.closing_m_s = f.range_m > 0 ? v_ne_m_s.dot(b) / f.range_m : 0;
	f.arrived = (b - a).dot(-b) >= 0;
	std::string out;
	encodeRmb(f, spec_.talker, out);
	return out;
}

} // namespace bb::sim
