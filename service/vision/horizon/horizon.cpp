// SPDX-License-Identifier: MIT
#include <bb/vision/horizon.h>

#include "horizon_edges.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace bb::vision {

using detail::EdgePoint;
using detail::StripBand;
using Eigen::Vector3d;

double horizonDip_rad(double h_m, double r_m, double k)
{
	if (!(h_m > 0) || !(r_m > 0) || !(k < 1))
		return 0;
	const double re = r_m / (1 - k);
	return std::acos(re / (re + h_m));
}

namespace {

// An edge point as the fit sees it: its ray and the ray's change per pixel
// down the image (to turn a ray-space residual into pixels).
struct Ray {
	Vector3d r, dr_dv;
	double u_px;
};

struct Line {
	Vector3d d{0, 1, 0};
	std::vector<int> inliers; // indices into the rays
	double rms_px = 0;
};

// Vertical pixel residual of ray i from the cone (positive: below it).
double residualPx(const Vector3d &d, const Ray &r, double s)
{
	const double g = d.dot(r.dr_dv);
	return g > 1e-12 ? (d.dot(r.r) - s) / g : 1e9;
}

// Of the two unit vectors d with d . r1 = d . r2 = s (mirror images in the
// plane of r1 and r2), the one closer to down_hint. False when the pair is
// degenerate (parallel rays, or too far apart for the dip).
bool downFromPair(const Vector3d &r1, const Vector3d &r2, double s, const Vector3d &down_hint, Vector3d *d)
{
	const double c12 = r1.dot(r2);
	const Vector3d n = r1.cross(r2);
	const double nn = n.squaredNorm();
	if (nn < 1e-8)
		return false;
	const Vector3d m = s / (1 + c12) * (r1 + r2);
	const double c2 = (1 - m.squaredNorm()) / nn;
	if (c2 < 0)
		return false;
	const Vector3d a = m + std::sqrt(c2) * n, b = m - std::sqrt(c2) * n;
	*d = a.dot(down_hint) >= b.dot(down_hint) ? a : b;
	return true;
}

void gate(const std::vector<Ray> &rays, double s, double gate_px, Line *line)
{
	line->inliers.clear();
	double ss = 0;
	for (size_t i = 0; i < rays.size(); i++) {
		const double e = residualPx(line->d, rays[i], s);
		if (std::abs(e) <= gate_px) {
			line->inliers.push_back((int)i);
			ss += e * e;
		}
	}
	line->rms_px = line->inliers.empty() ? 0 : std::sqrt(ss / line->inliers.size());
}

// Tangent basis at d.
void tangents(const Vector3d &d, Vector3d *e1, Vector3d *e2)
{
	*e1 = (Vector3d::UnitZ() - d.z() * d);
	if (e1->norm() < 1e-6)
		*e1 = Vector3d::UnitX() - d.x() * d;
	e1->normalize();
	*e2 = d.cross(*e1);
}

// Gauss-Newton on the inliers' pixel residuals, re-gating each round. Returns
// the normal matrix J^T J (px^-2 per rad^2) at the solution.
Eigen::Matrix2d refine(const std::vector<Ray> &rays, double s, double gate_px, Line *line)
{
	Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
	for (int it = 0; it < 6; it++) {
		gate(rays, s, gate_px, line);
		if (line->inliers.size() < 3)
			break;
		Vector3d e1, e2;
		tangents(line->d, &e1, &e2);
		jtj.setZero();
		Eigen::Vector2d jte = Eigen::Vector2d::Zero();
		for (int i : line->inliers) {
			const double g = line->d.dot(rays[i].dr_dv);
			const Eigen::Vector2d j(e1.dot(rays[i].r) / g, e2.dot(rays[i].r) / g);
			jtj += j * j.transpose();
			jte += j * residualPx(line->d, rays[i], s);
		}
		if (std::abs(jtj.determinant()) < 1e-30)
			break;
		const Eigen::Vector2d delta = -jtj.ldlt().solve(jte);
		line->d = (line->d + delta(0) * e1 + delta(1) * e2).normalized();
		if (delta.norm() < 1e-9)
			break;
	}
	gate(rays, s, gate_px, line);
	return jtj;
}

// Refines on the subset `idx` of the rays only (a copy: it may be line->inliers).
Eigen::Matrix2d refineOn(const std::vector<Ray> &rays, std::vector<int> idx, double s, double gate_px,
			 Line *line)
{
	std::vector<Ray> sub;
	for (int k : idx)
		sub.push_back(rays[k]);
	const Eigen::Matrix2d jtj = refine(sub, s, gate_px, line);
	for (int &k : line->inliers)
		k = idx[k];
	return jtj;
}

// A line through two parallel pieces (a shore top beside the horizon, a
// step of a few pixels) fits both within the gate by tilting: its
// residuals then jump where one piece ends. Split the inliers (in order
// across the image) where neighbours' residuals differ by more than
// jump_px, refit on the widest piece and gate again, until no jump is left.
void splitAtJumps(const std::vector<Ray> &rays, double s, const HorizonParams &p, Line *line)
{
	for (int round = 0; round < 4 && line->inliers.size() >= 3; round++) {
		std::vector<int> in = line->inliers;
		std::sort(in.begin(), in.end(), [&](int a, int b) { return rays[a].u_px < rays[b].u_px; });
		std::vector<int> best, cur{in[0]};
		auto span = [&](const std::vector<int> &v) { return rays[v.back()].u_px - rays[v.front()].u_px; };
		double prev = residualPx(line->d, rays[in[0]], s);
		bool split = false;
		for (size_t i = 1; i <= in.size(); i++) {
			const double e = i < in.size() ? residualPx(line->d, rays[in[i]], s) : 0;
			if (i == in.size() || std::abs(e - prev) > p.jump_px) {
				if (best.empty() || span(cur) > span(best))
					best = cur;
				split |= i < in.size();
				cur.clear();
			}
			if (i < in.size())
				cur.push_back(in[i]);
			prev = e;
		}
		if (!split || best.size() < 3)
			return;
		refineOn(rays, best, s, p.gate_px, line);
		gate(rays, s, p.gate_px, line);
	}
}

// Minimal xorshift: a fixed sequence for a fixed seed.
struct Rng {
	uint32_t x;
	uint32_t next()
	{
		x ^= x << 13;
		x ^= x >> 17;
		x ^= x << 5;
		return x;
	}
};

// RANSAC over the rays not yet taken, refined on its inliers.
Line ransac(const std::vector<Ray> &rays, const std::vector<bool> &taken, double s, const HorizonParams &p,
	    const Vector3d &down_hint, double max_tilt_rad, int width_px)
{
	std::vector<int> idx;
	for (size_t i = 0; i < rays.size(); i++)
		if (!taken[i])
			idx.push_back((int)i);
	Line best;
	if (idx.size() < 2)
		return best;
	Rng rng{p.ransac_seed * 2654435761u + 1};
	const double min_du = 0.15 * width_px;
	// MSAC: the truncated squared residual, so that a line tilted through
	// two parallel pieces (a shore top and the horizon beside it) does not
	// beat either piece by counting points at the edge of the gate.
	const double g2 = p.gate_px * p.gate_px;
	double best_cost = g2 * idx.size();
	bool any = false;
	for (int it = 0; it < p.ransac_iterations; it++) {
		const int i = idx[rng.next() % idx.size()], j = idx[rng.next() % idx.size()];
		if (std::abs(rays[i].u_px - rays[j].u_px) < min_du)
			continue;
		Line cand;
		if (!downFromPair(rays[i].r, rays[j].r, s, down_hint, &cand.d))
			continue;
		if (std::acos(std::clamp(cand.d.dot(down_hint), -1.0, 1.0)) > max_tilt_rad)
			continue;
		double cost = 0;
		for (int k : idx) {
			const double e = residualPx(cand.d, rays[k], s);
			cost += std::min(e * e, g2);
		}
		if (cost < best_cost) {
			best_cost = cost;
			best = cand;
			any = true;
		}
	}
	if (!any)
		return best;
	refineOn(rays, idx, s, p.gate_px, &best);
	splitAtJumps(rays, s, p, &best);
	// Gating over every ray may have taken some already taken.
	std::vector<int> free_in;
	for (int k : best.inliers)
		if (!taken[k])
			free_in.push_back(k);
	best.inliers = free_in;
	return best;
}

double spanFrac(const std::vector<Ray> &rays, const Line &l, int width_px)
{
	if (l.inliers.empty())
		return 0;
	double lo = 1e9, hi = -1e9;
	for (int i : l.inliers) {
		lo = std::min(lo, rays[i].u_px);
		hi = std::max(hi, rays[i].u_px);
	}
	return (hi - lo) / width_px;
}

bool paramsOk(const HorizonParams &p)
{
	return p.earth_radius_m > 1e5 && p.earth_radius_m < 1e8 && p.refraction_k > -1 && p.refraction_k < 0.9 &&
	       p.column_step_px >= 1 && p.column_step_px <= 64 && p.band_sigmas > 0 && p.band_margin_px >= 0 &&
	       p.border_px >= 0 && p.min_contrast > 0 && p.min_relative_contrast >= 0 && p.min_relative_contrast <= 1 &&
	       p.min_sharpness >= 0 && p.min_sharpness <= 2 && p.gate_px > 0 && p.jump_px > 0 && p.ransac_iterations >= 1 &&
	       p.ransac_iterations <= 100000 && p.min_inlier_frac >= 0 && p.min_inlier_frac <= 1 &&
	       p.min_span_frac >= 0 && p.min_span_frac <= 1 && p.min_inliers >= 3 && p.max_residual_px > 0 &&
	       p.correlated_strips >= 1 && p.point_floor_px >= 0 && p.angle_floor_px >= 0;
}

// The rows of each strip to search: the whole frame, or the band around the
// horizon the prior predicts (its tilt moves a point at distance rho from
// the principal point by up to tilt * sqrt(fy^2 + rho^2) pixels).
std::vector<StripBand> searchBands(const CameraModel &cam, const HorizonPrior *prior, double s,
				   const HorizonParams &p)
{
	const int w = cam.width(), h = cam.height(), step = p.column_step_px;
	const int n = (w + step - 1) / step;
	const int lo = p.border_px, hi = h - 1 - p.border_px;
	std::vector<StripBand> bands(n);
	if (!prior) {
		for (StripBand &b : bands)
			b = {lo, hi};
		return bands;
	}
	const std::vector<Eigen::Vector2d> px = detail::horizonPixels(cam, prior->down_c, s, 721);
	for (int k = 0; k < n; k++) {
		const double u = k * step + (std::min(step, w - k * step) - 1) * 0.5;
		double v_min = 1e9, v_max = -1e9;
		for (size_t i = 1; i < px.size(); i++) {
			const Eigen::Vector2d &a = px[i - 1], &b = px[i];
			if ((a.x() - u) * (b.x() - u) > 0 || a.x() == b.x())
				continue;
			const double v = a.y() + (b.y() - a.y()) * (u - a.x()) / (b.x() - a.x());
			v_min = std::min(v_min, v);
			v_max = std::max(v_max, v);
		}
		if (v_min > v_max)
			continue;
		const double half = p.band_sigmas * prior->sigma_rad * std::hypot(cam.fy(), u - cam.cx()) + p.band_margin_px;
		const int y0 = std::max(lo, (int)std::floor(v_min - half)), y1 = std::min(hi, (int)std::ceil(v_max + half));
		if (y1 >= y0)
			bands[k] = {y0, y1};
	}
	return bands;
}

void fillAngles(const CameraModel &cam, const Line &l, const Eigen::Matrix2d &jtj,
		double span_frac, const HorizonParams &p, HorizonResult *out)
{
	const Vector3d &d = l.d;
	out->down_c = d;
	out->pitch_rad = std::asin(std::clamp(d.z(), -1.0, 1.0));
	out->roll_rad = std::atan2(-d.x(), d.y());
	out->inliers = (int)l.inliers.size();
	out->residual_px = l.rms_px;
	out->span_frac = span_frac;
	// Per-point variance: the scatter (with the two fitted degrees of
	// freedom) and its floor, times the strips that move together.
	const double n = (double)l.inliers.size();
	const double var_px2 = (l.rms_px * l.rms_px * n / std::max(1.0, n - 2) + p.point_floor_px * p.point_floor_px) *
			       p.correlated_strips;
	const Eigen::Matrix2d cov = var_px2 * jtj.inverse();
	Vector3d e1, e2;
	tangents(d, &e1, &e2);
	const double cz = std::sqrt(std::max(1e-12, 1 - d.z() * d.z())), xy2 = d.x() * d.x() + d.y() * d.y();
	const Eigen::Vector2d jp(e1.z() / cz, e2.z() / cz);
	const Eigen::Vector2d jr((-d.y() * e1.x() + d.x() * e1.y()) / xy2, (-d.y() * e2.x() + d.x() * e2.y()) / xy2);
	const double floor_pitch = p.angle_floor_px / cam.fy();
	const double floor_roll = p.angle_floor_px * std::sqrt(2.0) / std::max(1.0, span_frac * cam.width());
	out->sigma_pitch_rad = std::sqrt(jp.dot(cov * jp) + floor_pitch * floor_pitch);
	out->sigma_roll_rad = std::sqrt(jr.dot(cov * jr) + floor_roll * floor_roll);
	// End points: the first and last samples inside the image, moved to
	// the image border along the segment to their outside neighbour.
	const std::vector<Eigen::Vector2d> px = detail::horizonPixels(cam, d, std::sin(out->dip_rad), 721);
	int first = -1, last = -1;
	for (int i = 0; i < (int)px.size(); i++) {
		if (cam.inImage(px[i])) {
			if (first < 0)
				first = i;
			last = i;
		}
	}
	if (first < 0)
		return;
	auto toBorder = [&](const Eigen::Vector2d &in, const Eigen::Vector2d &outside) {
		double lo = 0, hi = 1; // in + t (outside - in): inside at lo
		for (int it = 0; it < 30; it++) {
			const double mid = 0.5 * (lo + hi);
			(cam.inImage(in + mid * (outside - in)) ? lo : hi) = mid;
		}
		return Eigen::Vector2d(in + lo * (outside - in));
	};
	out->a_px = first > 0 ? toBorder(px[first], px[first - 1]) : px[first];
	out->b_px = last + 1 < (int)px.size() ? toBorder(px[last], px[last + 1]) : px[last];
}

} // namespace

