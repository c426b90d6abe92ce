# SPDX-License-Identifier: MIT
# The overlay renderer (service/render): text measuring without GL, then on
# llvmpipe (label gl) every DrawList primitive as pixel facts, YUV shader
# conversion vs bb_camera, a golden PNG, and the display back ends without
# a GPU. Plus render_overlay_demo: golden writer and benchmark (not a test).
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

bb_add_gtest(render_font SOURCES test_font.cpp LIBS bb_render_text)
bb_add_gtest(render_overlay SOURCES test_overlay_render.cpp LIBS bb_overlay_render bb_camera LABELS gl)
bb_add_gtest(render_frame_yuv SOURCES test_frame_yuv.cpp LIBS bb_overlay_render bb_camera LABELS gl)
bb_add_gtest(render_golden SOURCES test_golden.cpp LIBS bb_overlay_render bb_camera PkgConfig::LIBPNG LABELS gl)
bb_add_gtest(render_display SOURCES test_display.cpp LIBS bb_overlay_render LABELS gl)
set_target_properties(render_font render_overlay render_frame_yuv render_golden render_display PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

add_executable(render_overlay_demo render_overlay_demo.cpp)
target_link_libraries(render_overlay_demo PRIVATE bb_overlay_render bb_camera PkgConfig::LIBPNG bb_build_flags)
set_target_properties(render_overlay_demo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
