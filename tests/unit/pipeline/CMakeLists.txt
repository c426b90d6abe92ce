# SPDX-License-Identifier: MIT
bb_add_gtest(pipeline_voyage SOURCES test_pipeline.cpp LIBS bb_pipeline bb_sim bb_log bb_config)
set_tests_properties(pipeline_voyage PROPERTIES TIMEOUT 1200)
