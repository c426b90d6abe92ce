# SPDX-License-Identifier: MIT
# Frame sources behind one interface (V4L2, libcamera, replay) and frame
# recording (docs/CAMERA.md). TurboJPEG is private: it never appears in the
# public headers.
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

add_library(bb_capture STATIC
  v4l2_frame_source.cpp
  replay_frame_source.cpp
  frame_encoder.cpp
  frame_decoder.cpp
  frame_message.cpp
  source_factory.cpp)
target_include_directories(bb_capture PUBLIC include)
target_link_libraries(bb_capture
  PUBLIC bb_camera bb_log bb_config
  PRIVATE PkgConfig::TURBOJPEG bb_build_flags)
if(TARGET bb_camera_libcamera)
  target_sources(bb_capture PRIVATE libcamera_frame_source.cpp)
  target_link_libraries(bb_capture PUBLIC bb_camera_libcamera)
endif()
set_target_properties(bb_capture PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
