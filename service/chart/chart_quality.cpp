// SPDX-License-Identifier: MIT
// M_QUAL areas and point-in-polygon (chart_quality.h).
#include <bb/chart/chart_quality.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace bb::chart {

namespace {

// Even-odd crossing test of one closed ring (first vertex repeated last or
// not: the closing edge is tested either way).
bool crossesOdd(const std::vector<LatLon> &ring, double lat, double lon)
{
	bool odd = false;
	const size_t n = ring.size();
	for (size_t i = 0, j = n - 1; i < n; j = i++) {
		const LatLon &a = ring[i], &b = ring[j];
		if ((a.lat_deg > lat) != (b.lat_deg > lat)) {
			const double x = a.lon_deg + (lat - a.lat_deg) * (b.lon_deg - a.lon_deg) / (b.lat_deg - a.lat_deg);
			if (lon < x)
				odd = !odd;
		}
	}
	return odd;
}

} // namespace

void ChartQuality::build(const ChartSet &set)
{
	cells_.clear();
	areas_.clear();
	for (size_t c = 0; c < set.cells.size(); c++) {
		const Cell &cell = set.cells[c];
		cells_.push_back(cell.meta);
		for (const QualityArea &q : cell.quality) {
			if (q.geometry.kind != GeometryKind::kArea)
				continue;
			Area a;
			a.cell = int(c);
			a.catzoc = q.catzoc;
			a.lat_min = a.lon_min = INFINITY;
			a.lat_max = a.lon_max = -INFINITY;
			for (const GeometryPart &p : q.geometry.parts) {
				if (p.points.size() < 3)
					continue;
				for (const LatLon &v : p.points) {
					a.lat_min = std::min(a.lat_min, v.lat_deg), a.lat_max = std::max(a.lat_max, v.lat_deg);
					a.lon_min = std::min(a.lon_min, v.lon_deg), a.lon_max = std::max(a.lon_max, v.lon_deg);
				}
				a.rings.push_back(p.points);
			}
			if (!a.rings.empty())
				areas_.push_back(std::move(a));
		}
	}
}

QualityHit ChartQuality::at(double lat_deg, double lon_deg) const
{
	QualityHit best;
	if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg))
		return best;
	// The compilation scale ranks cells; 0 (not charted) ranks last.
	auto scale = [this](int c) {
		const int s = cells_[c].compilation_scale;
		return s > 0 ? s : INT32_MAX;
	};
	for (const Area &a : areas_) {
		if (lat_deg < a.lat_min || lat_deg > a.lat_max || lon_deg < a.lon_min || lon_deg > a.lon_max)
			continue;
		if (best.cell >= 0 && (best.cell == a.cell || scale(a.cell) >= scale(best.cell)))
			continue;
		bool odd = false;
		for (const std::vector<LatLon> &r : a.rings)
			if (crossesOdd(r, lat_deg, lon_deg))
				odd = !odd;
		if (odd)
			best = {a.cell, a.catzoc};
	}
	return best;
}

std::string catzocText(int catzoc)
{
	switch (catzoc) {
	case 1: return "A1";
	case 2: return "A2";
	case 3: return "B";
	case 4: return "C";
	case 5: return "D";
	case 6: return "U";
	default: return "";
	}
}

std::string cellName(const CellMetadata &meta)
{
	std::string n = meta.dsnm;
	if (n.empty()) {
		n = meta.path;
		const size_t slash = n.find_last_of('/');
		if (slash != std::string::npos)
			n = n.substr(slash + 1);
	}
	const size_t dot = n.find('.');
	return dot == std::string::npos ? n : n.substr(0, dot);
}

std::string isoDate(const std::string &d)
{
	if (d.size() != 8 || !std::all_of(d.begin(), d.end(), [](unsigned char c) { return std::isdigit(c); }))
		return d;
	return d.substr(0, 4) + "-" + d.substr(4, 2) + "-" + d.substr(6, 2);
}

} // namespace bb::chart
