# SPDX-License-Identifier: MIT
# bb_eval: the filter against the simulator's ground truth (`replay
# --report`, the fusion tests): a replay through the Pipeline plus the truth
# comparison and its report; the vision modules against rendered frames
# (vision_eval.h). Not part of the box's own path.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(bb_eval STATIC fusion_eval.cpp fusion_report.cpp envelope.cpp envelope_spec.cpp envelope_report.cpp
  vision_eval_horizon.cpp vision_eval_marks.cpp doc_section.cpp)
target_include_directories(bb_eval PUBLIC include)
target_include_directories(bb_eval SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_eval PUBLIC bb_fusion bb_pipeline bb_ingest bb_log bb_config bb_core
  PRIVATE bb_sim bb_sim_render bb_vision_horizon bb_vision_marks yaml-cpp ${OpenCV_LIBS} bb_build_flags)
set_target_properties(bb_eval PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
