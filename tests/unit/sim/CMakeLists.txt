# SPDX-License-Identifier: MIT
bb_add_gtest(sim_scenario SOURCES test_scenario.cpp LIBS bb_sim)
bb_add_gtest(sim_imu_truth SOURCES test_imu_truth.cpp LIBS bb_sim bb_imu)
bb_add_gtest(sim_output SOURCES test_sim_output.cpp LIBS bb_sim bb_nmea bb_ais)
bb_add_gtest(sim_frame_truth SOURCES test_frame_truth.cpp LIBS bb_sim LABELS gl)
bb_add_gtest(sim_scenario_files SOURCES test_scenario_files.cpp LIBS bb_sim)
