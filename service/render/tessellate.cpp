// SPDX-License-Identifier: MIT
#include "tessellate.h"

#include <algorithm>
#include <cmath>

namespace bb::render {

using overlay::Vec2;

namespace {

void push(std::vector<Vec2> *t, Vec2 a, Vec2 b, Vec2 c)
{
	t->push_back(a);
	t->push_back(b);
	t->push_back(c);
}

void disc(Vec2 c, float r, std::vector<Vec2> *t)
{
	// Chords at most ~0.25 px from the circle: invisible after MSAA.
	const float sag = 0.25f;
	int n = r > sag ? int(std::ceil(M_PI / std::acos(1.0f - sag / r))) : 4;
	n = std::clamp(n, 6, 64);
	Vec2 prev{c.x + r, c.y};
	for (int i = 1; i <= n; i++) {
		const float a = float(2 * M_PI * i / n);
		const Vec2 p{c.x + r * std::cos(a), c.y + r * std::sin(a)};
		push(t, c, prev, p);
		prev = p;
	}
}

} // namespace

void tessellatePolyline(const std::vector<Vec2> &points, bool closed, float width_px, std::vector<Vec2> *triangles)
{
	if (!(width_px > 0))
		return;
	std::vector<Vec2> p;
	p.reserve(points.size() + 1);
	for (const Vec2 &q : points)
		if (std::isfinite(q.x) && std::isfinite(q.y) &&
		    (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-4f))
			p.push_back(q);
	if (closed && p.size() > 2 && std::hypot(p[0].x - p.back().x, p[0].y - p.back().y) <= 1e-4f)
		p.pop_back();
	if (p.size() < 2)
		return;
	const float r = width_px / 2;
	const size_t segments = closed && p.size() > 2 ? p.size() : p.size() - 1;
	for (size_t i = 0; i < segments; i++) {
		const Vec2 a = p[i], b = p[(i + 1) % p.size()];
		const float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
		const Vec2 n{-dy / len * r, dx / len * r};
		const Vec2 a0{a.x + n.x, a.y + n.y}, a1{a.x - n.x, a.y - n.y};
		const Vec2 b0{b.x + n.x, b.y + n.y}, b1{b.x - n.x, b.y - n.y};
		push(triangles, a0, a1, b0);
		push(triangles, b0, a1, b1);
	}
	// Joins: interior points, and every point of a closed line. A line of
	// 1-2 px needs no disc to look joined, but the gap at a sharp turn
	// would still show, so they get one too.
	const size_t first = closed && p.size() > 2 ? 0 : 1;
	const size_t last = closed && p.size() > 2 ? p.size() : p.size() - 1;
	for (size_t i = first; i < last; i++)
		disc(p[i], r, triangles);
}

void tessellateFan(const std::vector<Vec2> &points, std::vector<Vec2> *triangles)
{
	if (points.size() < 3)
		return;
	for (size_t i = 1; i + 1 < points.size(); i++)
		push(triangles, points[0], points[i], points[i + 1]);
}

void tessellateRect(float x0, float y0, float x1, float y1, std::vector<Vec2> *triangles)
{
	push(triangles, {x0, y0}, {x1, y0}, {x0, y1});
	push(triangles, {x0, y1}, {x1, y0}, {x1, y1});
}

} // namespace bb::render
