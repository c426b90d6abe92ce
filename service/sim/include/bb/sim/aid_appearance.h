// SPDX-License-Identifier: MIT
// What a charted aid looks like (IALA Maritime Buoyage System): body shape,
// colour bands, topmark and light from its category and region, unless the
// scenario overrides the shape.
#pragma once

#include <bb/core/light_character.h>
#include <bb/sim/scenario.h>
#include <bb/sim/scene.h>

namespace bb::sim {

// The scene object of an aid at world position p_w_m (light parsed from
// its character, which the scenario loader has already checked).
Aid aidAppearance(const AidSpec &spec, uint32_t id, const Eigen::Vector3d &p_w_m);

Rgb lightRgb(core::LightColour c);

} // namespace bb::sim
