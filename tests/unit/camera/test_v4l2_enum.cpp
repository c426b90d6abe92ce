// SPDX-License-Identifier: MIT
// Enumeration for `bridgebox probe`: QUERYCAP + ENUM_FMT / FRAMESIZES /
// FRAMEINTERVALS into struct bb_v4l2_device_info, and the /dev scan.
#include "fake_v4l2.h"

#include <bb/v4l2_capture.h>

#include <gtest/gtest.h>

#include <dirent.h>
#include <fstream>
#include <memory>
#include <stdlib.h>
#include <unistd.h>

using bb::test::FakeV4l2;

TEST(V4l2Enumerate, ListsFormatsSizesAndIntervals)
{
	// GIVEN a camera with YUYV and MJPEG at three sizes and 30/15 Hz
	FakeV4l2 dev;
	const bb_v4l2_io io = dev.io();
	auto info = std::make_unique<bb_v4l2_device_info>();

	// WHEN enumerated
	ASSERT_EQ(bb_v4l2_enumerate("/dev/video0", info.get(), &io), 0);

	// THEN every level is listed and the device is closed again
	EXPECT_STREQ(info->path, "/dev/video0");
	EXPECT_STREQ(info->driver, "fake");
	EXPECT_STREQ(info->card, "Fake Camera");
	EXPECT_STREQ(info->bus_info, "platform:fake");
	EXPECT_EQ(info->device_caps, (uint32_t)(V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING));
	ASSERT_EQ(info->n_formats, 2u);
	EXPECT_EQ(info->formats[0].fourcc, BB_CAMERA_FOURCC_YUYV);
	EXPECT_EQ(info->formats[1].fourcc, BB_CAMERA_FOURCC_MJPG);
	EXPECT_EQ(info->formats[1].flags, (uint32_t)V4L2_FMT_FLAG_COMPRESSED);
	EXPECT_STREQ(info->formats[1].description, "fake 1");
	for (uint32_t f = 0; f < 2; f++) {
		const bb_v4l2_format_info &fi = info->formats[f];
		EXPECT_EQ(fi.size_type, (uint32_t)BB_V4L2_DISCRETE);
		ASSERT_EQ(fi.n_sizes, 3u);
		EXPECT_EQ(fi.sizes[2].width_px, 1920u);
		EXPECT_EQ(fi.sizes[2].height_px, 1080u);
		ASSERT_EQ(fi.sizes[2].n_intervals, 2u);
		EXPECT_EQ(fi.sizes[2].intervals[0].num, 1u);
		EXPECT_EQ(fi.sizes[2].intervals[0].den, 30u);
		EXPECT_EQ(fi.sizes[2].intervals[1].den, 15u);
	}
	EXPECT_EQ(info->truncated, 0u);
	EXPECT_EQ(dev.open_fds, 0);
	EXPECT_EQ(dev.calls().substr(0, 31), "open QUERYCAP ENUM_FMT ENUM_FRA");
}

TEST(V4l2Enumerate, LongListsAreTruncatedAndSaidSo)
{
	FakeV4l2 dev;
	dev.sizes.clear();
	for (uint32_t i = 1; i <= BB_V4L2_MAX_SIZES + 5; i++)
		dev.sizes.push_back({16 * i, 16 * i});
	const bb_v4l2_io io = dev.io();
	auto info = std::make_unique<bb_v4l2_device_info>();
	ASSERT_EQ(bb_v4l2_enumerate("/dev/video0", info.get(), &io), 0);
	EXPECT_EQ(info->formats[0].n_sizes, (uint32_t)BB_V4L2_MAX_SIZES);
	EXPECT_NE(info->truncated, 0u);
}

TEST(V4l2Enumerate, MetadataNodeIsNotACamera)
{
	FakeV4l2 dev;
	dev.device_caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;
	const bb_v4l2_io io = dev.io();
	auto info = std::make_unique<bb_v4l2_device_info>();
	EXPECT_EQ(bb_v4l2_enumerate("/dev/video0", info.get(), &io), -ENOMSG);
	EXPECT_STREQ(info->card, "Fake Camera"); // still says what it is
	EXPECT_EQ(info->n_formats, 0u);
	EXPECT_EQ(dev.open_fds, 0);
}

TEST(V4l2ListDevices, ScansVideoNodesInOrder)
{
	// GIVEN a directory with video0 (not openable), video10 (a camera),
	// video2 (not openable) and unrelated names
	char tmpl[] = "/tmp/bb-v4l2-list-XXXXXX";
	ASSERT_NE(mkdtemp(tmpl), nullptr);
	const std::string dir = tmpl;
	for (const char *n : {"video0", "video10", "video2", "videoX", "media0", "video"})
		std::ofstream(dir + "/" + n).put('\n');
	FakeV4l2 dev;
	dev.path = dir + "/video10";
	const bb_v4l2_io io = dev.io();
	auto out = std::make_unique<bb_v4l2_device_info[]>(4);

	// WHEN listed THEN only the camera, with its path
	EXPECT_EQ(bb_v4l2_list_devices(out.get(), 4, dir.c_str(), &io), 1);
	EXPECT_EQ(std::string(out[0].path), dir + "/video10");
	EXPECT_EQ(out[0].n_formats, 2u);
	// The opens were attempted in numeric order.
	EXPECT_EQ(dev.calls().substr(0, 23), "open open open QUERYCAP"); // 0, 2, then 10

	// AND max = 0 counts without filling
	EXPECT_EQ(bb_v4l2_list_devices(nullptr, 0, dir.c_str(), &io), 1);
	for (const char *n : {"video0", "video10", "video2", "videoX", "media0", "video"})
		unlink((dir + "/" + n).c_str());
	rmdir(dir.c_str());
	EXPECT_EQ(bb_v4l2_list_devices(out.get(), 4, dir.c_str(), &io), 0); // directory gone: no devices
}

TEST(V4l2ListDevices, ThisMachine)
{
	// The real /dev through the real system calls. On a machine without a
	// camera the answer is 0 devices, not an error.
	auto out = std::make_unique<bb_v4l2_device_info[]>(8);
	const int n = bb_v4l2_list_devices(out.get(), 8, nullptr, nullptr);
	ASSERT_GE(n, 0);
	bool any_node = false;
	if (DIR *d = opendir("/dev")) {
		while (dirent *e = readdir(d))
			any_node |= std::string(e->d_name).rfind("video", 0) == 0;
		closedir(d);
	}
	if (!any_node) {
		EXPECT_EQ(n, 0);
	}
	std::printf("bb_v4l2_list_devices: %d capture device(s)\n", n);
	for (int i = 0; i < n && i < 8; i++)
		std::printf("  %s: %s (%s), %u format(s)\n", out[i].path, out[i].card, out[i].driver, out[i].n_formats);
}
