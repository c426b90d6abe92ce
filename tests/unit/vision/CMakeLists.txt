# SPDX-License-Identifier: MIT
# Camera calibration (bb_vision_calib) and `bridgebox calibrate`: input
# set (tests/unit/CMakeLists.txt), they read outside files (images, YAML,
# points). calibrate_cli runs the box program (under QEMU when cross-built)
# on OpenCV's sample chessboards from Debian's opencv-doc.
bb_add_gtest(vision_calib_intrinsics SOURCES test_calib_intrinsics.cpp LIBS bb_vision_calib)
bb_add_gtest(vision_calib_extrinsics SOURCES test_calib_extrinsics.cpp LIBS bb_vision_calib)
bb_add_gtest(vision_yaml_patch SOURCES test_yaml_patch.cpp LIBS bb_vision_calib)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
bb_add_gtest(vision_calibrate_cli SOURCES test_calibrate_cli.cpp LIBS bb_vision_calib bb_config bb_log bb_capture ${OpenCV_LIBS})
target_compile_definitions(vision_calibrate_cli PRIVATE
  BB_BRIDGEBOX_BIN="$<TARGET_FILE:bridgebox-box>" BB_EMULATOR="${BB_EMULATOR_STR}")
add_dependencies(vision_calibrate_cli bridgebox-box)

# Marks (bb_vision_marks): the pure detector, association and tracker in
# every set; on the simulator's frames in the host set.
bb_add_gtest(vision_marks SOURCES test_marks_pure.cpp LIBS bb_vision_marks)
# On the simulator's frames: needs the renderer (host set only, label gl).
if(BB_TEST_SET STREQUAL "all")
  bb_add_gtest(vision_marks_render SOURCES test_marks_render.cpp LIBS bb_vision_marks bb_sim_render_demo_scenes LABELS gl)
endif()
# The vision modules on frames drawn by the tests themselves (no GL): cheap
# enough for the sanitizer and QEMU builds.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
bb_add_gtest(vision_horizon SOURCES test_horizon.cpp LIBS bb_vision_horizon ${OpenCV_LIBS})
target_include_directories(vision_horizon SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
bb_add_gtest(vision_object_track SOURCES test_object_track.cpp LIBS bb_vision_track)
