# SPDX-License-Identifier: MIT
# Benchmark programs; `make bench` (tools/bench.sh) runs each beside its peer.
add_executable(bench_mcap bench_mcap.cpp)
target_link_libraries(bench_mcap PRIVATE bb_log bb_common bb_build_flags)
if(TARGET bb_nmea AND TARGET bb_ais)
  add_executable(bench_nmea bench_nmea.c)
  target_link_libraries(bench_nmea PRIVATE bb_nmea bb_ais bb_build_flags)
  target_link_options(bench_nmea PRIVATE -Wl,--wrap=malloc)
  set_target_properties(bench_nmea PROPERTIES C_STANDARD 11)
endif()
add_executable(bench_fusion bench_fusion.cpp)
target_link_libraries(bench_fusion PRIVATE bb_fusion bb_core bb_build_flags)
