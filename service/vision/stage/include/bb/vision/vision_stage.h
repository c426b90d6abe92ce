// SPDX-License-Identifier: MIT
// The pipeline's vision stage on real pixels (docs/VISION.md, "Into the
// filter and the overlay"): the horizon detector searched around the
// horizon the fused attitude predicts, then the mark detector in the sea
// below it; their results in the pipeline's terms (bb/pipeline/vision_input.h).
#pragma once

#include <bb/config/config_types.h>
#include <bb/pipeline/vision_input.h>

#include <memory>

namespace bb::vision {

// The stage for the installation in @cfg (camera model, camera height above
// the waterline, the mounting's sigma for the horizon's search band).
std::unique_ptr<pipeline::VisionStage> makeVisionStage(const Config &cfg);

} // namespace bb::vision
