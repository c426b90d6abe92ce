// SPDX-License-Identifier: MIT
// TargetTable: set-up, queries, selection and the display choice. Merging
// is in target_merge.cpp, ageing and relative motion in target_update.cpp.
#include <bb/nav/target_table.h>

#include <cerrno>
#include <cmath>

namespace bb::nav {

namespace {

bool validParams(const NavDisplayParams &p)
{
	const double v[] = {p.ais_max_range_m, p.cpa_caution_m, p.tcpa_caution_s,
			    p.match_radius_m,  p.stale_factor,  p.lost_after_s};
	for (double x : v)
		if (!std::isfinite(x) || x < 0.0)
			return false;
	return p.stale_factor > 0.0;
}

bool validLatLon(double lat_deg, double lon_deg)
{
	return std::isfinite(lat_deg) && std::isfinite(lon_deg) && std::fabs(lat_deg) <= 90.0 &&
	       std::fabs(lon_deg) <= 180.0;
}

} // namespace

int TargetTable::init(const std::vector<ChartedAid> &aids, const NavDisplayParams &params)
{
	aids_.clear();
	ships_.clear();
	radar_.clear();
	aid_by_mmsi_.clear();
	selected_.clear();
	next_aid_id_ = 0;
	counters_ = {};
	if (!validParams(params))
		return -EINVAL;
	for (const ChartedAid &c : aids)
		if (!validLatLon(c.lat_deg, c.lon_deg))
			return -EINVAL;

	params_ = params;
	for (const ChartedAid &c : aids) {
		AidEntry e;
		e.charted = true;
		e.chart_lat_deg = c.lat_deg;
		e.chart_lon_deg = c.lon_deg;
		Target &t = e.t;
		t.id = next_aid_id_++;
		t.kind = TargetKind::kAid;
		t.sources = kSourceCharted;
		t.name = c.name;
		t.aid_type = c.type;
		t.region = c.region;
		t.lat_deg = c.lat_deg;
		t.lon_deg = c.lon_deg;
		t.height_m = c.height_m;
		t.light = c.light;
		t.light_sectors = c.light_sectors;
		aids_.emplace(t.id, std::move(e));
	}
	return 0;
}

std::vector<Target> TargetTable::targets() const
{
	std::vector<Target> out;
	out.reserve(aids_.size() + ships_.size());
	for (const auto &[id, a] : aids_)
		out.push_back(a.t);
	for (const auto &[mmsi, s] : ships_)
		out.push_back(s);
	for (const auto &[number, r] : radar_)
		out.push_back(r);
	return out;
}

std::vector<DisplayItem> TargetTable::displayList() const
{
	const auto reasonsFor = [this](const Target &t, bool charted) -> uint32_t {
		if (!t.hasPosition())
			return 0;
		if (charted)
			return kShowCharted;
		uint32_t r = 0;
		// NAN range (own position unknown) is never "in range".
		if (t.range_m <= params_.ais_max_range_m)
			r |= kShowInRange;
		if (t.kind == TargetKind::kShip && isSelected(t.mmsi))
			r |= kShowSelected;
		if (t.cpa_m < params_.cpa_caution_m && t.tcpa_s <= params_.tcpa_caution_s)
			r |= kShowCaution;
		return r;
	};

	std::vector<DisplayItem> out;
	for (const auto &[id, a] : aids_)
		if (const uint32_t r = reasonsFor(a.t, a.charted))
			out.push_back({a.t, r});
	for (const auto &[mmsi, s] : ships_)
		if (const uint32_t r = reasonsFor(s, false))
			out.push_back({s, r});
	// A radar target that is an AIS ship is drawn as the ship (kSourceRadar
	// on it), not twice.
	for (const auto &[number, t] : radar_)
		if (t.radar_ship_mmsi == 0)
			if (const uint32_t r = reasonsFor(t, false))
				out.push_back({t, r});
	return out;
}

const Target *TargetTable::findShip(uint32_t mmsi) const
{
	const auto it = ships_.find(mmsi);
	return it == ships_.end() ? nullptr : &it->second;
}

const Target *TargetTable::findAid(uint32_t id) const
{
	const auto it = aids_.find(id);
	return it == aids_.end() ? nullptr : &it->second.t;
}

int TargetTable::select(uint32_t mmsi)
{
	if (!ships_.count(mmsi))
		return -ENOENT;
	selected_.insert(mmsi);
	return 0;
}

void TargetTable::deselect(uint32_t mmsi)
{
	selected_.erase(mmsi);
}

void TargetTable::clearSelection()
{
	selected_.clear();
}

} // namespace bb::nav
