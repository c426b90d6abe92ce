# SPDX-License-Identifier: MIT
# bb_vision_track: the relative-position EKF of an object seen by the camera
# (dissertation 7.2; docs/VISION.md). Pure: no I/O, no clock.
add_library(bb_vision_track STATIC object_track.cpp)
target_include_directories(bb_vision_track PUBLIC include)
target_link_libraries(bb_vision_track PUBLIC bb_core Eigen3::Eigen PRIVATE bb_build_flags)
set_target_properties(bb_vision_track PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
