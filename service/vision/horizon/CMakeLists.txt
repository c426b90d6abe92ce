# SPDX-License-Identifier: MIT
# bb_vision_horizon: the sea horizon in a camera frame as a roll and pitch
# measurement with its sigma (docs/VISION.md). Pure: no I/O, no clock.
add_library(bb_vision_horizon STATIC horizon.cpp horizon_edges.cpp)
target_include_directories(bb_vision_horizon PUBLIC include)
target_link_libraries(bb_vision_horizon PUBLIC bb_core Eigen3::Eigen PRIVATE bb_build_flags)
set_target_properties(bb_vision_horizon PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
