// SPDX-License-Identifier: MIT
// The pipeline's renderer on OpenGL ES: a display (KMS on the box's HDMI,
// or offscreen: Mesa's llvmpipe here) and service/render's OverlayRenderer.
// Each frame is drawn once; KMS shows it, and it is read back only when a
// sink (video, stills) wants the pixels.
#pragma once

#include <bb/pipeline/pipeline.h>
#include <bb/render/display.h>
#include <bb/render/overlay_renderer.h>

#include <memory>
#include <string>

namespace bb::output {

class GlFrameRenderer : public pipeline::FrameRenderer
{
public:
	// Creates the context and the renderer for frames of this size.
	// Returns 0, or -ENODEV (no EGL/GLES 3), -ENOENT (font), -EIO; *why says.
	int init(int width_px, int height_px, std::string *why,
		 render::DisplayKind kind = render::DisplayKind::kOffscreen, const std::string &connector = "");
	// "offscreen: ...", "kms card0 HDMI-A-1 1920x1080@60".
	std::string describe() const { return display_ ? display_->describe() : "none"; }
	int render(const uint8_t *rgb, int width_px, int height_px, const overlay::DrawList &list,
		   std::vector<uint8_t> *out_rgb) override;
	overlay::Vec2 measure(const std::string &utf8, float size_px, bool bold) override;

private:
	std::unique_ptr<render::Display> display_;
	std::unique_ptr<render::OverlayRenderer> r_;
	int w_ = 0, h_ = 0;
};

} // namespace bb::output
