# SPDX-License-Identifier: MIT
bb_add_gtest(pipeline_voyage SOURCES test_pipeline.cpp LIBS bb_pipeline bb_sim bb_log bb_config)
set_tests_properties(pipeline_voyage PROPERTIES TIMEOUT 1200 COST 500)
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
# Host only, for now: the aarch64 build's simulator prints a few NMEA
# positions one last digit apart (libm's sin/cos differ between the two
# architectures), and the IMU-less velocity of the first second, a
# difference of two fixes 0.2 s apart, turns that into 0.1 m/s (seen in the
# cross-built run of 2026-12-19). The box's path itself is compared across
# runs by run_replay_identity, which the cross build runs. To run it there,
# the trace must be made from a recording committed to tests/data instead
# of one simulated in the test.
if(CMAKE_CROSSCOMPILING)
  set_tests_properties(pipeline_golden_trace PROPERTIES DISABLED TRUE)
endif()
# The planned route through the pipeline (the sample voyage's RTZ).
bb_add_gtest(pipeline_route SOURCES test_pipeline_route.cpp LIBS bb_pipeline bb_route bb_sim bb_log bb_config)
set_tests_properties(pipeline_route PROPERTIES TIMEOUT 1200)
# The chart panel through the pipeline (a hand-made cell on the sample voyage).
bb_add_gtest(pipeline_charts SOURCES test_pipeline_charts.cpp LIBS bb_pipeline bb_chart bb_sim bb_log bb_config)
set_tests_properties(pipeline_charts PROPERTIES TIMEOUT 1200)
# The chart near own ship per frame: a hand-made cell to the draw list.
bb_add_gtest(pipeline_chart_view SOURCES test_chart_view.cpp LIBS bb_pipeline bb_chart bb_overlay bb_core)
# AIS safety text from the simulator to the banner.
bb_add_gtest(pipeline_ais_safety_text SOURCES test_pipeline_safety.cpp LIBS bb_pipeline bb_nav bb_sim bb_log bb_config)
set_tests_properties(pipeline_ais_safety_text PROPERTIES TIMEOUT 1200)
bb_add_gtest(pipeline_vision SOURCES test_pipeline_vision.cpp LIBS bb_pipeline bb_nav bb_sim bb_log bb_config)
