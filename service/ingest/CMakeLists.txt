# SPDX-License-Identifier: MIT
# bb_ingest: raw input bytes -> shared samples, the same for live inputs and
# replay (NMEA epochs and headings, AIS reports, IMU FIFO bursts).
add_library(bb_ingest STATIC nmea_sampler.cpp)
target_include_directories(bb_ingest PUBLIC include)
target_link_libraries(bb_ingest PUBLIC bb_nmea bb_ais bb_common PRIVATE bb_build_flags)
set_target_properties(bb_ingest PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
