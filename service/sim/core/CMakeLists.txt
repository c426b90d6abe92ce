# SPDX-License-Identifier: MIT
# bb_sim: scenario, ship motion, sensor models, ground truth, the run loop.
add_library(bb_sim STATIC aid_appearance.cpp ais_talker.cpp contact_sheet.cpp ecdis_talker.cpp gnss_talker.cpp imu_sim.cpp own_ship.cpp route_plan.cpp scenario_bind.cpp scenario_files.cpp speed_log_talker.cpp mru_talker.cpp radar_talker.cpp scenario_load.cpp simulator.cpp truth_schema.cpp uart_line.cpp world_scene.cpp)
target_include_directories(bb_sim PUBLIC ../include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
target_include_directories(bb_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_sim PUBLIC bb_config bb_core bb_log bb_imu bb_sim_encode bb_sim_render
  PRIVATE ${OpenCV_LIBS} bb_chart bb_route bb_build_flags)
