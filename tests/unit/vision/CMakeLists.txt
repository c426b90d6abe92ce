# SPDX-License-Identifier: MIT
# The vision modules on frames drawn by the tests themselves (no GL): cheap
# enough for the sanitizer and QEMU builds.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
bb_add_gtest(vision_horizon SOURCES test_horizon.cpp LIBS bb_vision_horizon ${OpenCV_LIBS})
target_include_directories(vision_horizon SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
bb_add_gtest(vision_object_track SOURCES test_object_track.cpp LIBS bb_vision_track)
