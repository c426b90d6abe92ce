# SPDX-License-Identifier: MIT
# Hardware-facing C11 libraries. No service logic, no threads, no YAML.
add_library(bb_common STATIC common/time.c common/err.c)
target_include_directories(bb_common PUBLIC common/include)
target_link_libraries(bb_common PRIVATE bb_build_flags)
set_target_properties(bb_common PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

add_subdirectory(serial)
add_subdirectory(imu)
add_subdirectory(nmea)
add_subdirectory(ais)
add_subdirectory(gpio)
add_subdirectory(camera)
