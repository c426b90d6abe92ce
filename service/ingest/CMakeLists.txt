# SPDX-License-Identifier: MIT
# bb_ingest: the box's one input layer. Raw inputs (serial reads, UDP
# datagrams, IMU FIFO bursts, recorded channels) -> shared samples, the same
# for live inputs, every replay and the tests (docs/ARCHITECTURE.md).
add_library(bb_ingest STATIC nmea_sampler.cpp input_layer.cpp recording_router.cpp)
target_include_directories(bb_ingest PUBLIC include)
target_link_libraries(bb_ingest PUBLIC bb_nmea bb_ais bb_imu bb_config bb_log bb_common PRIVATE bb_build_flags)
set_target_properties(bb_ingest PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