int detectHorizon(const uint8_t *rgb, int w, int h, const CameraModel &cam, double height_m,
		  const HorizonPrior *prior, const HorizonParams &p, HorizonResult *out)
{
	if (!rgb || !out || w < 64 || h < 32 || w > 16384 || h > 16384 || w != cam.width() || h != cam.height() ||
	    !(height_m > 0) || !(height_m <= 2000) || !paramsOk(p))
		return -EINVAL;
	if (!(cam.fx() > 0) || !(cam.fy() > 0) || !std::isfinite(cam.fx() + cam.fy() + cam.cx() + cam.cy()))
		return -EINVAL;
	if (prior && (!(std::abs(prior->down_c.norm() - 1) < 1e-3) || !(prior->sigma_rad > 0) ||
		      !(prior->sigma_rad <= 0.5)))
		return -EINVAL;
	*out = HorizonResult{};
	out->found = false;
	out->dip_rad = horizonDip_rad(height_m, p.earth_radius_m, p.refraction_k);
	const double s = std::sin(out->dip_rad);

	const std::vector<StripBand> bands = searchBands(cam, prior, s, p);
	std::vector<EdgePoint> edges;
	detail::EdgeStats st;
	detail::findEdges(rgb, w, h, bands, p, &edges, &st);
	out->strips = st.strips;
	if (st.strips == 0) {
		out->reason = "horizon outside the image (prior)";
		return 0;
	}
	const int need = std::max(p.min_inliers, (int)std::ceil(p.min_inlier_frac * st.strips));
	if (st.with_contrast < need) {
		out->reason = "no contrast (dark, fog or a blank frame)";
		return 0;
	}
	if ((int)edges.size() < need) {
		out->reason = "no sharp edge (haze, or the horizon is blurred)";
		return 0;
	}

	std::vector<Ray> rays;
	rays.reserve(edges.size());
	for (const EdgePoint &e : edges) {
		const Vector3d r = cam.unprojectRay({e.u_px, e.v_px});
		const Vector3d dr = cam.unprojectRay({e.u_px, e.v_px + 0.5}) - cam.unprojectRay({e.u_px, e.v_px - 0.5});
		rays.push_back({r, dr, e.u_px});
	}
	const Vector3d hint = prior ? prior->down_c : Vector3d::UnitY();
	const double max_tilt = prior ? p.band_sigmas * prior->sigma_rad + p.band_margin_px / cam.fy() : M_PI / 3;
	std::vector<bool> taken(rays.size(), false);
	Line first = ransac(rays, taken, s, p, hint, max_tilt, w);
	if ((int)first.inliers.size() < need) {
		out->reason = "edges do not line up (shore, ships or clutter)";
		return 0;
	}
	// Every object on the sea puts its first edge above the horizon: a
	// second line below the first, long enough on its own, is the horizon
	// and the first the top of a shore or a hull.
	for (int i : first.inliers)
		taken[i] = true;
	Line second = ransac(rays, taken, s, p, hint, max_tilt, w);
	if ((int)second.inliers.size() >= need && spanFrac(rays, second, w) >= p.min_span_frac) {
		std::vector<double> e;
		for (int i : second.inliers)
			e.push_back(residualPx(first.d, rays[i], s));
		std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
		if (e[e.size() / 2] > p.gate_px)
			first = second;
	}
	Eigen::Matrix2d jtj = refineOn(rays, first.inliers, s, p.gate_px, &first);
	splitAtJumps(rays, s, p, &first);
	jtj = refineOn(rays, first.inliers, s, p.gate_px, &first);
	const double span = spanFrac(rays, first, w);
	if ((int)first.inliers.size() < need) {
		out->reason = "edges do not line up (shore, ships or clutter)";
		return 0;
	}
	if (span < p.min_span_frac) {
		out->reason = "horizon too short (inliers span too little of the width)";
		return 0;
	}
	if (first.rms_px > p.max_residual_px) {
		out->reason = "horizon too ragged (residual above the limit)";
		return 0;
	}
	fillAngles(cam, first, jtj, span, p, out);
	out->found = true;
	out->reason = "ok";
	return 0;
}

} // namespace bb::vision
