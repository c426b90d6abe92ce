// SPDX-License-Identifier: MIT
// The uniform lat/lon grid of chart_index.h and the exact range-and-sector
// test of one point or segment.
#include <bb/chart/chart_index.h>

#include <bb/core/geodesy.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace bb::chart {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMaxGridCells = 4e6;
// Filed (cell, item) pairs: a damaged chart's degree-long segments must not
// take gigabytes; the grid coarsens instead.
constexpr double kMaxFiled = 16e6;

double wrap360(double deg)
{
	double d = std::fmod(deg, 360.0);
	return d < 0 ? d + 360.0 : d;
}

struct Vec {
	double x = 0, y = 0; // east, north (m)
};

double cross(Vec a, Vec b)
{
	return a.x * b.y - a.y * b.x;
}

// Parameter t along o->o+d where it meets segment p->q, if it does.
bool raySegment(Vec d, Vec p, Vec q, double &t)
{
	const Vec e{q.x - p.x, q.y - p.y};
	const double den = cross(d, e);
	if (den == 0.0)
		return false;
	t = cross(p, e) / den;
	const double u = cross(p, d) / den;
	return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

// A feature's segments are consecutive items (and consecutive in a grid
// cell): a hit of the same feature as the last one replaces it when
// nearer instead of being added, so that a coastline's hundred segments
// in range leave one hit to sort, not a hundred (the sort after is the
// same, and dominated the query on a real harbour cell).
void keepNearest(const Hit &h, std::vector<Hit> &hits)
{
	if (!hits.empty() && hits.back().ref == h.ref) {
		if (h.range_m < hits.back().range_m)
			hits.back() = h;
		return;
	}
	hits.push_back(h);
}

} // namespace

struct ChartIndex::Frame {
	LatLon from;
	double m_per_deg_lat = 0, m_per_deg_lon = 0;
	double range_m = 0, range2_m2 = 0;
	bool full = true;
	Vec centre;            // unit vector of the sector's centre bearing
	double cos_half = -1;  // cos(half width)
	Vec ray_lo, ray_hi;    // the sector's edges, range_m long

	Vec project(const LatLon &p) const
	{
		double dlon = p.lon_deg - from.lon_deg;
		if (dlon > 180.0)
			dlon -= 360.0;
		else if (dlon < -180.0)
			dlon += 360.0;
		return {dlon * m_per_deg_lon, (p.lat_deg - from.lat_deg) * m_per_deg_lat};
	}
	// Inside the sector: the angle to the centre is at most the half
	// width, i.e. v . c >= |v| cos(half) (no atan2 per item; the small
	// tolerance keeps the points computed on an edge inside).
	bool inSector(Vec v, double r) const
	{
		return full || r == 0.0 || v.x * centre.x + v.y * centre.y >= r * cos_half - 1e-9 * r;
	}
	// A candidate point: keep it as the nearest if it is inside.
	void offer(Vec v, double &best_r, Vec &best) const
	{
		const double r2 = v.x * v.x + v.y * v.y;
		if (r2 > range2_m2)
			return;
		const double r = std::sqrt(r2);
		if (r < best_r && inSector(v, r)) {
			best_r = r;
			best = v;
		}
	}
};

void ChartIndex::addGeometry(FeatureKind kind, uint32_t cell, uint32_t index, const Geometry &g)
{
	const FeatureRef ref{kind, cell, index};
	for (const GeometryPart &p : g.parts) {
		if (p.points.size() == 1 || g.kind == GeometryKind::kPoint) {
			for (const LatLon &ll : p.points)
				items_.push_back({ref, ll, ll});
			continue;
		}
		for (size_t i = 0; i + 1 < p.points.size(); i++)
			items_.push_back({ref, p.points[i], p.points[i + 1]});
	}
}

