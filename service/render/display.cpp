// SPDX-License-Identifier: MIT
// The offscreen and null displays, and the choice between back ends.
#include "bb/render/display.h"

#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"

#include <cerrno>

namespace bb::render {

OffscreenDisplay::OffscreenDisplay() : egl_(std::make_unique<EglOffscreen>()) {}
OffscreenDisplay::~OffscreenDisplay() = default;

int OffscreenDisplay::init(std::string *why)
{
	const int ret = egl_->init();
	if (ret < 0 && why)
		*why = "no EGL display / OpenGL ES 3.0 context";
	return ret;
}

int OffscreenDisplay::makeCurrent() { return egl_->makeCurrent(); }

// Nothing to show: the caller reads the renderer's framebuffer back. A
// glFlush keeps the offscreen pipeline's latency like a display's.
int OffscreenDisplay::present(GLuint, int, int)
{
	if (!egl_->valid())
		return -ENODEV;
	glFlush();
	return 0;
}

std::string OffscreenDisplay::describe() const
{
	return "offscreen EGL (" + (egl_->valid() ? egl_->renderer() : std::string("not initialised")) + ")";
}

int parseDisplayKind(const std::string &text, DisplayKind *kind)
{
	static const struct {
		const char *name;
		DisplayKind kind;
	} kNames[] = {{"auto", DisplayKind::kAuto},
		      {"kms", DisplayKind::kKms},
		      {"offscreen", DisplayKind::kOffscreen},
		      {"none", DisplayKind::kNone}};
	for (const auto &n : kNames)
		if (text == n.name) {
			*kind = n.kind;
			return 0;
		}
	return -EINVAL;
}

int chooseDisplay(DisplayKind kind, const std::string &connector, std::unique_ptr<Display> *out, std::string *why,
		  const std::string &dri_dir)
{
	if (!out)
		return -EINVAL;
	out->reset();
	std::string reason;
	if (kind == DisplayKind::kNone) {
		*out = std::make_unique<NullDisplay>();
		if (why)
			*why = "none: rendering disabled by configuration";
		return 0;
	}
	if (kind == DisplayKind::kKms || kind == DisplayKind::kAuto) {
		// Probe first: in auto mode a box without a monitor must not be
		// left with a half-initialised KMS display.
		KmsProbe probe;
		int ret = probeKms(connector, &probe, &reason, dri_dir);
		if (ret == 0) {
			auto kms = std::make_unique<KmsDisplay>();
			ret = kms->init(connector, &reason, dri_dir);
			if (ret == 0) {
				if (why)
					*why = "kms: " + kms->describe();
				*out = std::move(kms);
				return 0;
			}
		}
		if (kind == DisplayKind::kKms) {
			if (why)
				*why = "kms: " + reason;
			return ret;
		}
	}
	auto off = std::make_unique<OffscreenDisplay>();
	std::string off_why;
	const int ret = off->init(&off_why);
	if (why) {
		if (ret < 0)
			*why = "offscreen: " + off_why;
		else if (kind == DisplayKind::kAuto)
			*why = "offscreen: kms unavailable (" + reason + "); " + off->describe();
		else
			*why = "offscreen: " + off->describe();
	}
	if (ret == 0)
		*out = std::move(off);
	return ret;
}

} // namespace bb::render
