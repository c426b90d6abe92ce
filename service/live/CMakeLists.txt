# SPDX-License-Identifier: MIT
# bb_live: the live sources (serial ports and file sources, UDP, the IMU on
# I2C, the camera) behind one ops table (bb/live/source.h), one device
# lifecycle (live_source.h) and one poll model (source_poller.h), shared by
# `bridgebox run` (input_threads.h, run_recording.h) and `bridgebox record`
# (recorder.h). This and service/app are where devices are opened.
add_library(bb_live STATIC
  serial_backend.cpp udp_backend.cpp imu_backend.cpp imu_polling.cpp camera_backend.cpp null_backend.cpp
  live_source.cpp source_poller.cpp config_sources.cpp input_threads.cpp
  recording_setup.cpp recorder.cpp run_recording.cpp)
target_include_directories(bb_live PUBLIC include)
target_link_libraries(bb_live PUBLIC bb_config bb_log bb_serial bb_imu bb_capture bb_ingest bb_common
  PRIVATE bb_build_flags)
find_package(Threads REQUIRED)
target_link_libraries(bb_live PUBLIC Threads::Threads)
