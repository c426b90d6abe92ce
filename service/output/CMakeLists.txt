# SPDX-License-Identifier: MIT
# bb_video: RGB frames -> H.264 (libx264) or MPEG-4 part 2 in MP4/Matroska,
# through FFmpeg's libraries (docs/NAV.md, "Video writer"). FFmpeg is
# optional: without its development packages bb_video is not built.
pkg_check_modules(BB_FFMPEG IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)
if(NOT BB_FFMPEG_FOUND)
  message(STATUS "bb_video: FFmpeg (libavformat, libavcodec, libswscale, libavutil) not found; not built")
  return()
endif()

add_library(bb_video STATIC av_error.cpp video_writer.cpp)
target_include_directories(bb_video PUBLIC include)
target_link_libraries(bb_video PRIVATE PkgConfig::BB_FFMPEG bb_build_flags)
set_target_properties(bb_video PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)

# The video and stills sink of `run --out` and `replay --out`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(bb_picture_sinks STATIC video_still_sink.cpp)
target_include_directories(bb_picture_sinks PUBLIC include)
target_include_directories(bb_picture_sinks SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_picture_sinks PUBLIC bb_video bb_pipeline PRIVATE ${OpenCV_LIBS} bb_build_flags)
set_target_properties(bb_picture_sinks PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
