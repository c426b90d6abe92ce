# SPDX-License-Identifier: MIT
# bb_pipeline: inputs -> fusion, nav, overlay -> renderer -> sinks, the same
# for `bridgebox run` and every replay (docs/PIPELINE.md).
add_library(bb_pipeline STATIC pipeline.cpp replay.cpp chart_view.cpp vision_input.cpp)
target_include_directories(bb_pipeline PUBLIC include)
target_link_libraries(bb_pipeline PUBLIC bb_fusion bb_fusion_config bb_ingest bb_imu bb_overlay bb_capture bb_config bb_log
  bb_chart PRIVATE bb_nav bb_route bb_core bb_build_flags)
set_target_properties(bb_pipeline PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
