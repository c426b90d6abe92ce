// SPDX-License-Identifier: MIT
// Internal to bb_fusion: the two conversions every part of the filter makes
// of a sample, kept in one place so that all of them round the same way.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace bb::fusion {

// a - b in seconds. Through double, not int64: samples may come in any
// order and the difference must not wrap.
inline double sec(uint64_t a_ns, uint64_t b_ns) { return ((double)a_ns - (double)b_ns) * 1e-9; }

inline Eigen::Vector3d vec(const float v[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

} // namespace bb::fusion
