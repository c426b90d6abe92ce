// SPDX-License-Identifier: MIT
// Where the overlay goes: a Display owns the EGL context the renderer draws
// with and shows finished frames. One small interface, one file per back
// end (house style 3.5), the null back end always there:
//   KmsDisplay        DRM/KMS + GBM + EGL on /dev/dri/card*: full screen on
//                     a connector (HDMI on the Pi), no X, no Wayland
//   OffscreenDisplay  EglOffscreen (surfaceless EGL, llvmpipe works); frames
//                     are read back with OverlayRenderer::readRgb()
//   NullDisplay       no GL at all; present() does nothing
// chooseDisplay() picks one from configuration ("auto" prefers KMS).
// Errors: 0 / -errno: -ENODEV (no device, connector or EGL), -EINVAL,
// -EIO (a DRM/EGL call failed), -ETIMEDOUT (no page flip event in time).
// Thread-safety: one thread, the rendering one.
#pragma once

#include <GLES3/gl3.h>

#include <cerrno>
#include <memory>
#include <string>

namespace bb::render {

class Display {
public:
	virtual ~Display() = default;
	virtual const char *name() const = 0; // "kms", "offscreen", "none"
	// False for the null display: nothing can be rendered.
	virtual bool hasGl() const = 0;
	virtual int makeCurrent() = 0;
	// The screen mode (0 x 0 for offscreen and none).
	virtual int width() const = 0;
	virtual int height() const = 0;
	// Shows framebuffer (width x height, e.g. OverlayRenderer::framebuffer())
	// scaled to fit the screen; waits for the page flip on KMS.
	virtual int present(GLuint framebuffer, int width_px, int height_px) = 0;
	// One line for the log: "kms card0 HDMI-A-1 1920x1080@60", ...
	virtual std::string describe() const = 0;
};

class NullDisplay : public Display {
public:
	const char *name() const override { return "none"; }
	bool hasGl() const override { return false; }
	int makeCurrent() override { return -ENODEV; }
	int width() const override { return 0; }
	int height() const override { return 0; }
	int present(GLuint, int, int) override { return 0; }
	std::string describe() const override { return "none (rendering off)"; }
};

class EglOffscreen;

class OffscreenDisplay : public Display {
public:
	OffscreenDisplay();
	~OffscreenDisplay() override;
	// Errors: -ENODEV (no EGL display / ES 3 context).
	int init(std::string *why = nullptr);
	const char *name() const override { return "offscreen"; }
	bool hasGl() const override { return true; }
	int makeCurrent() override;
	int width() const override { return 0; }
	int height() const override { return 0; }
	int present(GLuint framebuffer, int width_px, int height_px) override;
	std::string describe() const override;

private:
	std::unique_ptr<EglOffscreen> egl_;
};

// What a look at /dev/dri found: the first card with a usable connector.
struct KmsProbe {
	std::string card;      // "/dev/dri/card0"
	std::string connector; // "HDMI-A-1"
	int width_px = 0, height_px = 0, refresh_hz = 0; // preferred mode
};

// Finds a connected connector (named, e.g. "HDMI-A-1", or the first
// connected one) with a mode, without taking the display. dri_dir is
// "/dev/dri" except in tests. Errors: -ENODEV with why = "no /dev/dri/card*",
// "no connected connector on card0 (HDMI-A-1: disconnected)", ...
int probeKms(const std::string &connector, KmsProbe *out, std::string *why, const std::string &dri_dir = "/dev/dri");

class KmsDisplay : public Display {
public:
	KmsDisplay();
	~KmsDisplay() override; // restores the CRTC that was there before
	// Opens the card, takes the connector's preferred mode, creates a GBM
	// surface with an EGL window surface on it (ES 3.0 context, current on
	// return). Needs DRM master: no other compositor on that card. Errors:
	// -ENODEV (see probeKms; no GBM/EGL), -EACCES, -EIO; *why explains.
	int init(const std::string &connector, std::string *why = nullptr, const std::string &dri_dir = "/dev/dri");
	const char *name() const override { return "kms"; }
	bool hasGl() const override { return true; }
	int makeCurrent() override;
	int width() const override;
	int height() const override;
	// Blits, swaps, puts the new buffer on screen (drmModeSetCrtc the first
	// time, then drmModePageFlip) and waits up to 100 ms for the flip.
	int present(GLuint framebuffer, int width_px, int height_px) override;
	std::string describe() const override;

private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

enum class DisplayKind { kAuto, kKms, kOffscreen, kNone };

// "auto", "kms", "offscreen", "none". Errors: -EINVAL.
int parseDisplayKind(const std::string &text, DisplayKind *kind);

// Creates and initialises the display of that kind. kAuto takes KMS when
// probeKms() finds a connected display and KMS comes up, else offscreen;
// *why (when not null) says which was chosen and why, e.g. "offscreen:
// kms unavailable (no /dev/dri/card*)". Errors: those of the chosen back
// end (kAuto: of offscreen when both fail).
int chooseDisplay(DisplayKind kind, const std::string &connector, std::unique_ptr<Display> *out, std::string *why,
		  const std::string &dri_dir = "/dev/dri");

} // namespace bb::render
