# SPDX-License-Identifier: MIT
# IMU driver tests on the register-level ICM-42688-P model (no hardware).
add_library(bb_imu_model STATIC icm42688_model.c)
target_include_directories(bb_imu_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/drivers/imu) # icm42688_regs.h: the model speaks the same bits
target_link_libraries(bb_imu_model PUBLIC bb_imu PRIVATE bb_build_flags m)
set_target_properties(bb_imu_model PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)

bb_add_gtest(imu_startup SOURCES test_imu_startup.cpp LIBS bb_imu_model)
bb_add_gtest(imu_convert SOURCES test_imu_convert.cpp LIBS bb_imu_model)
bb_add_gtest(imu_timestamp SOURCES test_imu_timestamp.cpp LIBS bb_imu_model)
bb_add_gtest(imu_faults SOURCES test_imu_faults.cpp LIBS bb_imu_model)
bb_add_gtest(imu_probe_hw SOURCES test_imu_probe_hw.cpp LIBS bb_imu LABELS hil)
