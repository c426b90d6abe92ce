// SPDX-License-Identifier: MIT
// The per-frame chart query of chart_view.h and the cut of the lines to the
// range circle and the sector, in the index's local east/north plane about
// own ship.
#include <bb/pipeline/chart_view.h>

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace bb::pipeline {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// The local plane of ChartIndex (equirectangular at own ship's latitude).
struct Plane {
	chart::LatLon o;
	double m_lat = 0, m_lon = 0; // metres per degree
	explicit Plane(const chart::LatLon &from) : o(from)
	{
		m_lat = meridianRadius_m(from.lat_deg) * kDegToRad;
		m_lon = std::max(transverseRadius_m(from.lat_deg) * std::cos(from.lat_deg * kDegToRad), 1.0) * kDegToRad;
	}
	Eigen::Vector2d en(const chart::LatLon &p) const
	{
		double dlon = p.lon_deg - o.lon_deg;
		if (dlon > 180.0)
			dlon -= 360.0;
		else if (dlon < -180.0)
			dlon += 360.0;
		return {dlon * m_lon, (p.lat_deg - o.lat_deg) * m_lat};
	}
	overlay::OverlayGeoPoint geo(const Eigen::Vector2d &v) const
	{
		return {o.lat_deg + v.y() / m_lat, o.lon_deg + v.x() / m_lon};
	}
};

// The part [t0, t1] of a -> b inside the circle of radius r about the
// origin; false when none of it is.
bool clipToCircle(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double r, double *t0, double *t1)
{
	const Eigen::Vector2d e = b - a;
	const double A = e.squaredNorm(), B = 2 * a.dot(e), C = a.squaredNorm() - r * r;
	if (A == 0.0) {
		*t0 = 0, *t1 = 1;
		return C <= 0;
	}
	const double disc = B * B - 4 * A * C;
	if (disc < 0)
		return false;
	const double s = std::sqrt(disc);
	*t0 = std::max(0.0, (-B - s) / (2 * A));
	*t1 = std::min(1.0, (-B + s) / (2 * A));
	return *t0 <= *t1;
}

bool lineClass(const std::string &c, overlay::ChartLineKind *kind)
{
	if (c == "COALNE")
		*kind = overlay::ChartLineKind::kShoreline;
	else if (c == "SLCONS" || c == "PONTON")
		*kind = overlay::ChartLineKind::kStructure;
	else if (c == "BRIDGE")
		*kind = overlay::ChartLineKind::kBridge;
	else
		return false; // LNDARE's outline is the coastline again, and the cell's edge
	return true;
}

// The sector as two half-planes through own ship (east, north unit
// vectors of its edges): a segment with both ends outside one of them
// misses the sector (for a sector up to 180 deg wide, which is convex).
struct Wedge {
	bool full = true;
	Eigen::Vector2d lo, hi;
	explicit Wedge(const chart::Sector &s)
	{
		full = !(s.half_width_deg < 90.0);
		const double a = (s.centre_deg - s.half_width_deg) * kDegToRad, b = (s.centre_deg + s.half_width_deg) * kDegToRad;
		lo = {std::sin(a), std::cos(a)};
		hi = {std::sin(b), std::cos(b)};
	}
	static double cross(const Eigen::Vector2d &d, const Eigen::Vector2d &v) { return d.x() * v.y() - d.y() * v.x(); }
	// 1 m of tolerance: a segment along an edge stays.
	bool misses(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
	{
		return !full && ((cross(lo, a) > 1.0 && cross(lo, b) > 1.0) || (cross(hi, a) < -1.0 && cross(hi, b) < -1.0));
	}
};

void addLines(const chart::Shape &s, overlay::ChartLineKind kind, const Plane &pl, double range_m, const Wedge &wedge,
	      std::vector<overlay::OverlayChartLine> *lines)
{
	overlay::OverlayChartLine run;
	run.kind = kind;
	// A bridge at its vertical clearance when the chart gives it; every
	// other line at the waterline.
	run.height_m = kind == overlay::ChartLineKind::kBridge && s.height_source == chart::HeightSource::kVerclr &&
				       std::isfinite(s.height_m) && s.height_m > 0
			       ? s.height_m
			       : 0.0;
	const auto flush = [&] {
		if (run.points.size() >= 2)
			lines->push_back(run);
		run.points.clear();
	};
	for (const chart::GeometryPart &part : s.geometry.parts) {
		Eigen::Vector2d a = part.points.empty() ? Eigen::Vector2d::Zero() : pl.en(part.points[0]);
		for (size_t i = 0; i + 1 < part.points.size(); i++) {
			const Eigen::Vector2d b = pl.en(part.points[i + 1]);
			double t0, t1;
			if (wedge.misses(a, b) || !clipToCircle(a, b, range_m, &t0, &t1)) {
				flush();
			} else {
				if (t0 > 0.0)
					flush(); // it enters the circle here
				if (run.points.empty())
					run.points.push_back(pl.geo(a + t0 * (b - a)));
				run.points.push_back(pl.geo(a + t1 * (b - a)));
				if (t1 < 1.0)
					flush(); // and leaves it
			}
			a = b;
		}
		flush();
	}
}

} // namespace

chart::Sector cameraSector(const pose::PoseEstimate &pose, const CameraModel &cam)
{
	const Geodetic g = ecefToGeodetic(pose.p_e_ec_m);
	const Eigen::Vector3d z_n = rotationEcefFromNed(g.lat_deg, g.lon_deg).transpose() * pose.R_e_c.col(2);
	const double horiz = std::hypot(z_n.x(), z_n.y());
	const double half_px = std::max(cam.cx(), cam.width() - cam.cx());
	if (!(horiz > 0.1) || !(cam.fx() > 0) || !(half_px > 0))
		return {0.0, 180.0};
	const double half_deg = std::atan(half_px / cam.fx()) / kDegToRad + kChartSectorMargin_deg;
	return {rad2deg(wrapTwoPi(std::atan2(z_n.y(), z_n.x()))), std::min(half_deg, 180.0)};
}

int chartView(const chart::ChartSet &set, const chart::ChartIndex &index, const chart::LatLon &from, double range_m,
	      const chart::Sector &sector, bool brute_force, std::vector<chart::Hit> *hits,
	      std::vector<overlay::OverlayDanger> *dangers, std::vector<overlay::OverlayChartLine> *lines)
{
	dangers->clear();
	lines->clear();
	const int n = brute_force ? index.queryAll(from, range_m, sector, *hits) : index.query(from, range_m, sector, *hits);
	if (n < 0)
		return n;
	const Plane pl(from);
	const Wedge wedge(sector);
	for (const chart::Hit &h : *hits) {
		if (h.ref.cell >= set.cells.size())
			continue;
		const chart::Cell &cell = set.cells[h.ref.cell];
		if (h.ref.kind == chart::FeatureKind::kDanger && h.ref.index < cell.dangers.size()) {
			const chart::Danger &d = cell.dangers[h.ref.index];
			overlay::OverlayDanger o;
			o.id = 0x70000000u | ((h.ref.cell & 0xffu) << 20) | (h.ref.index & 0xfffffu);
			o.kind = d.id.object_class == "WRECKS"   ? overlay::DangerKind::kWreck
				 : d.id.object_class == "UWTROC" ? overlay::DangerKind::kRock
								 : overlay::DangerKind::kObstruction;
			// A line or area danger is marked at its point nearest own
			// ship: the one that matters to her.
			const double b = h.bearing_deg * kDegToRad;
			const overlay::OverlayGeoPoint p =
				d.geometry.kind == chart::GeometryKind::kPoint && !d.geometry.parts.empty() &&
						!d.geometry.parts[0].points.empty()
					? overlay::OverlayGeoPoint{d.geometry.parts[0].points[0].lat_deg,
								   d.geometry.parts[0].points[0].lon_deg}
					: pl.geo({h.range_m * std::sin(b), h.range_m * std::cos(b)});
			o.lat_deg = p.lat_deg;
			o.lon_deg = p.lon_deg;
			o.depth_m = d.valsou_m;
			o.watlev = d.watlev;
			o.range_m = h.range_m;
			dangers->push_back(o);
		} else if (h.ref.kind == chart::FeatureKind::kShape && h.ref.index < cell.shapes.size()) {
			const chart::Shape &s = cell.shapes[h.ref.index];
			overlay::ChartLineKind kind;
			if (s.geometry.kind != chart::GeometryKind::kPoint && lineClass(s.id.object_class, &kind))
				addLines(s, kind, pl, range_m, wedge, lines);
		}
	}
	std::stable_sort(dangers->begin(), dangers->end(),
			 [](const overlay::OverlayDanger &x, const overlay::OverlayDanger &y) { return x.range_m < y.range_m; });
	return n;
}

} // namespace bb::pipeline
