// SPDX-License-Identifier: MIT
// TargetTable::addAis(): merging AIS reports into ships and aids by identity
// (docs/NAV.md, "Merge rules").
#include <bb/nav/target_table.h>

#include <bb/core/frames.h>
#include <bb/nav/ageing.h>

#include "aid_match.h"

#include <cerrno>
#include <cmath>
#include <limits>

namespace bb::nav {

namespace {

constexpr uint32_t kNoAid = std::numeric_limits<uint32_t>::max();

double degFromRad(float a_rad)
{
	return std::isfinite(a_rad) ? rad2deg(wrapTwoPi(a_rad)) : NAN;
}

void mergeDimensions(Target &t, const bb_ais_report &r)
{
	if (std::isfinite(r.to_bow_m))
		t.to_bow_m = r.to_bow_m;
	if (std::isfinite(r.to_stern_m))
		t.to_stern_m = r.to_stern_m;
	if (std::isfinite(r.to_port_m))
		t.to_port_m = r.to_port_m;
	if (std::isfinite(r.to_starboard_m))
		t.to_starboard_m = r.to_starboard_m;
	t.length_m = t.to_bow_m + t.to_stern_m;        // NAN unless both known
	t.beam_m = t.to_port_m + t.to_starboard_m;
}

// Only what the report carries overwrites: type 24 sends the name and the
// rest in two parts, and type 19 repeats what type 5 may have said.
void mergeIdentity(Target &t, const bb_ais_report &r)
{
	if (r.name[0])
		t.name = r.name;
	if (r.callsign[0])
		t.callsign = r.callsign;
	if (r.ship_type)
		t.ship_type = r.ship_type;
	mergeDimensions(t, r);
}

Target newShip(uint32_t mmsi)
{
	Target t;
	t.id = mmsi;
	t.kind = TargetKind::kShip;
	t.sources = kSourceAis;
	t.mmsi = mmsi;
	return t;
}

} // namespace

int TargetTable::addAis(const bb_ais_report &r)
{
	if (r.kind != BB_AIS_POSITION && r.kind != BB_AIS_STATIC && r.kind != BB_AIS_AID_TO_NAV &&
	    r.kind != BB_AIS_SAR_AIRCRAFT) {
		counters_.ignored_reports++;
		return -ENOMSG;
	}
	if (r.mmsi == 0) {
		counters_.ignored_reports++;
		return -EINVAL;
	}
	counters_.ais_reports++;
	switch (r.kind) {
	case BB_AIS_POSITION:
	case BB_AIS_SAR_AIRCRAFT:
		return addPosition(r);
	case BB_AIS_STATIC:
		return addStatic(r);
	default:
		return addAid(r);
	}
}

int TargetTable::addPosition(const bb_ais_report &r)
{
	auto it = ships_.find(r.mmsi);
	if (it != ships_.end() && it->second.hasPosition() && r.hdr.t_meas_ns < it->second.last_report_ns) {
		// Two receivers or a replay can deliver out of order; the older
		// position must not move the ship back or refresh its age.
		counters_.out_of_order++;
		return 0;
	}
	if (!std::isfinite(r.lat_deg) || !std::isfinite(r.lon_deg)) {
		// Heard, but with no position: nothing to place or dead-reckon,
		// and it does not make the last position any younger.
		counters_.no_position++;
		if (it != ships_.end())
			mergeIdentity(it->second, r);
		return 0;
	}
	if (it == ships_.end())
		it = ships_.emplace(r.mmsi, newShip(r.mmsi)).first;

	Target &t = it->second;
	if (r.kind == BB_AIS_SAR_AIRCRAFT) {
		// A SAR aircraft: one MMSI, its own symbol and altitude, no
		// CPA with a ship (docs/NAV.md).
		t.kind = TargetKind::kAircraft;
		t.altitude_m = r.altitude_m;
	}
	t.lat_deg = r.lat_deg;
	t.lon_deg = r.lon_deg;
	// The motion is this report's: an unavailable SOG means the speed is
	// unknown now, not that the old one still holds.
	t.sog_m_s = r.sog_m_s;
	t.cog_deg = degFromRad(r.cog_rad);
	t.heading_deg = degFromRad(r.heading_rad);
	t.nav_status = r.nav_status;
	t.ais_class = aisClassOfMessage(r.msg_type);
	t.report_interval_s = nominalReportInterval_s(t.ais_class, t.sog_m_s, t.nav_status);
	t.last_report_ns = r.hdr.t_meas_ns;
	mergeIdentity(t, r); // type 19 carries name, type and dimensions
	return 0;
}

int TargetTable::addStatic(const bb_ais_report &r)
{
	auto it = ships_.find(r.mmsi);
	if (it == ships_.end())
		it = ships_.emplace(r.mmsi, newShip(r.mmsi)).first;
	Target &t = it->second;
	mergeIdentity(t, r);
	// A ship not yet placed ages from its static data (lost_after_s).
	if (!t.hasPosition() && r.hdr.t_meas_ns > t.last_report_ns)
		t.last_report_ns = r.hdr.t_meas_ns;
	return 0;
}

uint32_t TargetTable::matchCharted(const bb_ais_report &r) const
{
	const auto taken = [this](uint32_t id) {
		for (const auto &[mmsi, aid] : aid_by_mmsi_)
			if (aid == id)
				return true;
		return false;
	};

	const std::string name = detail::normalizedAidName(r.name);
	if (!name.empty())
		for (const auto &[id, a] : aids_)
			if (a.charted && !taken(id) && detail::normalizedAidName(a.t.name) == name)
				return id;

	uint32_t best = kNoAid;
	double best_m = params_.match_radius_m;
	for (const auto &[id, a] : aids_) {
		if (!a.charted || taken(id))
			continue;
		const double d_m = detail::horizontalDistance_m(a.chart_lat_deg, a.chart_lon_deg, r.lat_deg, r.lon_deg);
		if (d_m <= best_m) {
			best_m = d_m;
			best = id;
		}
	}
	return best;
}

int TargetTable::addAid(const bb_ais_report &r)
{
	uint32_t id;
	const auto known = aid_by_mmsi_.find(r.mmsi);
	if (known != aid_by_mmsi_.end()) {
		id = known->second;
	} else {
		// Identity is decided once, at the first report: an aid must not
		// jump between charted aids as its reported position wanders.
		id = matchCharted(r);
		if (id != kNoAid) {
			counters_.aids_matched++;
		} else {
			// Not on the chart: a new mark, a virtual one the chart does
			// not carry, or an aid out of place; the display says so.
			counters_.aids_uncharted++;
			id = next_aid_id_++;
			AidEntry e;
			e.t.id = id;
			e.t.kind = TargetKind::kAid;
			aids_.emplace(id, std::move(e));
		}
		aid_by_mmsi_[r.mmsi] = id;
	}

	AidEntry &a = aids_.at(id);
	if (a.ais_t_ns && r.hdr.t_meas_ns < a.ais_t_ns) {
		counters_.out_of_order++;
		return 0;
	}
	Target &t = a.t;
	t.sources |= kSourceAis;
	t.mmsi = r.mmsi;
	t.ais_aid_type = r.aid_type;
	t.virtual_aid = r.virtual_aid != 0;
	t.off_position = r.off_position != 0;
	t.ais_class = AisClass::kAton;
	t.report_interval_s = nominalReportInterval_s(AisClass::kAton, NAN, r.nav_status);
	t.last_report_ns = r.hdr.t_meas_ns;
	a.ais_t_ns = r.hdr.t_meas_ns;
	mergeDimensions(t, r);

	if (a.charted) {
		// The chart keeps the name, type and position; the AIS position is
		// kept beside it so the display can show both when they disagree.
		if (std::isfinite(r.lat_deg) && std::isfinite(r.lon_deg)) {
			t.ais_lat_deg = r.lat_deg;
			t.ais_lon_deg = r.lon_deg;
			const double d_m = detail::horizontalDistance_m(a.chart_lat_deg, a.chart_lon_deg, r.lat_deg,
									r.lon_deg);
			t.ais_offset_m = d_m;
			t.ais_position_disagrees = d_m > params_.match_radius_m;
		}
	} else {
		if (r.name[0])
			t.name = r.name;
		t.aid_type = detail::aidTypeFromAis(r.aid_type);
		if (std::isfinite(r.lat_deg) && std::isfinite(r.lon_deg)) {
			t.lat_deg = r.lat_deg;
			t.lon_deg = r.lon_deg;
		}
	}
	return 0;
}

} // namespace bb::nav
