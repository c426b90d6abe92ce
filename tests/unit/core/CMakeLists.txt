# SPDX-License-Identifier: MIT
bb_add_gtest(core_geodesy SOURCES test_geodesy.cpp LIBS bb_core)
bb_add_gtest(core_frames SOURCES test_frames.cpp LIBS bb_core)
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
bb_add_gtest(core_camera_model SOURCES test_camera_model.cpp LIBS bb_core ${OpenCV_LIBS})
target_include_directories(core_camera_model SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
bb_add_gtest(core_light_character SOURCES test_light_character.cpp LIBS bb_core)
