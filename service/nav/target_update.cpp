// SPDX-License-Identifier: MIT
// TargetTable::update(): ageing (docs/NAV.md, "Ageing") and the quantities
// relative to own ship ("Own-ship relative quantities").
#include <bb/nav/target_table.h>

#include <bb/core/geodesy.h>
#include <bb/nav/ageing.h>
#include <bb/nav/cpa.h>

#include <cmath>
#include <optional>

namespace bb::nav {

namespace {

bool validLatLon(double lat_deg, double lon_deg)
{
	return std::isfinite(lat_deg) && std::isfinite(lon_deg) && std::fabs(lat_deg) <= 90.0 &&
	       std::fabs(lon_deg) <= 180.0;
}

// Seconds from a report to T_NS, signed: a report newer than T_NS is
// dead-reckoned backwards rather than left at a position from the future.
double signedDt_s(uint64_t t_report_ns, uint64_t t_ns)
{
	return t_ns >= t_report_ns ? (double)(t_ns - t_report_ns) * 1e-9 : -(double)(t_report_ns - t_ns) * 1e-9;
}

void clearRelative(Target &t)
{
	t.dr_lat_deg = t.lat_deg;
	t.dr_lon_deg = t.lon_deg;
	t.range_m = t.bearing_deg = t.cpa_m = t.tcpa_s = NAN;
}

// The frame everything is resolved in: the local tangent plane (ENU) at
// own ship. Within ~20 NM the horizontal error of this flat-earth model is
// well under a metre in range (R sin(s/R) vs s) and the meridian
// convergence rotates a target's velocity by < 1 deg (docs/NAV.md).
struct OwnFrame {
	WorldFrame frame;
	Eigen::Vector2d v_en_m_s;
};

// Dead-reckon T to T_NS (ships; aids do not move) and fill the relative
// quantities. Without OWN, only the dead-reckoned position is set.
void relate(Target &t, const std::optional<OwnFrame> &own, uint64_t t_ns)
{
	clearRelative(t);
	if (!t.hasPosition())
		return;
	const bool moves = t.kind != TargetKind::kAid;
	const Eigen::Vector2d v_en_m_s = moves ? velocityFromSogCog_en_m_s(t.sog_m_s, t.cog_deg) : Eigen::Vector2d::Zero();
	const double dt_s = signedDt_s(t.last_report_ns, t_ns);

	// Without own ship the dead reckoning is done in the plane at the
	// target itself, so the renderer still gets a current position.
	const WorldFrame &frame = own ? own->frame : WorldFrame(Geodetic{t.lat_deg, t.lon_deg, 0.0});
	Eigen::Vector3d p_w_m = frame.worldFromGeodetic(Geodetic{t.lat_deg, t.lon_deg, 0.0});
	if (v_en_m_s.allFinite()) {
		p_w_m.x() += v_en_m_s.x() * dt_s;
		p_w_m.y() += v_en_m_s.y() * dt_s;
		const Geodetic g = frame.geodeticFromWorld(p_w_m);
		t.dr_lat_deg = g.lat_deg;
		t.dr_lon_deg = g.lon_deg;
	}
	if (!own)
		return;

	const Eigen::Vector2d p_rel_en_m(p_w_m.x(), p_w_m.y());
	t.range_m = p_rel_en_m.norm();
	t.bearing_deg = trueBearing_deg(p_rel_en_m);
	if (t.kind == TargetKind::kAircraft)
		return; // no CPA with an aircraft: it passes over, it does not collide
	const Approach a = closestApproach(p_rel_en_m, v_en_m_s - own->v_en_m_s); // NAN if either is unknown
	t.cpa_m = a.cpa_m;
	t.tcpa_s = a.tcpa_s;
}

} // namespace

// Radar targets: a radar reports every antenna turn (2-3 s), so five
// missed turns make one stale and a minute of silence lost (docs/NAV.md).
constexpr double kRadarStaleAfter_s = 15.0;
constexpr double kRadarLostAfter_s = 60.0;

// Returns true when the aid is to be removed (an AIS-only aid that is lost).
bool TargetTable::ageAid(AidEntry &a, uint64_t t_ns)
{
	Target &t = a.t;
	if (a.ais_t_ns == 0) {
		t.ais_stale = false;
		t.stale = !a.charted; // an AIS-only aid always has AIS data; defensive
		return false;
	}
	const double age_s = reportAge_s(a.ais_t_ns, t_ns);
	if (age_s > lostAfter_s(t.report_interval_s, params_)) {
		if (!a.charted)
			return true;
		// The chart still knows the aid: drop only what AIS said. The
		// MMSI stays matched, so a returning aid merges again.
		t.sources &= ~kSourceAis;
		t.mmsi = 0;
		t.ais_aid_type = 0;
		t.virtual_aid = t.off_position = t.ais_position_disagrees = false;
		t.ais_lat_deg = t.ais_lon_deg = t.ais_offset_m = NAN;
		t.ais_class = AisClass::kNone;
		t.report_interval_s = NAN;
		t.last_report_ns = 0;
		t.ais_stale = t.stale = false;
		a.ais_t_ns = 0;
		counters_.targets_lost++;
		return false;
	}
	t.ais_stale = age_s > staleAfter_s(t.report_interval_s, params_);
	t.stale = t.ais_stale && !a.charted;
	return false;
}

// Returns true when the ship is lost and is to be removed.
bool TargetTable::ageShip(Target &s, uint64_t t_ns)
{
	const double age_s = reportAge_s(s.last_report_ns, t_ns);
	if (age_s > lostAfter_s(s.report_interval_s, params_))
		return true;
	s.ais_stale = s.stale = age_s > staleAfter_s(s.report_interval_s, params_);
	return false;
}

int TargetTable::update(const OwnShip &own, uint64_t t_ns)
{
	std::optional<OwnFrame> frame;
	if (validLatLon(own.lat_deg, own.lon_deg))
		frame = OwnFrame{WorldFrame(Geodetic{own.lat_deg, own.lon_deg, 0.0}),
				 Eigen::Vector2d(own.vel_east_m_s, own.vel_north_m_s)};

	int removed = 0;
	for (auto it = aids_.begin(); it != aids_.end();) {
		if (ageAid(it->second, t_ns)) {
			aid_by_mmsi_.erase(it->second.t.mmsi);
			it = aids_.erase(it);
			removed++;
			counters_.targets_lost++;
			continue;
		}
		relate(it->second.t, frame, t_ns);
		++it;
	}
	for (auto it = ships_.begin(); it != ships_.end();) {
		if (ageShip(it->second, t_ns)) {
			selected_.erase(it->first);
			it = ships_.erase(it);
			removed++;
			counters_.targets_lost++;
			continue;
		}
		relate(it->second, frame, t_ns);
		++it;
	}
	for (auto it = radar_.begin(); it != radar_.end();) {
		Target &r = it->second;
		const double age_s = reportAge_s(r.last_report_ns, t_ns);
		if (age_s > kRadarLostAfter_s) {
			it = radar_.erase(it);
			removed++;
			counters_.targets_lost++;
			continue;
		}
		r.stale = age_s > kRadarStaleAfter_s;
		relate(r, frame, t_ns);
		++it;
	}
	associateRadar();
	return removed;
}

} // namespace bb::nav
