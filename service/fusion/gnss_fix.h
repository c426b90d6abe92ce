// SPDX-License-Identifier: MIT
// Internal to bb_fusion: what a GNSS fix says about its own accuracy, and the
// split of that accuracy between the GNSS-error state and white noise. The
// alignment, the position reset, the update and the IMU-less estimate all
// read a fix the same way through these.
#pragma once

#include <bb/sample.h>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

// Per-axis horizontal 1-sigma of a fix: GST's hacc and HDOP * UERE are both
// radial (DRMS), sqrt(sigma_n^2 + sigma_e^2).
inline double horizontalSigma(const bb_gnss_fix &f, double uere_m)
{
	const double drms = std::isnan(f.hacc_m) ? uere_m * (std::isnan(f.hdop) ? 2.0 : (double)f.hdop) : (double)f.hacc_m;
	return std::max(drms / std::sqrt(2.0), 0.03);
}

inline double verticalSigma(const bb_gnss_fix &f, double sigma_h)
{
	return std::isnan(f.vacc_m) ? 1.5 * sigma_h : std::max((double)f.vacc_m, 0.03);
}

// The white part of a fix's error variance once the correlated part (1-sigma
// sb) is a state: what is left of the reported variance, and never less than
// a hundredth of it (the fixes' own quantisation and jitter). The filter's
// initial covariance and each update use this same split, so the pair
// (position, GNSS error) is never believed better known than the fixes.
inline double whiteVariance(double sigma, double sb)
{
	return std::max(sigma * sigma - sb * sb, 0.01 * sigma * sigma);
}

// Ellipsoidal height of a fix: MSL altitude plus geoid separation; NAN if unknown.
inline double ellipsoidHeight(const bb_gnss_fix &f)
{
	if (std::isnan(f.alt_msl_m))
		return NAN;
	return (double)f.alt_msl_m + (std::isnan(f.geoid_sep_m) ? 0.0 : (double)f.geoid_sep_m);
}

} // namespace bb::fusion
