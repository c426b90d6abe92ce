// SPDX-License-Identifier: MIT
// Internal to bb_pipeline: what more than one of its files needs.
#pragma once

#include <bb/nav/nav_types.h>
#include <bb/overlay/overlay_input.h>

namespace bb::pipeline {

// The overlay's role (colour class) of a target: lateral marks by the IALA
// region, ships, aircraft (pipeline.cpp).
overlay::TargetRole roleOf(const nav::Target &t);

} // namespace bb::pipeline
