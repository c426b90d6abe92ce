# SPDX-License-Identifier: MIT
bb_add_gtest(app_recorder SOURCES test_recorder.cpp LIBS bb_app util)
bb_add_gtest(app_recorder_devices SOURCES test_recorder_devices.cpp LIBS bb_app bb_imu_model bb_capture)
target_include_directories(app_recorder_devices PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/imu)
