# SPDX-License-Identifier: MIT
# The bridgebox program. bb_app holds the subcommands so that tests can run
# them in-process; main.cpp only dispatches.
find_package(Git QUIET)
set(BB_GIT_DESCRIBE "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE BB_GIT_DESCRIBE
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.h @ONLY)

# bb_app: every subcommand that both binaries have. The simulator's
# commands and `replay --report` are the sources of `bridgebox` alone; the
# box binary gets not_in_box.cpp in their place, so that it links neither
# bb_sim nor bb_eval (tests/unit/app checks its symbols).
# bb_cli_base: the shared command helpers and the log decoders, which the
# light front program runs without the rest (main_front.cpp says why).
add_library(bb_cli_base STATIC cli_util.cpp cmd_nmea_decode.cpp cmd_ais_decode.cpp)
target_include_directories(bb_cli_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bb_cli_base PUBLIC bb_nmea bb_ais bb_common PRIVATE bb_build_flags)

add_library(bb_app STATIC
  cli.cpp cmd_config.cpp cmd_frames.cpp cmd_info.cpp cmd_probe.cpp cmd_record.cpp cmd_run.cpp cmd_replay.cpp cmd_chart_info.cpp cmd_route_info.cpp cmd_version.cpp
  cmd_calibrate.cpp calibrate_yaml.cpp config_files.cpp load_config.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_include_directories(bb_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bb_app PUBLIC bb_cli_base bb_config bb_chart bb_log bb_core bb_serial bb_nmea bb_ais bb_fusion bb_ingest bb_imu bb_capture bb_camera bb_gpio bb_live bb_pipeline bb_nav bb_picture_sinks bb_gl_frame_renderer bb_overlay bb_overlay_render bb_render_egl bb_route bb_video bb_vision_calib bb_vision_stage bb_common
  PRIVATE ${OpenCV_LIBS} bb_build_flags)
target_include_directories(bb_app SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# bridgebox: for users and development machines, with `bridgebox sim`. On
# the host it is two programs: bridgebox (main_front.cpp: the log decoders,
# linked with the C drivers only) and bridgebox-full beside it (everything;
# the front execs it for every other command). The cross build keeps one
# program named bridgebox: its tests run under qemu-aarch64, which follows
# no execv without the host's binfmt_misc.
set(bb_full_sources main.cpp cmd_sim.cpp cmd_envelope.cpp cmd_vision_eval.cpp replay_report.cpp)
if(CMAKE_CROSSCOMPILING)
  add_executable(bridgebox ${bb_full_sources})
  target_link_libraries(bridgebox PRIVATE bb_app bb_sim bb_eval bb_build_flags)
else()
  add_executable(bridgebox-full ${bb_full_sources})
  target_link_libraries(bridgebox-full PRIVATE bb_app bb_sim bb_eval bb_build_flags)
  add_executable(bridgebox main_front.cpp)
  target_link_libraries(bridgebox PRIVATE bb_cli_base bb_build_flags)
  add_dependencies(bridgebox bridgebox-full)
endif()

# bridgebox-box: what the box runs, without the simulator and the evaluation.
add_executable(bridgebox-box main.cpp not_in_box.cpp)
target_link_libraries(bridgebox-box PRIVATE bb_app bb_build_flags)
