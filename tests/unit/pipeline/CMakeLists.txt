# SPDX-License-Identifier: MIT
bb_add_gtest(pipeline_voyage SOURCES test_pipeline.cpp LIBS bb_pipeline bb_sim bb_log bb_config)
set_tests_properties(pipeline_voyage PROPERTIES TIMEOUT 1200)
# The complete text golden of fusion output and draw lists
# (tests/replay/golden/pipeline_trace.txt); `make update-golden` rewrites it.
bb_add_gtest(pipeline_golden_trace SOURCES test_golden_trace.cpp LIBS bb_pipeline bb_sim bb_log bb_config)
target_compile_definitions(pipeline_golden_trace PRIVATE BB_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_tests_properties(pipeline_golden_trace PROPERTIES TIMEOUT 1200)
add_custom_target(update-golden-trace
  COMMAND ${CMAKE_COMMAND} -E env BB_UPDATE_GOLDEN=1 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:pipeline_golden_trace>
          --gtest_filter=GoldenTrace.SampleVoyageMatchesTheCommittedTrace
  DEPENDS pipeline_golden_trace
  COMMENT "Rewriting tests/replay/golden/pipeline_trace.txt: review the diff before committing")
