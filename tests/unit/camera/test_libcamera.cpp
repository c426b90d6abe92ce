// SPDX-License-Identifier: MIT
// The libcamera back end without hardware: the camera manager starts, lists
// what it finds (none here), and opening a camera that is not there fails
// with a clear message. Skipped, with the reason, when the camera manager
// cannot start in this environment.
#include <bb/capture/libcamera_frame_source.h>
#include <bb/libcamera_capture.h>

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace {

bb_libcamera_config yuyv720()
{
	bb_libcamera_config c{};
	c.width_px = 1280;
	c.height_px = 720;
	c.fourcc = BB_CAMERA_FOURCC_YUYV;
	c.fps_hz = 30;
	return c;
}

} // namespace

class Libcamera : public ::testing::Test {
protected:
	void SetUp() override
	{
		auto info = std::make_unique<bb_libcamera_info[]>(8);
		n_ = bb_libcamera_list(info.get(), 8);
		if (n_ < 0)
			GTEST_SKIP() << "libcamera CameraManager cannot start here: " << strerror(-n_);
		std::printf("libcamera: %d camera(s)\n", n_);
		for (int i = 0; i < n_ && i < 8; i++)
			std::printf("  %s (%s)\n", info[i].id, info[i].model);
	}
	int n_ = 0;
};

TEST_F(Libcamera, ListsCameras)
{
	// On the build machine there are none; on the box, the CSI camera.
	EXPECT_GE(n_, 0);
	EXPECT_EQ(bb_libcamera_list(nullptr, 0), n_); // counting only
	EXPECT_EQ(bb_libcamera_list(nullptr, 1), -EINVAL);
}

TEST_F(Libcamera, MissingCameraIsAClearError)
{
	bb_libcamera *cam = reinterpret_cast<bb_libcamera *>(1);
	char err[256];
	const bb_libcamera_config cfg = yuyv720();
	EXPECT_EQ(bb_libcamera_open(&cam, "/base/no/such/camera@1a", &cfg, err, sizeof(err)), -ENODEV);
	EXPECT_EQ(cam, nullptr);
	EXPECT_NE(std::string(err).find("no camera \"/base/no/such/camera@1a\""), std::string::npos) << err;
	if (n_ == 0) {
		EXPECT_EQ(bb_libcamera_open(&cam, "", &cfg, err, sizeof(err)), -ENODEV);
		EXPECT_STREQ(err, "libcamera: no cameras found");
	}
}

TEST_F(Libcamera, BadArguments)
{
	bb_libcamera *cam = nullptr;
	char err[128];
	bb_libcamera_config cfg = yuyv720();
	cfg.fourcc = BB_CAMERA_FOURCC_MJPG;
	EXPECT_EQ(bb_libcamera_open(&cam, "", &cfg, err, sizeof(err)), -EINVAL);
	EXPECT_NE(std::string(err).find("YUYV/NV12"), std::string::npos);
}

TEST_F(Libcamera, FrameSourceReportsTheMissingCamera)
{
	bb::capture::LibcameraFrameSource src("/base/no/such/camera@1a", yuyv720());
	EXPECT_EQ(src.open(), -ENODEV);
	EXPECT_EQ(src.state(), bb::capture::SourceState::kClosed);
	EXPECT_NE(src.lastError().find("no camera"), std::string::npos) << src.lastError();
	bb::capture::Frame f;
	EXPECT_EQ(src.next(&f, 0), -EINVAL);
	EXPECT_EQ(src.recover(0), -EINVAL);
}
