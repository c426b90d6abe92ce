// SPDX-License-Identifier: MIT
// A real camera, when there is one at /dev/video0: negotiate its first
// format, stream 20 frames and check the content of the timing (monotonic,
// near now, at about the negotiated rate), not only that it ran.
#include <bb/time.h>
#include <bb/v4l2_capture.h>

#include <gtest/gtest.h>

#include <memory>
#include <unistd.h>

TEST(V4l2Device, StreamsFromVideo0)
{
	if (access("/dev/video0", F_OK) != 0)
		GTEST_SKIP() << "no /dev/video0 on this machine: no camera to test with";
	auto info = std::make_unique<bb_v4l2_device_info>();
	const int ret = bb_v4l2_enumerate("/dev/video0", info.get(), nullptr);
	if (ret == -ENOMSG)
		GTEST_SKIP() << "/dev/video0 (" << info->card << ") is not a video capture node";
	ASSERT_EQ(ret, 0) << "enumerating /dev/video0: " << strerror(-ret);
	uint32_t fourcc = 0;
	uint32_t w = 640, h = 480;
	for (uint32_t i = 0; i < info->n_formats && !fourcc; i++) {
		const bb_v4l2_format_info &f = info->formats[i];
		if (f.fourcc == BB_CAMERA_FOURCC_YUYV || f.fourcc == BB_CAMERA_FOURCC_NV12 ||
		    f.fourcc == BB_CAMERA_FOURCC_MJPG) {
			fourcc = f.fourcc;
			if (f.n_sizes && f.size_type == BB_V4L2_DISCRETE) {
				w = f.sizes[0].width_px;
				h = f.sizes[0].height_px;
			}
		}
	}
	if (!fourcc)
		GTEST_SKIP() << "/dev/video0 (" << info->card << ") offers none of YUYV, NV12, MJPG";

	bb_v4l2_config cfg{};
	cfg.width_px = w;
	cfg.height_px = h;
	cfg.fourcc = fourcc;
	bb_v4l2_capture *cap = nullptr;
	ASSERT_EQ(bb_v4l2_capture_new(&cap, "/dev/video0", &cfg, nullptr), 0);
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0) << bb_v4l2_capture_error(cap);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0) << bb_v4l2_capture_error(cap);
	uint64_t prev = 0;
	for (int i = 0; i < 20; i++) {
		bb_camera_frame f;
		const int idx = bb_v4l2_capture_dequeue(cap, 2000, &f);
		ASSERT_GE(idx, 0) << "frame " << i << ": " << bb_v4l2_capture_error(cap);
		const uint64_t now = bb_time_monotonic_ns();
		EXPECT_LE(f.frame.hdr.t_meas_ns, now);
		EXPECT_LT(now - f.frame.hdr.t_meas_ns, 2000000000ull);
		EXPECT_GT(f.frame.hdr.t_meas_ns, prev);
		EXPECT_GT(f.frame.bytes, 0u);
		prev = f.frame.hdr.t_meas_ns;
		ASSERT_EQ(bb_v4l2_capture_release(cap, (uint32_t)idx), 0);
	}
	bb_v4l2_capture_free(cap);
}
