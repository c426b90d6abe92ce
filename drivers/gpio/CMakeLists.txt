# SPDX-License-Identifier: MIT
# GPIO: edge events (PPS, data-ready) and outputs (status LED, LED target).
#
# The character-device backend is one file. Debian 12 ships libgpiod 1.6
# (gpiod_v1.c); for libgpiod 2 add gpiod_v2.c with the same ops and it is
# picked here by version. Nothing else depends on the library version.
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)
if(GPIOD_VERSION VERSION_LESS 2)
  set(BB_GPIO_CDEV_SRC gpiod_v1.c)
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpiod_v2.c)
  set(BB_GPIO_CDEV_SRC gpiod_v2.c)
else()
  message(FATAL_ERROR "libgpiod ${GPIOD_VERSION} found; drivers/gpio has only the v1 backend "
    "(gpiod_v1.c). Write gpiod_v2.c (see docs/GPIO.md) or build against libgpiod 1.6.")
endif()

add_library(bb_gpio STATIC
  chip.c
  list_chips.c
  event_clock.c
  ${BB_GPIO_CDEV_SRC}
  sim_chip.c
  edge_reader.c
  status_led.c
  led_target.c
  pps_discipline.c)
target_include_directories(bb_gpio PUBLIC include)
target_link_libraries(bb_gpio PUBLIC bb_common PRIVATE PkgConfig::GPIOD bb_build_flags m)
set_target_properties(bb_gpio PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
