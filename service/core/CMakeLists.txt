# SPDX-License-Identifier: MIT
# Geodesy, frames and rotations: pure functions over GeographicLib and Eigen;
# light characters ("Fl(2) R 6s") as on/off sequences.
add_library(bb_core STATIC geodesy.cpp frames.cpp camera_model.cpp light_character.cpp)
target_include_directories(bb_core PUBLIC include)
target_link_libraries(bb_core PUBLIC Eigen3::Eigen bb_common PRIVATE GeographicLib::GeographicLib bb_build_flags)
