# SPDX-License-Identifier: MIT
# Camera capture: V4L2, libcamera, pixel format conversion (docs/CAMERA.md).
#
# bb_camera (C11): V4L2 capture and enumeration behind an ops table at the
# ioctl boundary, and YUYV/NV12 -> RGB conversion.
add_library(bb_camera STATIC v4l2.c v4l2_enum.c v4l2_io.c v4l2_time.c convert.c)
target_include_directories(bb_camera PUBLIC include)
target_link_libraries(bb_camera PUBLIC bb_common PRIVATE bb_build_flags m)
set_target_properties(bb_camera PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)

# bb_camera_libcamera: the libcamera back end. libcamera is a C++ API only,
# so this one file is C++17, behind the same kind of C interface
# (bb/libcamera_capture.h) as the V4L2 driver. Optional: skipped when
# pkg-config cannot find libcamera (BB_WITH_LIBCAMERA=AUTO), required with ON.
set(BB_WITH_LIBCAMERA AUTO CACHE STRING "Build the libcamera camera back end (AUTO, ON, OFF)")
set_property(CACHE BB_WITH_LIBCAMERA PROPERTY STRINGS AUTO ON OFF)
if(NOT BB_WITH_LIBCAMERA STREQUAL "OFF")
  if(BB_WITH_LIBCAMERA STREQUAL "ON")
    pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET libcamera)
  else()
    pkg_check_modules(LIBCAMERA IMPORTED_TARGET libcamera)
  endif()
endif()
if(LIBCAMERA_FOUND)
  add_library(bb_camera_libcamera STATIC libcamera_source.cpp)
  target_include_directories(bb_camera_libcamera PUBLIC include)
  target_link_libraries(bb_camera_libcamera PUBLIC bb_common PRIVATE PkgConfig::LIBCAMERA bb_build_flags)
  set_target_properties(bb_camera_libcamera PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_definitions(bb_camera_libcamera INTERFACE BB_HAVE_LIBCAMERA=1)
  message(STATUS "camera: libcamera ${LIBCAMERA_VERSION} back end enabled")
else()
  message(STATUS "camera: libcamera not found (or BB_WITH_LIBCAMERA=OFF); libcamera back end skipped")
endif()
