# SPDX-License-Identifier: MIT
# bb_render_egl: headless OpenGL ES 3.0 on EGL (surfaceless platform, pbuffer
# fallback) plus the small GL helpers every offscreen renderer needs:
# shaders, FBOs, readback. Used by the simulator and the overlay renderer.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
pkg_check_modules(GBM REQUIRED IMPORTED_TARGET gbm)

add_library(bb_render_egl STATIC egl_offscreen.cpp)
target_include_directories(bb_render_egl PUBLIC include)
target_link_libraries(bb_render_egl PUBLIC PkgConfig::EGL PkgConfig::GLESV2 PRIVATE bb_build_flags)
set_target_properties(bb_render_egl PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON)

# The DrawList types (service/overlay/include/bb/overlay/draw_list.h) are
# header-only data; no target owns them yet, so the path is named here.
set(BB_OVERLAY_TYPES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../overlay/include)

# bb_render_text: FreeType text measuring and the glyph atlas, no GL, so the
# overlay composer can measure labels exactly as they will be drawn.
add_library(bb_render_text STATIC font.cpp glyph_atlas.cpp utf8.cpp)
target_include_directories(bb_render_text PUBLIC include ${BB_OVERLAY_TYPES_DIR})
target_link_libraries(bb_render_text PRIVATE PkgConfig::FREETYPE bb_build_flags)
set_target_properties(bb_render_text PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON)

# bb_overlay_render: camera frame + DrawList -> image (GLES 3.0), and the
# displays that show it (KMS/GBM/EGL, offscreen EGL, none).
add_library(bb_overlay_render STATIC overlay_renderer.cpp frame_texture.cpp tessellate.cpp
  display.cpp kms_display.cpp)
target_include_directories(bb_overlay_render PUBLIC include)
target_link_libraries(bb_overlay_render
  PUBLIC bb_render_text bb_render_egl
  PRIVATE bb_camera PkgConfig::DRM PkgConfig::GBM bb_build_flags)
set_target_properties(bb_overlay_render PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON)
