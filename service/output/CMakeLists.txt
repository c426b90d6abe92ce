# SPDX-License-Identifier: MIT
# The pipeline's renderer on OpenGL ES (a display and the overlay renderer),
# for `run` and `replay --out`; it needs no FFmpeg.
add_library(bb_gl_frame_renderer STATIC gl_frame_renderer.cpp)
target_include_directories(bb_gl_frame_renderer PUBLIC include)
target_link_libraries(bb_gl_frame_renderer PUBLIC bb_pipeline bb_overlay_render PRIVATE bb_camera bb_build_flags)
set_target_properties(bb_gl_frame_renderer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)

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

# The video and stills sink of `run --out` and `replay --out`, and the
# renderer and summary.txt of `replay --out`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(bb_picture_sinks STATIC video_still_sink.cpp replay_out.cpp)
target_include_directories(bb_picture_sinks PUBLIC include)
target_include_directories(bb_picture_sinks SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_picture_sinks PUBLIC bb_video bb_pipeline PRIVATE bb_gl_frame_renderer ${OpenCV_LIBS} bb_build_flags)
set_target_properties(bb_picture_sinks PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)

