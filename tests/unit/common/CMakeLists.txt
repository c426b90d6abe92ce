# SPDX-License-Identifier: MIT
bb_add_gtest(common_time SOURCES test_time.cpp LIBS bb_common)

# The test main itself (bb_gtest_main, tests/CMakeLists.txt): skips exit 77.
add_executable(gtest_main_probe gtest_main_probe.cpp)
target_link_libraries(gtest_main_probe PRIVATE GTest::gtest bb_gtest_main bb_build_flags)
set_target_properties(gtest_main_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME common_gtest_main
  COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:gtest_main_probe> "-DEMULATOR=${BB_EMULATOR_STR}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gtest_main.cmake)
set_tests_properties(common_gtest_main PROPERTIES LABELS "unit" TIMEOUT 300)
