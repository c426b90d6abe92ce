// SPDX-License-Identifier: MIT
// GLSL ES 3.00 sources of bb_overlay_render, private.
#pragma once

namespace bb::render::shaders {

// Vertices in output pixels (draw_list.h convention: centres on integers,
// y down) to clip space; GL row 0 is the bottom image row.
constexpr const char *kQuadVs = R"(#version 300 es
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_colour;
void main() {
	v_uv = a_uv;
	v_colour = a_colour;
	gl_Position = vec4((a_pos.x + 0.5) * 2.0 / u_size.x - 1.0, 1.0 - (a_pos.y + 0.5) * 2.0 / u_size.y, 0.0, 1.0);
}
)";

constexpr const char *kColourFs = R"(#version 300 es
precision mediump float;
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

// Background and insets: the camera frame as RGB.
constexpr const char *kTextureFs = R"(#version 300 es
precision highp float;
uniform sampler2D u_tex;
in vec2 v_uv;
out vec4 o_colour;
void main() { o_colour = vec4(texture(u_tex, v_uv).rgb, 1.0); }
)";

// Glyphs: the atlas holds coverage; it scales the text colour's alpha.
constexpr const char *kGlyphFs = R"(#version 300 es
precision highp float;
uniform sampler2D u_atlas;
in vec2 v_uv;
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour.rgb, v_colour.a * texture(u_atlas, v_uv).r); }
)";

// A triangle covering the viewport, for the conversion passes.
constexpr const char *kFullscreenVs = R"(#version 300 es
void main() {
	gl_Position = vec4(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0, 0.0, 1.0);
}
)";

// BT.601 limited range in OpenCV's 20-bit fixed point, integer for integer
// (drivers/camera/convert.c), so the GPU and CPU conversions agree exactly.
// GLSL ES 3.00 >> on int extends the sign, like the C code on our compilers.
#define BB_YUV_TO_RGB_GLSL                                                                            \
	"const int CY = 1220542, CUB = 2116026, CUG = -409993, CVG = -852492, CVR = 1673527;\n"      \
	"const int HALF = 1 << 19;\n"                                                                \
	"vec4 yuv2rgb(int y, int u, int v) {\n"                                                      \
	"	int yy = max(y - 16, 0) * CY; u -= 128; v -= 128;\n"                                  \
	"	ivec3 c = ivec3(yy + HALF + CVR * v, yy + HALF + CVG * v + CUG * u, yy + HALF + CUB * u) >> 20;\n" \
	"	return vec4(vec3(clamp(c, 0, 255)) / 255.0, 1.0);\n"                                  \
	"}\n"

// YUYV as an RGBA8UI texture of width/2 texels: Y0 U Y1 V. Texture row r is
// image row r, and the output's row r too (no flip in conversion).
constexpr const char *kYuyvFs = "#version 300 es\n"
				"precision highp float;\nprecision highp int;\nprecision highp usampler2D;\n"
				"uniform usampler2D u_yuyv;\nout vec4 o_colour;\n" BB_YUV_TO_RGB_GLSL
				"void main() {\n"
				"	ivec2 p = ivec2(gl_FragCoord.xy);\n"
				"	uvec4 t = texelFetch(u_yuyv, ivec2(p.x >> 1, p.y), 0);\n"
				"	int y = int((p.x & 1) == 0 ? t.r : t.b);\n"
				"	o_colour = yuv2rgb(y, int(t.g), int(t.a));\n"
				"}\n";

// NV12: Y as R8UI, interleaved Cb Cr as RG8UI at half size, taken from the
// 2x2 block without interpolation (as OpenCV does).
constexpr const char *kNv12Fs = "#version 300 es\n"
				"precision highp float;\nprecision highp int;\nprecision highp usampler2D;\n"
				"uniform usampler2D u_y;\nuniform usampler2D u_uv;\nout vec4 o_colour;\n" BB_YUV_TO_RGB_GLSL
				"void main() {\n"
				"	ivec2 p = ivec2(gl_FragCoord.xy);\n"
				"	uint y = texelFetch(u_y, p, 0).r;\n"
				"	uvec2 c = texelFetch(u_uv, p >> 1, 0).rg;\n"
				"	o_colour = yuv2rgb(int(y), int(c.r), int(c.g));\n"
				"}\n";

#undef BB_YUV_TO_RGB_GLSL

} // namespace bb::render::shaders
