# SPDX-License-Identifier: MIT
bb_add_gtest(config_errors SOURCES test_config_errors.cpp LIBS bb_config)
bb_add_gtest(config_load SOURCES test_config_load.cpp LIBS bb_config)
bb_add_gtest(config_reference SOURCES test_config_reference.cpp LIBS bb_config)
bb_add_gtest(config_fuzz SOURCES test_config_fuzz.cpp LIBS bb_config)
bb_add_gtest(config_input SOURCES test_config_input.cpp LIBS bb_config)
