// SPDX-License-Identifier: MIT
// bb_fusion_config: the filter's parameters from bridgebox.yaml. Kept out of
// bb_fusion so that the filter depends on no configuration code (it takes
// plain FusionParams, <bb/fusion/params.h>); only what builds a filter from
// a Config links this.
#pragma once

#include <bb/fusion/params.h>

namespace bb {
struct Config;
}

namespace bb::fusion {

// Installation, IMU noise model, GNSS and heading settings, time horizon;
// the deviation card sorted by heading, angles in radians.
FusionParams fusionParamsFromConfig(const Config &c);

} // namespace bb::fusion
