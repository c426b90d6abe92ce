// SPDX-License-Identifier: MIT
#include <bb/output/gl_frame_renderer.h>

#include <bb/camera.h>

#include <cerrno>

namespace bb::output {

int GlFrameRenderer::init(int width_px, int height_px, std::string *why, render::DisplayKind kind,
			  const std::string &connector)
{
	int ret = render::chooseDisplay(kind, connector, &display_, why);
	if (ret < 0)
		return ret;
	if (!display_->hasGl()) {
		*why = "display none: nothing is rendered";
		return -ENODEV;
	}
	r_ = std::make_unique<render::OverlayRenderer>();
	ret = r_->init(width_px, height_px, 4);
	if (ret < 0) {
		*why = r_->error();
		return ret;
	}
	w_ = width_px;
	h_ = height_px;
	return 0;
}

int GlFrameRenderer::render(const uint8_t *rgb, int width_px, int height_px, const overlay::DrawList &list,
			    std::vector<uint8_t> *out_rgb)
{
	if (!r_ || width_px != w_ || height_px != h_)
		return -EINVAL;
	display_->makeCurrent();
	int ret;
	if (rgb) {
		ret = r_->setFrame(rgb, BB_CAMERA_FOURCC_RGB3, width_px, height_px, width_px * 3);
		if (ret < 0)
			return ret;
	} else {
		r_->clearFrame({0.08f, 0.12f, 0.16f, 1});
	}
	ret = r_->render(list);
	if (ret < 0 && ret != -ENOSPC)
		return ret;
	if (std::string(display_->name()) == "kms" && (ret = display_->present(r_->framebuffer(), w_, h_)) < 0)
		return ret;
	return out_rgb ? r_->readRgb(out_rgb) : 0;
}

overlay::Vec2 GlFrameRenderer::measure(const std::string &utf8, float size_px, bool bold)
{
	if (!r_)
		return {};
	const render::TextSize s = r_->font().measure(utf8, size_px, bold);
	return {s.width_px, s.height_px};
}

} // namespace bb::output
