# SPDX-License-Identifier: MIT
# IMU drivers over Linux i2c-dev (docs/IMU.md). icm42688_fifo.c is the pure
# packet codec shared with the simulator; imu_clock.c and imu_timestamper.c
# are the pure burst -> sample conversion that replay reruns.
add_library(bb_imu STATIC
  icm42688_fifo.c
  icm42688.c
  i2c_bus.c
  i2c_dev.c
  imu.c
  imu_clock.c
  imu_probe.c
  imu_timestamper.c)
target_include_directories(bb_imu PUBLIC include)
target_link_libraries(bb_imu PUBLIC bb_common PRIVATE bb_build_flags m)
# No FMA contraction: replay on another machine (x86 vs aarch64) must give
# the same timestamps bit for bit.
target_compile_options(bb_imu PRIVATE -ffp-contract=off)
set_target_properties(bb_imu PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
