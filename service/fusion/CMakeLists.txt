# SPDX-License-Identifier: MIT
# bb_fusion: the INS/GNSS/heading error-state filter (docs/FUSION.md).
# No clocks, no files, no threads: samples in, poses out.
add_library(bb_fusion STATIC mechanize.cpp error_state.cpp fusion.cpp fusion_params.cpp)
target_include_directories(bb_fusion PUBLIC include)
target_link_libraries(bb_fusion PUBLIC bb_core bb_common Eigen3::Eigen PRIVATE bb_config bb_build_flags)
set_target_properties(bb_fusion PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
