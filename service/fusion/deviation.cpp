// SPDX-License-Identifier: MIT
// The deviation card of a magnetic compass (fusion.heading.deviation_table).
#include <bb/fusion/params.h>

#include <bb/core/frames.h>

#include <cstddef>

namespace bb::fusion {

double deviationFromTable(const std::vector<std::pair<double, double>> &t, double heading_rad)
{
	if (t.empty())
		return 0.0;
	if (t.size() == 1)
		return t[0].second;
	const double h = wrapTwoPi(heading_rad);
	// Find the entries around h, wrapping past 360 degrees.
	size_t hi = 0;
	while (hi < t.size() && t[hi].first < h)
		hi++;
	const auto &b = t[hi % t.size()];
	const auto &a = t[(hi + t.size() - 1) % t.size()];
	double span = b.first - a.first, off = h - a.first;
	if (span <= 0)
		span += 2 * kPi;
	if (off < 0)
		off += 2 * kPi;
	return a.second + (b.second - a.second) * (off / span);
}

} // namespace bb::fusion