int ChartIndex::build(const ChartSet &set, double cell_deg)
{
	if (!std::isfinite(cell_deg) || cell_deg <= 0.0)
		return -EINVAL;
	items_.clear();
	for (uint32_t c = 0; c < set.cells.size(); c++) {
		const Cell &cell = set.cells[c];
		for (uint32_t i = 0; i < cell.aids.size(); i++)
			items_.push_back({{FeatureKind::kAid, c, i}, cell.aids[i].position, cell.aids[i].position});
		for (uint32_t i = 0; i < cell.dangers.size(); i++)
			addGeometry(FeatureKind::kDanger, c, i, cell.dangers[i].geometry);
		for (uint32_t i = 0; i < cell.shapes.size(); i++)
			addGeometry(FeatureKind::kShape, c, i, cell.shapes[i].geometry);
	}

	double lat_lo = 90, lat_hi = -90, lon_lo = 180, lon_hi = -180;
	for (const Item &it : items_) {
		lat_lo = std::min({lat_lo, it.a.lat_deg, it.b.lat_deg});
		lat_hi = std::max({lat_hi, it.a.lat_deg, it.b.lat_deg});
		lon_lo = std::min({lon_lo, it.a.lon_deg, it.b.lon_deg});
		lon_hi = std::max({lon_hi, it.a.lon_deg, it.b.lon_deg});
	}
	if (items_.empty())
		lat_lo = lat_hi = lon_lo = lon_hi = 0;
	const auto filed = [this](double deg) {
		double n = 0;
		for (const Item &it : items_)
			n += (std::floor(std::fabs(it.a.lat_deg - it.b.lat_deg) / deg) + 2) *
			     (std::floor(std::fabs(it.a.lon_deg - it.b.lon_deg) / deg) + 2);
		return n;
	};
	// (A point is filed once; the bound counts 4 per item, so the limit is
	// at least that: only long segments make the grid coarsen.)
	const double max_filed = std::max(kMaxFiled, 4.0 * double(items_.size()));
	while (cell_deg < 360.0 &&
	       ((std::floor((lat_hi - lat_lo) / cell_deg) + 1) * (std::floor((lon_hi - lon_lo) / cell_deg) + 1) >
			kMaxGridCells ||
		filed(cell_deg) > max_filed))
		cell_deg *= 2;
	cell_deg_ = cell_deg;
	lat0_deg_ = lat_lo;
	lon0_deg_ = lon_lo;
	rows_ = int32_t(std::floor((lat_hi - lat_lo) / cell_deg)) + 1;
	cols_ = int32_t(std::floor((lon_hi - lon_lo) / cell_deg)) + 1;

	// Counting sort of (cell, item) pairs into the CSR arrays.
	const auto cellRange = [this](const Item &it, int32_t &r0, int32_t &r1, int32_t &c0, int32_t &c1) {
		r0 = int32_t((std::min(it.a.lat_deg, it.b.lat_deg) - lat0_deg_) / cell_deg_);
		r1 = int32_t((std::max(it.a.lat_deg, it.b.lat_deg) - lat0_deg_) / cell_deg_);
		c0 = int32_t((std::min(it.a.lon_deg, it.b.lon_deg) - lon0_deg_) / cell_deg_);
		c1 = int32_t((std::max(it.a.lon_deg, it.b.lon_deg) - lon0_deg_) / cell_deg_);
		r1 = std::min(r1, rows_ - 1);
		c1 = std::min(c1, cols_ - 1);
	};
	cell_start_.assign(size_t(rows_) * size_t(cols_) + 1, 0);
	for (Item &it : items_) {
		int32_t r0, r1, c0, c1;
		cellRange(it, r0, r1, c0, c1);
		it.row0 = r0;
		it.col0 = c0;
		for (int32_t r = r0; r <= r1; r++)
			for (int32_t c = c0; c <= c1; c++)
				cell_start_[size_t(r) * cols_ + c + 1]++;
	}
	for (size_t i = 1; i < cell_start_.size(); i++)
		cell_start_[i] += cell_start_[i - 1];
	cell_items_.assign(cell_start_.back(), 0);
	std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
	for (uint32_t i = 0; i < items_.size(); i++) {
		int32_t r0, r1, c0, c1;
		cellRange(items_[i], r0, r1, c0, c1);
		for (int32_t r = r0; r <= r1; r++)
			for (int32_t c = c0; c <= c1; c++)
				cell_items_[fill[size_t(r) * cols_ + c]++] = i;
	}
	return 0;
}

bool ChartIndex::test(const Item &it, const Frame &f, Hit &hit) const
{
	double best_r = INFINITY;
	Vec best;
	const Vec a = f.project(it.a);
	if (it.a.lat_deg == it.b.lat_deg && it.a.lon_deg == it.b.lon_deg) {
		f.offer(a, best_r, best);
	} else {
		const Vec b = f.project(it.b);
		// The segment's point nearest the observer; beyond range, all of it is.
		const Vec e{b.x - a.x, b.y - a.y};
		const double len2 = e.x * e.x + e.y * e.y;
		const double t = len2 > 0 ? std::clamp(-(a.x * e.x + a.y * e.y) / len2, 0.0, 1.0) : 0.0;
		const Vec near{a.x + t * e.x, a.y + t * e.y};
		if (near.x * near.x + near.y * near.y > f.range2_m2)
			return false;
		// The nearest point of the segment inside range and sector is an
		// endpoint, a crossing of a sector edge, or that nearest point
		// (|p| is convex along the segment).
		f.offer(near, best_r, best);
		f.offer(a, best_r, best);
		f.offer(b, best_r, best);
		if (!f.full) {
			for (const Vec &ray : {f.ray_lo, f.ray_hi}) {
				double s = 0;
				if (raySegment(ray, a, b, s))
					f.offer({ray.x * s, ray.y * s}, best_r, best);
			}
		}
	}
	if (!std::isfinite(best_r))
		return false;
	hit.range_m = best_r;
	hit.bearing_deg = best_r == 0.0 ? 0.0 : wrap360(std::atan2(best.x, best.y) / kDegToRad);
	return true;
}

