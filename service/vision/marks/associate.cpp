// SPDX-License-Identifier: MIT
// Global-nearest-neighbour association of mark detections to the charted
// marks' predicted pixels, with a chi-square gate and an ambiguity rule.
#include <bb/vision/marks.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>

namespace bb::vision {

bool coloursCompatible(MarkColour expected, const MarkDetection &d)
{
	if (expected == MarkColour::kUnknown || d.light || d.colour == MarkColour::kUnknown)
		return true;
	if (expected == d.colour)
		return true;
	// Far away or in haze a band may fall below the contrast threshold: a
	// two-colour mark may show only its stronger colour.
	switch (expected) {
	case MarkColour::kBlackYellow: return d.colour == MarkColour::kYellow;
	case MarkColour::kBlackRed: return d.colour == MarkColour::kRed;
	case MarkColour::kRedWhite: return d.colour == MarkColour::kRed;
	default: return false;
	}
}

int associate(const std::vector<MarkDetection> &detections, const std::vector<MarkTarget> &targets,
	      const AssociationParams &p, AssociationResult *out)
{
	if (!out || !(p.gate_chi2 > 0) || !(p.ambiguity_ratio >= 1))
		return -EINVAL;
	for (const MarkTarget &t : targets) {
		const double det = (double)t.cov_px2[0] * t.cov_px2[2] - (double)t.cov_px2[1] * t.cov_px2[1];
		if (!(t.cov_px2[0] > 0) || !(det > 0) || !std::isfinite(det) || !std::isfinite(t.u_px) ||
		    !std::isfinite(t.v_px))
			return -EINVAL;
	}
	*out = AssociationResult{};
	const size_t nt = targets.size(), nd = detections.size();
	constexpr float kNo = std::numeric_limits<float>::infinity();
	std::vector<float> cost(nt * nd, kNo);
	for (size_t i = 0; i < nt; i++) {
		const MarkTarget &t = targets[i];
		for (size_t j = 0; j < nd; j++) {
			const MarkDetection &d = detections[j];
			if (!coloursCompatible(t.colour, d))
				continue;
			const double s2 = (double)d.sigma_px * d.sigma_px;
			const double a = t.cov_px2[0] + s2, b = t.cov_px2[1], c = t.cov_px2[2] + s2;
			const double du = d.u_px - t.u_px, dv = d.v_px - t.v_px;
			const double chi2 = (c * du * du - 2 * b * du * dv + a * dv * dv) / (a * c - b * b);
			if (chi2 <= p.gate_chi2)
				cost[i * nd + j] = (float)chi2;
		}
	}
	// Ambiguity: a target with two candidates of similar cost, or a
	// detection claimed by two targets alike, is not decided here (a wrong
	// id costs more than a missed frame).
	auto similar = [&](float best, float second) {
		return second < kNo && second <= p.ambiguity_ratio * best + 1.0f;
	};
	std::vector<bool> t_out(nt, false), d_out(nd, false);
	// The two lowest of n costs cost[first + k * stride].
	auto ambiguousRun = [&](size_t first, size_t stride, size_t n) {
		float b1 = kNo, b2 = kNo;
		for (size_t k = 0; k < n; k++) {
			const float c = cost[first + k * stride];
			if (c < b1)
				b2 = b1, b1 = c;
			else if (c < b2)
				b2 = c;
		}
		return similar(b1, b2);
	};
	for (size_t i = 0; i < nt; i++)
		t_out[i] = ambiguousRun(i * nd, 1, nd);
	for (size_t j = 0; j < nd; j++) {
		if (ambiguousRun(j, nd, nt)) {
			d_out[j] = true;
			for (size_t i = 0; i < nt; i++)
				if (cost[i * nd + j] < kNo)
					t_out[i] = true;
		}
	}
	// Cheapest pairs first among what is left.
	std::vector<std::pair<float, size_t>> order;
	for (size_t k = 0; k < cost.size(); k++)
		if (cost[k] < kNo)
			order.push_back({cost[k], k});
	std::sort(order.begin(), order.end());
	std::vector<bool> t_used(nt, false), d_used(nd, false);
	for (const auto &[c, k] : order) {
		const size_t i = k / nd, j = k % nd;
		if (t_used[i] || d_used[j] || t_out[i] || d_out[j])
			continue;
		t_used[i] = d_used[j] = true;
		out->pairs.push_back({targets[i].id, (int)j, c});
	}
	for (size_t i = 0; i < nt; i++)
		out->ambiguous += t_out[i];
	// Unassociated: in no target's gate. One in a gate but left out (an
	// ambiguous pair) is near a charted mark and must not start a track of
	// an unidentified object.
	for (size_t j = 0; j < nd; j++) {
		bool gated = false;
		for (size_t i = 0; i < nt && !gated; i++)
			gated = cost[i * nd + j] < kNo;
		if (!d_used[j] && !gated)
			out->unassociated.push_back((int)j);
	}
	return 0;
}

} // namespace bb::vision
