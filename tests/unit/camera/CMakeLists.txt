# SPDX-License-Identifier: MIT
# Camera capture: conversion vs OpenCV, the V4L2 driver against a fake device
# at the ioctl level (fake_v4l2.h), a real camera when /dev/video0 exists,
# the libcamera back end without cameras, replay from MCAP, and the frame
# encoder. Plus camera_encode_cost, a benchmark program (not a test).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

bb_add_gtest(camera_convert SOURCES test_convert.cpp LIBS bb_camera)
bb_add_gtest(camera_v4l2_capture SOURCES test_v4l2_capture.cpp LIBS bb_capture)
bb_add_gtest(camera_v4l2_enum SOURCES test_v4l2_enum.cpp LIBS bb_camera)
bb_add_gtest(camera_v4l2_device SOURCES test_v4l2_device.cpp LIBS bb_camera LABELS hil)
bb_add_gtest(camera_replay SOURCES test_replay_source.cpp LIBS bb_capture)
bb_add_gtest(camera_encoder SOURCES test_frame_encoder.cpp LIBS bb_capture bb_camera)
foreach(t camera_convert camera_encoder)
  target_link_libraries(${t} PRIVATE ${OpenCV_LIBS})
  target_include_directories(${t} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endforeach()
if(TARGET bb_camera_libcamera)
  bb_add_gtest(camera_libcamera SOURCES test_libcamera.cpp LIBS bb_capture)
endif()

add_executable(camera_encode_cost camera_encode_cost.cpp)
target_link_libraries(camera_encode_cost PRIVATE bb_capture bb_camera ${OpenCV_LIBS} bb_build_flags)
target_include_directories(camera_encode_cost SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(camera_encode_cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
set_target_properties(camera_convert camera_v4l2_capture camera_v4l2_enum camera_v4l2_device camera_replay
  camera_encoder PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
if(TARGET camera_libcamera)
  set_target_properties(camera_libcamera PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endif()
