# SPDX-License-Identifier: MIT
# bb_overlay: the AR overlay of one frame as a DrawList (docs/OVERLAY.md).
# Pure: no GL, no clocks; the renderer (service/render) draws the list.
add_library(bb_overlay STATIC composer.cpp frame_geometry.cpp sea_symbols.cpp route_symbols.cpp light_symbols.cpp chart_features.cpp chart_panel.cpp aton_symbols.cpp safety_banner.cpp hud.cpp label_placer.cpp palette.cpp)
target_include_directories(bb_overlay PUBLIC include)
target_link_libraries(bb_overlay PUBLIC bb_core bb_pose Eigen3::Eigen PRIVATE bb_build_flags)
set_target_properties(bb_overlay PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
