# SPDX-License-Identifier: MIT
# Needs FFmpeg for the writer and, independently, for decoding its output.
if(TARGET bb_video)
  bb_add_gtest(video_writer SOURCES test_video_writer.cpp LIBS bb_video PkgConfig::BB_FFMPEG)
endif()
