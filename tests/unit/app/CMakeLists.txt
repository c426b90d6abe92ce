# SPDX-License-Identifier: MIT
bb_add_gtest(app_recorder SOURCES test_recorder.cpp LIBS bb_live util)
bb_add_gtest(app_recorder_devices SOURCES test_recorder_devices.cpp LIBS bb_live bb_imu_model bb_capture)
target_include_directories(app_recorder_devices PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/imu)

# The box binary: linked without the simulator and the evaluation (no bb::sim
# or bb::eval symbol; bb::live ones as the proof that nm read it), and its
# `sim` and `replay --report` say so and exit 2. Cross-built: the target's nm
# (CMAKE_NM) and the binary under the emulator.
add_test(NAME app_box_has_no_simulator
  COMMAND sh -c "${CMAKE_NM} -C $<TARGET_FILE:bridgebox-box> > box.syms && grep -q 'bb::live::' box.syms && ! grep -E -q 'bb::(sim|eval)::' box.syms"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME app_box_sim_not_in_this_build
  COMMAND sh -c "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox-box> sim 2> sim.err; sim_rc=$?; ${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox-box> replay --report report ${PROJECT_SOURCE_DIR}/tests/data/recordings/demo-file-sources.mcap 2> report.err; report_rc=$?; test $sim_rc -eq 2 && test $report_rc -eq 2 && grep -q 'bridgebox sim: not in this build' sim.err && grep -q -- '--report is not in this build' report.err"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app_box_has_no_simulator app_box_sim_not_in_this_build PROPERTIES LABELS "unit" TIMEOUT 120)
