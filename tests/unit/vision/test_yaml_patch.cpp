// SPDX-License-Identifier: MIT
// The text edit of installation.camera: only the keys set change, every
// other byte (comments, layout) stays; what it cannot edit safely it
// refuses; and the diff shown to the installer.
#include <bb/vision/yaml_patch.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <random>

namespace bb::vision {
namespace {

const std::vector<std::string> kCamera = {"installation", "camera"};

std::string edit(const std::string &text, const std::vector<YamlEdit> &edits, int *ret = nullptr)
{
	std::string out, why;
	const int r = setBlockKeys(text, kCamera, edits, &out, &why);
	if (ret)
		*ret = r;
	return r == 0 ? out : "error: " + why;
}

const std::string kDefaultLike = "version: 1\n"
				 "\n"
				 "installation:\n"
				 "  camera:\n"
				 "    image_size_px: [1920, 1080]\n"
				 "    intrinsics_px: [1000, 1000, 960, 540]  # placeholder: calibrate\n"
				 "    # the lens\n"
				 "    distortion: [0, 0, 0, 0, 0]\n"
				 "    p_s_sc_m: [0, 0, 0]\n"
				 "    R_s_c:                                  # looking straight ahead\n"
				 "      - [ 0,  0, 1]\n"
				 "      - [-1,  0, 0]\n"
				 "      - [ 0, -1, 0]\n"
				 "  ship:\n"
				 "    length_m: 100\n";

const YamlEdit kRot{"R_s_c", "[[0, 0, 1], [-1, 0, 0], [0, -1.5, 0]]", {"[0, 0, 1]", "[-1, 0, 0]", "[0, -1.5, 0]"}};

TEST(YamlPatch, OnlyTheKeysSetChange)
{
	EXPECT_EQ(edit(kDefaultLike, {{"intrinsics_px", "[536.1, 536.2, 342.3, 235.5]", {}},
				      {"image_size_px", "[640, 480]", {}},
				      kRot}),
		  "version: 1\n"
		  "\n"
		  "installation:\n"
		  "  camera:\n"
		  "    image_size_px: [640, 480]\n"
		  "    intrinsics_px: [536.1, 536.2, 342.3, 235.5]  # placeholder: calibrate\n"
		  "    # the lens\n"
		  "    distortion: [0, 0, 0, 0, 0]\n"
		  "    p_s_sc_m: [0, 0, 0]\n"
		  "    R_s_c:                                  # looking straight ahead\n"
		  "      - [0, 0, 1]\n"
		  "      - [-1, 0, 0]\n"
		  "      - [0, -1.5, 0]\n"
		  "  ship:\n"
		  "    length_m: 100\n");
	// The same values again: the same bytes.
	const std::string once = edit(kDefaultLike, {kRot});
	EXPECT_EQ(edit(once, {kRot}), once);
}

TEST(YamlPatch, FlowValuesStayFlowAndMultiLineOnesBecomeOneLine)
{
	EXPECT_EQ(edit("version: 1\ninstallation:\n    camera:\n        R_s_c: [[1, 0, 0],\n                [0, 1, 0], [0, 0, 1]] # c\n        p_s_sc_m: [1, 2, 3]\n",
		       {kRot, {"p_s_sc_m", "[4, 5, 6]", {}}}),
		  "version: 1\ninstallation:\n    camera:\n        R_s_c: [[0, 0, 1], [-1, 0, 0], [0, -1.5, 0]] # c\n        p_s_sc_m: [4, 5, 6]\n");
	// A vector written as a block sequence becomes a flow one on the key's line.
	EXPECT_EQ(edit("installation:\n  camera:\n    distortion:   # lens\n    - 0\n    - 0\n    - 0\n    - 0\n    - 0\nversion: 1\n",
		       {{"distortion", "[0.1, 0, 0, 0, 0]", {}}}),
		  "installation:\n  camera:\n    distortion: [0.1, 0, 0, 0, 0]  # lens\nversion: 1\n");
}

TEST(YamlPatch, MissingKeysAndMappingsAreAdded)
{
	EXPECT_EQ(edit("version: 1\n", {{"image_size_px", "[640, 480]", {}}, kRot}),
		  "version: 1\ninstallation:\n  camera:\n    image_size_px: [640, 480]\n    R_s_c:\n      - [0, 0, 1]\n"
		  "      - [-1, 0, 0]\n      - [0, -1.5, 0]\n");
	EXPECT_EQ(edit("version: 1\ninstallation:\n    ship:\n        length_m: 50  # m\n# end\n",
		       {{"distortion", "[1, 2, 3, 4, 5]", {}}}),
		  "version: 1\ninstallation:\n    ship:\n        length_m: 50  # m\n    camera:\n        distortion: [1, 2, 3, 4, 5]\n# end\n");
	EXPECT_EQ(edit("version: 1\ninstallation:\n  camera:\n    p_s_sc_m: [0, 0, 0]\n\nsensors: {}\n",
		       {{"distortion", "[1, 2, 3, 4, 5]", {}}}),
		  "version: 1\ninstallation:\n  camera:\n    p_s_sc_m: [0, 0, 0]\n    distortion: [1, 2, 3, 4, 5]\n\nsensors: {}\n");
	// An empty camera: mapping (null) gets its keys below it.
	EXPECT_EQ(edit("installation:\n  camera:\n  ship: {}\n", {{"distortion", "[1, 2, 3, 4, 5]", {}}}),
		  "installation:\n  camera:\n    distortion: [1, 2, 3, 4, 5]\n  ship: {}\n");
}

TEST(YamlPatch, LineEndsAndAMissingFinalNewlineAreKept)
{
	EXPECT_EQ(edit("version: 1\r\ninstallation:\r\n  camera:\r\n    p_s_sc_m: [0, 0, 0]", {{"p_s_sc_m", "[1, 2, 3]", {}}}),
		  "version: 1\r\ninstallation:\r\n  camera:\r\n    p_s_sc_m: [1, 2, 3]");
}

TEST(YamlPatch, WhatItCannotEditSafelyIsRefused)
{
	int r = 0;
	EXPECT_EQ(edit("version: 1\ninstallation: {camera: {p_s_sc_m: [0, 0, 0]}}\n", {kRot}, &r),
		  "error: line 2: 'installation' has an anchor, alias, tag, flow mapping or block scalar");
	EXPECT_EQ(r, -EPROTO);
	EXPECT_EQ(edit("installation:\n  camera: &cam\n    p_s_sc_m: [0, 0, 0]\n", {kRot}, &r).rfind("error: line 2", 0), 0u);
	EXPECT_EQ(edit("installation:\n  camera:\n    R_s_c: !!seq [1]\n", {kRot}, &r).rfind("error: line 3", 0), 0u);
	EXPECT_EQ(edit("installation:\n  camera:\n    R_s_c: [1, 2\n", {kRot}, &r), "error: line 3: 'R_s_c': unclosed '['");
	EXPECT_EQ(edit("installation:\n  camera:\n    R_s_c: [1]\n  camera:\n    R_s_c: [1]\n", {kRot}, &r),
		  "error: line 4: 'camera' appears twice");
	EXPECT_EQ(edit("version: 1\n---\nversion: 1\n", {kRot}, &r), "error: line 2: a second YAML document");
	EXPECT_EQ(edit("installation:\n\tcamera:\n", {kRot}, &r), "error: line 2: a tab in the indentation");
	std::string out, why;
	EXPECT_EQ(setBlockKeys("a: 1\n", {}, {kRot}, &out, &why), -EINVAL);
}

TEST(YamlPatch, GarbageNeverCrashes)
{
	std::mt19937 rng(7);
	const char alphabet[] = "installation:camera R_s_c[]{}#-&*!|>'\"\n\r\t 01,";
	for (int i = 0; i < 300; i++) {
		std::string t;
		const int n = int(rng() % 400);
		for (int k = 0; k < n; k++)
			t += alphabet[rng() % (sizeof alphabet - 1)];
		std::string out, why;
		setBlockKeys(t, kCamera, {kRot, {"p_s_sc_m", "[1, 2, 3]", {}}}, &out, &why);
		unifiedDiff(t, out, "a", "b");
	}
}

TEST(YamlPatch, UnifiedDiff)
{
	EXPECT_EQ(unifiedDiff("a\nb\n", "a\nb\n", "x", "y"), "");
	EXPECT_EQ(unifiedDiff("1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n", "1\n2\n3\nfour\n5\n6\n7\n8\nnine\n10\n", "old", "new", 1),
		  "--- old\n+++ new\n"
		  "@@ -3,3 +3,3 @@\n 3\n-4\n+four\n 5\n"
		  "@@ -8,3 +8,3 @@\n 8\n-9\n+nine\n 10\n");
	EXPECT_EQ(unifiedDiff("1\n2\n3\n", "1\n2\n2.5\n3\n", "a", "b"), "--- a\n+++ b\n@@ -1,3 +1,4 @@\n 1\n 2\n+2.5\n 3\n");
	EXPECT_EQ(unifiedDiff("", "version: 1\n", "/dev/null", "b"), "--- /dev/null\n+++ b\n@@ -0,0 +1,1 @@\n+version: 1\n");
}

} // namespace
} // namespace bb::vision