template <typename Visit>
int ChartIndex::run(const LatLon &from, double range_m, const Sector &sector, std::vector<Hit> &out, Visit visit) const
{
	out.clear();
	if (!std::isfinite(from.lat_deg) || !std::isfinite(from.lon_deg) || std::fabs(from.lat_deg) > 90.0 ||
	    std::fabs(from.lon_deg) > 180.0 || !std::isfinite(range_m) || range_m < 0.0 ||
	    !std::isfinite(sector.centre_deg) || !std::isfinite(sector.half_width_deg))
		return -EINVAL;
	Frame f;
	f.from = from;
	f.m_per_deg_lat = meridianRadius_m(from.lat_deg) * kDegToRad;
	f.m_per_deg_lon = std::max(transverseRadius_m(from.lat_deg) * std::cos(from.lat_deg * kDegToRad), 1.0) *
			  kDegToRad;
	f.range_m = range_m;
	f.range2_m2 = range_m * range_m;
	f.full = sector.half_width_deg >= 180.0;
	const double centre = wrap360(sector.centre_deg) * kDegToRad;
	const double half = std::clamp(sector.half_width_deg, 0.0, 180.0) * kDegToRad;
	f.centre = {std::sin(centre), std::cos(centre)};
	f.cos_half = std::cos(half);
	f.ray_lo = {range_m * std::sin(centre - half), range_m * std::cos(centre - half)};
	f.ray_hi = {range_m * std::sin(centre + half), range_m * std::cos(centre + half)};
	visit(f, out);
	// One hit per feature: its nearest.
	std::sort(out.begin(), out.end(), [](const Hit &x, const Hit &y) {
		return x.ref == y.ref ? x.range_m < y.range_m : x.ref < y.ref;
	});
	out.erase(std::unique(out.begin(), out.end(), [](const Hit &x, const Hit &y) { return x.ref == y.ref; }),
		  out.end());
	return int(out.size());
}

int ChartIndex::query(const LatLon &from, double range_m, const Sector &sector, std::vector<Hit> &out) const
{
	return run(from, range_m, sector, out, [this, range_m](const Frame &f, std::vector<Hit> &hits) {
		if (items_.empty())
			return;
		// The sector's bounding box in metres: the observer, the edges'
		// ends, and the arc's extreme points north/east/south/west
		// when the sector holds them.
		Vec lo{0, 0}, hi{0, 0};
		const auto grow = [&lo, &hi](Vec v) {
			lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
			hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
		};
		grow(f.ray_lo);
		grow(f.ray_hi);
		for (const Vec &axis : {Vec{0, range_m}, Vec{range_m, 0}, Vec{0, -range_m}, Vec{-range_m, 0}})
			if (f.inSector(axis, range_m))
				grow(axis);
		const double dlon_max = 360.0;
		const auto clampRow = [this](double v) { return int32_t(std::clamp(v, -1.0, double(rows_))); };
		const auto clampCol = [this](double v) { return int32_t(std::clamp(v, -1.0, double(cols_))); };
		const double lat_lo = f.from.lat_deg + lo.y / f.m_per_deg_lat, lat_hi = f.from.lat_deg + hi.y / f.m_per_deg_lat;
		const double lon_lo = f.from.lon_deg + std::max(lo.x / f.m_per_deg_lon, -dlon_max);
		const double lon_hi = f.from.lon_deg + std::min(hi.x / f.m_per_deg_lon, dlon_max);
		const int32_t r0 = std::max(clampRow(std::floor((lat_lo - lat0_deg_) / cell_deg_)), 0);
		const int32_t r1 = std::min(clampRow(std::floor((lat_hi - lat0_deg_) / cell_deg_)), rows_ - 1);
		const int32_t c0 = std::max(clampCol(std::floor((lon_lo - lon0_deg_) / cell_deg_)), 0);
		const int32_t c1 = std::min(clampCol(std::floor((lon_hi - lon0_deg_) / cell_deg_)), cols_ - 1);
		for (int32_t r = r0; r <= r1; r++)
			for (int32_t c = c0; c <= c1; c++)
				for (uint32_t k = cell_start_[size_t(r) * cols_ + c]; k < cell_start_[size_t(r) * cols_ + c + 1]; k++) {
					const Item &it = items_[cell_items_[k]];
					// An item in several cells is tested in the first one
					// this query visits.
					if (std::max(it.row0, r0) != r || std::max(it.col0, c0) != c)
						continue;
					Hit h;
					if (test(it, f, h)) {
						h.ref = it.ref;
						keepNearest(h, hits);
					}
				}
	});
}

int ChartIndex::queryAll(const LatLon &from, double range_m, const Sector &sector, std::vector<Hit> &out) const
{
	return run(from, range_m, sector, out, [this](const Frame &f, std::vector<Hit> &hits) {
		for (const Item &it : items_) {
			Hit h;
			if (test(it, f, h)) {
				h.ref = it.ref;
				keepNearest(h, hits);
			}
		}
	});
}

} // namespace bb::chart
