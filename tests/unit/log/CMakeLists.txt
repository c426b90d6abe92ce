# SPDX-License-Identifier: MIT
# bb_log: MCAP writer/reader unit tests, plus the cross-check against the
# PyPI mcap package (tests/python, label "python").
bb_add_gtest(log_mcap_roundtrip SOURCES test_mcap_roundtrip.cpp LIBS bb_log)
bb_add_gtest(log_mcap_truncation SOURCES test_mcap_truncation.cpp LIBS bb_log PkgConfig::ZSTD PkgConfig::LZ4)
bb_add_gtest(log_mcap_corruption SOURCES test_mcap_corruption.cpp LIBS bb_log)
bb_add_gtest(log_mcap_damage SOURCES test_mcap_damage.cpp LIBS bb_log)

foreach(tool mcap_write_sample mcap_read_dump)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE bb_log bb_build_flags)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endforeach()
set_target_properties(log_mcap_roundtrip log_mcap_truncation log_mcap_corruption log_mcap_damage
  mcap_write_sample mcap_read_dump
  PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# Runs on the host; the two tools run under ${BB_EMULATOR_STR} when cross-built.
add_test(NAME log_mcap_python
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/python/run_check.sh ${BB_PYENV_DIR}
          $<TARGET_FILE:mcap_write_sample> $<TARGET_FILE:mcap_read_dump> "${BB_EMULATOR_STR}")
set_tests_properties(log_mcap_python PROPERTIES LABELS "python" TIMEOUT 600)
# The longest of the suite: started first (COST) so that ctest -j does not
# end on one core.
set_tests_properties(log_mcap_truncation log_mcap_damage PROPERTIES COST 500)
