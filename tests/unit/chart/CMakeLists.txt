# SPDX-License-Identifier: MIT
# bb_chart against GDAL 3.6.2's reference output for the NOAA cell
# (tests/data/enc), its errors, the index and the merge into ChartedAid.
# Quick (a load is about 70 ms): in the input set (tests/unit/CMakeLists.txt).
bb_add_gtest(chart_reference SOURCES test_chart_reference.cpp LIBS bb_chart)
bb_add_gtest(chart_errors SOURCES test_chart_errors.cpp LIBS bb_chart)
bb_add_gtest(chart_update_damage SOURCES test_chart_update_damage.cpp LIBS bb_chart)
bb_add_gtest(chart_catalog SOURCES test_chart_catalog.cpp LIBS bb_chart)
bb_add_gtest(chart_index SOURCES test_chart_index.cpp LIBS bb_chart)
bb_add_gtest(chart_light_text SOURCES test_light_text.cpp LIBS bb_chart)
bb_add_gtest(chart_quality SOURCES test_chart_quality.cpp LIBS bb_chart)
# White-box: the light attachment is internal to bb_chart.
bb_add_gtest(chart_lights SOURCES test_chart_lights.cpp LIBS bb_chart)
target_include_directories(chart_lights PRIVATE ${PROJECT_SOURCE_DIR}/service/chart)
bb_add_gtest(chart_aids SOURCES test_charted_aids.cpp LIBS bb_chart bb_nav bb_core)
bb_add_gtest(chart_config SOURCES test_chart_config.cpp LIBS bb_chart bb_config)

# `bridgebox chart-info` diffed byte for byte against GDAL's reference: the
# aids (its LNDMRK rows are beyond the reference's layers; the reference has
# CRLF line ends) and the counts with and without the updates.
set(_ref ${PROJECT_SOURCE_DIR}/tests/data/enc/reference-gdal-3.6.2/US5WA22M)
set(_cell ${PROJECT_SOURCE_DIR}/tests/data/enc/US5WA22M/US5WA22M.000)
add_test(NAME chart_info_matches_gdal
  COMMAND sh -c "set -e; ${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox> chart-info --csv ${_cell} | grep -v '^LNDMRK,' > aids.csv; tr -d '\\r' < ${_ref}/navaids_summary.csv | diff - aids.csv; ${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox> chart-info --counts ${_cell} | diff ${_ref}/layer_feature_counts_updates_applied.txt -; ${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox> chart-info --counts --base ${_cell} | diff ${_ref}/layer_feature_counts_base_cell_only.txt -"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(chart_info_matches_gdal PROPERTIES LABELS "unit" TIMEOUT 120)

# Under the sanitizers: GDAL 3.6.2 leaks 34 bytes when an update fails to
# read (lsan-gdal.supp says where); that one frame is suppressed, found with
# the slow unwinder (GDAL has no frame pointers). Leak checking stays on.
if(BB_SANITIZE)
  set_tests_properties(chart_update_damage PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-gdal.supp:print_suppressions=0")
endif()
