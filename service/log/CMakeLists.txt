# SPDX-License-Identifier: MIT
# Recording container: MCAP writer and power-loss tolerant reader
# (docs/RECORDING.md). zlib for CRC32, zstd and LZ4 frames for chunks.
add_library(bb_log STATIC codec.cpp mcap_reader.cpp mcap_writer.cpp recording_scan.cpp)
target_include_directories(bb_log PUBLIC include)
target_link_libraries(bb_log
  PUBLIC bb_common
  PRIVATE bb_build_flags ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::LZ4)
set_target_properties(bb_log PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
