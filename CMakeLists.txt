# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(bridgebox VERSION 0.1.0 LANGUAGES C CXX)

option(BB_BUILD_TESTS "Build the tests" ON)
option(BB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BB_WERROR "Treat warnings as errors" OFF)
option(BB_FUZZ "Build the libFuzzer harnesses (clang only; make test-fuzz)" OFF)
option(BB_BUILD_BENCH "Build the benchmark programs (make bench)" ON)
# Which unit suites to build: "all" (the host build) or "input" (the
# sanitizer and QEMU builds of `make test`: every suite of code that takes
# outside data or runs on the box's input path, and every replay test; the
# simulator's, renderer's and the filter's own statistical suites run once,
# in the host build). docs/TESTING.md says why.
set(BB_TEST_SET "all" CACHE STRING "all | input")
set_property(CACHE BB_TEST_SET PROPERTY STRINGS all input)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings and sanitizers go on an interface target every module links, so
# they do not leak into CMAKE_C_FLAGS of consumers.
add_library(bb_build_flags INTERFACE)
target_compile_options(bb_build_flags INTERFACE -Wall -Wextra
  $<$<BOOL:${BB_WERROR}>:-Werror>)
if(BB_SANITIZE)
  target_compile_options(bb_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(bb_build_flags INTERFACE -fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geocentric.hpp REQUIRED)
add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  IMPORTED_LOCATION ${GEOGRAPHICLIB_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${GEOGRAPHICLIB_INCLUDE_DIR})

add_subdirectory(drivers)
add_subdirectory(service)
if(BB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(BB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
