# SPDX-License-Identifier: MIT
# bb_vision_stage: the pipeline's VisionStage on real pixels (the horizon
# and mark detectors), for `run` and `replay` (docs/VISION.md).
add_library(bb_vision_stage STATIC vision_stage.cpp)
target_include_directories(bb_vision_stage PUBLIC include)
target_link_libraries(bb_vision_stage PUBLIC bb_pipeline bb_config PRIVATE bb_vision_horizon bb_vision_marks bb_core
  bb_build_flags)
set_target_properties(bb_vision_stage PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
