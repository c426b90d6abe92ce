// SPDX-License-Identifier: MIT
// Display back ends on a machine without a GPU: KMS is cleanly absent
// (-ENODEV and a reason), "auto" falls back to offscreen and says why,
// "none" is the null display, and an offscreen display can show a frame.
#include "bb/render/display.h"
#include "bb/render/egl_offscreen.h"
#include "bb/render/overlay_renderer.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

using namespace bb::render;

namespace {

bool haveDri()
{
	for (int k = 0; k < 8; k++)
		if (access(("/dev/dri/card" + std::to_string(k)).c_str(), F_OK) == 0)
			return true;
	return false;
}

// An empty directory standing in for /dev/dri, so the test means the same
// on a machine that does have a GPU.
std::string emptyDriDir()
{
	char tmpl[] = "/tmp/bb-render-dri-XXXXXX";
	const char *d = mkdtemp(tmpl);
	return d ? d : "/nonexistent-dri";
}

} // namespace

TEST(Display, ParseKind)
{
	DisplayKind k = DisplayKind::kNone;
	EXPECT_EQ(parseDisplayKind("auto", &k), 0);
	EXPECT_EQ(k, DisplayKind::kAuto);
	EXPECT_EQ(parseDisplayKind("kms", &k), 0);
	EXPECT_EQ(k, DisplayKind::kKms);
	EXPECT_EQ(parseDisplayKind("offscreen", &k), 0);
	EXPECT_EQ(k, DisplayKind::kOffscreen);
	EXPECT_EQ(parseDisplayKind("none", &k), 0);
	EXPECT_EQ(k, DisplayKind::kNone);
	EXPECT_EQ(parseDisplayKind("hdmi", &k), -EINVAL);
}

TEST(Display, KmsWithoutCardsIsEnodevWithAReason)
{
	const std::string dir = emptyDriDir();
	KmsProbe probe;
	std::string why;
	EXPECT_EQ(probeKms("", &probe, &why, dir), -ENODEV);
	EXPECT_NE(why.find("no " + dir + "/card*"), std::string::npos) << why;
	KmsDisplay kms;
	why.clear();
	EXPECT_EQ(kms.init("HDMI-A-1", &why, dir), -ENODEV);
	EXPECT_FALSE(why.empty());
	EXPECT_EQ(kms.present(0, 16, 16), -ENODEV);
	EXPECT_EQ(kms.makeCurrent(), -ENODEV);
	std::unique_ptr<Display> d;
	EXPECT_EQ(chooseDisplay(DisplayKind::kKms, "", &d, &why, dir), -ENODEV);
	EXPECT_EQ(d, nullptr);
	EXPECT_EQ(why.rfind("kms: no ", 0), 0u) << why;
	std::filesystem::remove(dir);
}

TEST(Display, KmsIsAbsentHere)
{
	if (haveDri())
		GTEST_SKIP() << "this machine has /dev/dri/card*";
	KmsProbe probe;
	std::string why;
	EXPECT_EQ(probeKms("", &probe, &why), -ENODEV);
	EXPECT_EQ(why, "no /dev/dri/card*");
}

TEST(Display, NoneIsTheNullDisplay)
{
	std::unique_ptr<Display> d;
	std::string why;
	ASSERT_EQ(chooseDisplay(DisplayKind::kNone, "", &d, &why), 0);
	ASSERT_NE(d, nullptr);
	EXPECT_STREQ(d->name(), "none");
	EXPECT_FALSE(d->hasGl());
	EXPECT_EQ(d->present(0, 1, 1), 0);
	EXPECT_EQ(why.rfind("none", 0), 0u);
}

TEST(Display, AutoFallsBackToOffscreenWithoutKms)
{
	const std::string dir = emptyDriDir();
	std::unique_ptr<Display> d;
	std::string why;
	const int ret = chooseDisplay(DisplayKind::kAuto, "HDMI-A-1", &d, &why, dir);
	std::filesystem::remove(dir);
	if (ret == -ENODEV)
		GTEST_SKIP() << "no EGL display / OpenGL ES 3.0 context on this machine: " << why;
	ASSERT_EQ(ret, 0) << why;
	ASSERT_NE(d, nullptr);
	EXPECT_STREQ(d->name(), "offscreen");
	EXPECT_TRUE(d->hasGl());
	EXPECT_NE(why.find("kms unavailable (no " + dir + "/card*)"), std::string::npos) << why;
	std::printf("auto: %s\n", why.c_str());
	// And it renders: a renderer in its context, presented.
	ASSERT_EQ(d->makeCurrent(), 0);
	OverlayRenderer r;
	ASSERT_EQ(r.init(64, 48, 4), 0) << r.error();
	r.clearFrame({0, 0, 1, 1});
	ASSERT_EQ(r.render({}), 0);
	EXPECT_EQ(d->present(r.framebuffer(), r.width(), r.height()), 0);
	std::vector<uint8_t> rgb;
	ASSERT_EQ(r.readRgb(&rgb), 0);
	EXPECT_EQ(rgb[2], 255);
	// Letterboxing into a wider target keeps the picture in the middle.
	GLuint tex = 0, fbo = 0;
	ASSERT_EQ(createTexture(GL_RGBA8, 128, 48, GL_NEAREST, &tex), 0);
	ASSERT_EQ(createFramebuffer({Attachment{tex, 0}}, 0, &fbo), 0);
	ASSERT_EQ(blitLetterboxed(r.framebuffer(), 64, 48, fbo, 128, 48), 0);
	ASSERT_EQ(readRgb(fbo, 0, 128, 48, &rgb), 0);
	EXPECT_EQ(rgb[(24 * 128 + 10) * 3 + 2], 0) << "left bar";
	EXPECT_EQ(rgb[(24 * 128 + 64) * 3 + 2], 255) << "picture";
	glDeleteFramebuffers(1, &fbo);
	glDeleteTextures(1, &tex);
}

TEST(Display, AutoPrefersOffscreenHereToo)
{
	// The real /dev/dri: on this machine (no GPU) auto must also pick
	// offscreen, saying that there is no card.
	if (haveDri())
		GTEST_SKIP() << "this machine has /dev/dri/card*";
	std::unique_ptr<Display> d;
	std::string why;
	const int ret = chooseDisplay(DisplayKind::kAuto, "", &d, &why);
	if (ret == -ENODEV)
		GTEST_SKIP() << "no EGL here either: " << why;
	ASSERT_EQ(ret, 0);
	EXPECT_STREQ(d->name(), "offscreen");
	EXPECT_NE(why.find("no /dev/dri/card*"), std::string::npos) << why;
}
