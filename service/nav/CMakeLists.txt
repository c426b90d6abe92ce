# SPDX-License-Identifier: MIT
# bb_nav: the navigational target table (docs/NAV.md): charted aids merged
# with AIS, ageing, own-ship relative motion (range, bearing, CPA, TCPA) and
# what to draw. Pure: no clock, no files.
add_library(bb_nav STATIC
  ageing.cpp
  aid_match.cpp
  cpa.cpp
  radar_targets.cpp
  safety_messages.cpp
  target_merge.cpp
  target_table.cpp
  target_update.cpp)
target_include_directories(bb_nav PUBLIC include)
# bb_config for ChartedAid and AidType, bb_common for struct bb_ais_report.
target_link_libraries(bb_nav PUBLIC bb_core bb_config bb_common PRIVATE bb_build_flags)
set_target_properties(bb_nav PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
