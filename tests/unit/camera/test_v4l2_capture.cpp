// SPDX-License-Identifier: MIT
// The V4L2 driver against a fake device at the ioctl level (fake_v4l2.h):
// the exact call sequence, negotiation, failures at each step, timestamps,
// drop counting, and losing and regaining the device.
#include "fake_v4l2.h"

#include <bb/capture/v4l2_frame_source.h>
#include <bb/v4l2_capture.h>

#include <gtest/gtest.h>

#include <memory>

using bb::test::FakeV4l2;

namespace {

constexpr uint64_t kMs = 1000000ull;

bb_v4l2_config yuyv1080()
{
	bb_v4l2_config c{};
	c.width_px = 1920;
	c.height_px = 1080;
	c.fourcc = BB_CAMERA_FOURCC_YUYV;
	c.fps_hz = 30;
	c.source = 7;
	return c;
}

struct Capture {
	bb_v4l2_capture *cap = nullptr;
	bb_v4l2_io io;
	Capture(FakeV4l2 &dev, const bb_v4l2_config &cfg) : io(dev.io())
	{
		EXPECT_EQ(bb_v4l2_capture_new(&cap, dev.path.c_str(), &cfg, &io), 0);
	}
	~Capture() { bb_v4l2_capture_free(cap); }
	operator bb_v4l2_capture *() { return cap; }
};

} // namespace

TEST(V4l2Capture, IoctlSequenceOfAWholeSession)
{
	// GIVEN a camera offering YUYV 1920x1080 at 30 Hz
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());

	// WHEN it is opened, started, one frame taken and given back, stopped
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0) << bb_v4l2_capture_error(cap);
	EXPECT_EQ(dev.calls(), "open QUERYCAP ENUM_FMT S_FMT S_PARM G_CTRL REQBUFS "
			       "QUERYBUF 0 mmap 0 EXPBUF 0 QUERYBUF 1 mmap 1 EXPBUF 1 "
			       "QUERYBUF 2 mmap 2 EXPBUF 2 QUERYBUF 3 mmap 3 EXPBUF 3");
	size_t mark = dev.log.size();
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	EXPECT_EQ(dev.calls(mark), "QBUF 0 QBUF 1 QBUF 2 QBUF 3 STREAMON");
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - 5 * kMs));
	bb_camera_frame f;
	mark = dev.log.size();
	ASSERT_EQ(bb_v4l2_capture_dequeue(cap, 100, &f), 0);
	EXPECT_EQ(dev.calls(mark), "DQBUF");
	EXPECT_EQ(dev.log[mark], "poll");
	mark = dev.log.size();
	ASSERT_EQ(bb_v4l2_capture_release(cap, f.buffer_index), 0);
	EXPECT_EQ(dev.calls(mark), "QBUF 0");
	mark = dev.log.size();
	bb_v4l2_capture_stop(cap);

	// THEN the teardown mirrors the set-up and nothing is left open
	EXPECT_EQ(dev.calls(mark), "STREAMOFF munmap munmap munmap munmap REQBUFS close");
	EXPECT_EQ(dev.open_fds, 0);
	EXPECT_EQ(dev.mapped, 0);
	EXPECT_EQ(dev.dmabuf_fds, 0);
	EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_CLOSED);
}

TEST(V4l2Capture, ReportsWhatTheDriverChose)
{
	// GIVEN a driver that has neither the size nor the rate asked for
	FakeV4l2 dev;
	dev.sizes = {{640, 480}, {1280, 720}};
	dev.fps = {15};
	bb_v4l2_config cfg = yuyv1080();
	cfg.buffer_count = 6;
	Capture cap(dev, cfg);

	// WHEN opened
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0) << bb_v4l2_capture_error(cap);

	// THEN the negotiated format is the driver's, flagged, and said
	const bb_v4l2_negotiated *n = bb_v4l2_capture_negotiated(cap);
	EXPECT_EQ(n->width_px, 1280u);
	EXPECT_EQ(n->height_px, 720u);
	EXPECT_EQ(n->bytesperline, 2560u);
	EXPECT_EQ(n->interval.num, 1u);
	EXPECT_EQ(n->interval.den, 15u);
	EXPECT_EQ(n->buffer_count, 6u);
	EXPECT_TRUE(n->size_changed);
	EXPECT_TRUE(n->rate_changed);
	EXPECT_TRUE(n->dmabuf);
	EXPECT_NE(std::string(bb_v4l2_capture_error(cap)).find("driver chose 1280x720"), std::string::npos)
		<< bb_v4l2_capture_error(cap);

	// AND frames carry that size
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - kMs));
	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	EXPECT_EQ(f.frame.width, 1280u);
	EXPECT_EQ(f.frame.height, 720u);
	EXPECT_EQ(f.frame.stride, 2560u);
	EXPECT_EQ(f.frame.bytes, 1280u * 720u * 2u);
	EXPECT_EQ(f.frame.hdr.source, 7);
}

TEST(V4l2Capture, FormatNotOfferedIsAClearError)
{
	// GIVEN a camera with YUYV and MJPEG only, asked for NV12
	FakeV4l2 dev;
	bb_v4l2_config cfg = yuyv1080();
	cfg.fourcc = BB_CAMERA_FOURCC_NV12;
	Capture cap(dev, cfg);

	// WHEN opened THEN -ENOMSG, the message lists what is offered, fd closed
	EXPECT_EQ(bb_v4l2_capture_open(cap), -ENOMSG);
	EXPECT_STREQ(bb_v4l2_capture_error(cap), "/dev/video0: pixel format NV12 is not offered (offered: YUYV MJPG)");
	EXPECT_EQ(dev.open_fds, 0);
	EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_CLOSED);
}

TEST(V4l2Capture, NotACaptureDevice)
{
	FakeV4l2 dev;
	dev.device_caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING; // a UVC metadata node
	Capture cap(dev, yuyv1080());
	EXPECT_EQ(bb_v4l2_capture_open(cap), -ENOMSG);
	EXPECT_NE(std::string(bb_v4l2_capture_error(cap)).find("not a video capture device"), std::string::npos);
	EXPECT_EQ(dev.open_fds, 0);
}

TEST(V4l2Capture, MissingDevice)
{
	FakeV4l2 dev;
	dev.path = "/dev/video9";
	bb_v4l2_config cfg = yuyv1080();
	bb_v4l2_capture *cap = nullptr;
	bb_v4l2_io io = dev.io();
	ASSERT_EQ(bb_v4l2_capture_new(&cap, "/dev/video0", &cfg, &io), 0);
	EXPECT_EQ(bb_v4l2_capture_open(cap), -ENOENT);
	EXPECT_STREQ(bb_v4l2_capture_error(cap), "/dev/video0: open: No such file or directory");
	bb_v4l2_capture_free(cap);
}

TEST(V4l2Capture, BufferSetupFailuresUndoEverything)
{
	struct Case {
		const char *what;
		void (*setup)(FakeV4l2 &);
		int expect;
		const char *message;
	} cases[] = {
		{"REQBUFS fails", [](FakeV4l2 &d) { d.fail_reqbufs = -EBUSY; }, -EBUSY, "VIDIOC_REQBUFS 4"},
		{"one buffer granted", [](FakeV4l2 &d) { d.max_buffers = 1; }, -ENOMEM, "granted 1 buffer"},
		{"QUERYBUF fails", [](FakeV4l2 &d) { d.fail_querybuf_index = 2; }, -EIO, "VIDIOC_QUERYBUF 2"},
		{"mmap fails", [](FakeV4l2 &d) { d.fail_mmap_index = 3; }, -ENOMEM, "mmap buffer 3"},
	};
	for (const Case &c : cases) {
		SCOPED_TRACE(c.what);
		FakeV4l2 dev;
		c.setup(dev);
		Capture cap(dev, yuyv1080());
		EXPECT_EQ(bb_v4l2_capture_open(cap), c.expect);
		EXPECT_NE(std::string(bb_v4l2_capture_error(cap)).find(c.message), std::string::npos)
			<< bb_v4l2_capture_error(cap);
		EXPECT_EQ(dev.open_fds, 0);
		EXPECT_EQ(dev.mapped, 0);
		EXPECT_EQ(dev.dmabuf_fds, 0);
		EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_CLOSED);
	}
}

TEST(V4l2Capture, WithoutExpbufFramesAreCpuOnly)
{
	// GIVEN a driver that cannot export DMABUFs
	FakeV4l2 dev;
	dev.expbuf_supported = false;
	Capture cap(dev, yuyv1080());

	// WHEN opened THEN it carries on without, having tried only once
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	EXPECT_FALSE(bb_v4l2_capture_negotiated(cap)->dmabuf);
	EXPECT_EQ(dev.calls().find("EXPBUF 1"), std::string::npos);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - kMs));
	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	EXPECT_EQ(f.frame.dmabuf_fd, -1);
	ASSERT_NE(f.frame.cpu, nullptr);
	EXPECT_EQ(static_cast<const uint8_t *>(f.frame.cpu)[0], 0); // the fake fills with the sequence
}

TEST(V4l2Capture, DmabufFdsPerBuffer)
{
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	std::vector<int> fds;
	for (uint32_t s = 0; s < 4; s++) {
		ASSERT_TRUE(dev.produce(s, dev.mono_ns - kMs));
		bb_camera_frame f;
		ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
		fds.push_back(f.frame.dmabuf_fd);
	}
	EXPECT_EQ(fds, (std::vector<int>{100, 101, 102, 103}));
	EXPECT_EQ(dev.dmabuf_fds, 4);
}

TEST(V4l2Capture, EofTimestampMovedToExposureMidpoint)
{
	// GIVEN a monotonic end-of-frame stamp, 30 Hz, 10 ms exposure control
	FakeV4l2 dev;
	dev.exposure_100us = 100;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	const uint64_t eof = dev.mono_ns - 3 * kMs;
	ASSERT_TRUE(dev.produce(0, eof));

	// WHEN dequeued
	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);

	// THEN start = EOF - frame time - exposure; t_meas = start + exposure/2
	const uint64_t frame_ns = 1000000000ull / 30;
	EXPECT_EQ(f.frame.exposure_us, 10000u);
	EXPECT_EQ(f.t_exposure_start_ns, eof - frame_ns - 10 * kMs);
	EXPECT_EQ(f.frame.hdr.t_meas_ns, eof - frame_ns - 5 * kMs);
	EXPECT_EQ(f.frame.hdr.t_rx_ns, dev.mono_ns);
	EXPECT_EQ(f.frame.hdr.flags, BB_SAMPLE_VALID);
}

TEST(V4l2Capture, SoeTimestampIsTheExposureStart)
{
	FakeV4l2 dev;
	dev.ts_flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_SOE;
	bb_v4l2_config cfg = yuyv1080();
	cfg.exposure_us = 4000; // known from configuration: no G_CTRL
	Capture cap(dev, cfg);
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	EXPECT_EQ(dev.calls().find("G_CTRL"), std::string::npos);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	const uint64_t soe = dev.mono_ns - 40 * kMs;
	ASSERT_TRUE(dev.produce(0, soe));
	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	EXPECT_EQ(f.t_exposure_start_ns, soe);
	EXPECT_EQ(f.frame.hdr.t_meas_ns, soe + 2 * kMs);
	EXPECT_EQ(f.frame.hdr.flags, BB_SAMPLE_VALID);
}

TEST(V4l2Capture, RealtimeStampIsConvertedAndFlagged)
{
	// GIVEN an old driver stamping gettimeofday() without the monotonic flag
	FakeV4l2 dev;
	dev.ts_flags = V4L2_BUF_FLAG_TIMESTAMP_UNKNOWN | V4L2_BUF_FLAG_TSTAMP_SRC_SOE;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	ASSERT_TRUE(dev.produce(0, dev.real_ns - 20 * kMs)); // 20 ms ago, realtime

	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);

	// THEN it is the same instant on CLOCK_MONOTONIC, flagged estimated
	EXPECT_EQ(f.t_exposure_start_ns, dev.mono_ns - 20 * kMs);
	EXPECT_EQ(f.frame.hdr.flags, BB_SAMPLE_VALID | BB_SAMPLE_TIME_EST);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->time_estimated, 1u);
}

TEST(V4l2FrameTime, Rules)
{
	const bb_v4l2_clock_sample now{5000 * kMs, 1700000000000 * kMs};
	const uint32_t mono_soe = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_SOE;
	bb_v4l2_frame_time t;

	// A monotonic stamp that waited long in the queue is still believed.
	bb_v4l2_buffer_time(mono_soe, now.mono_ns - 3000 * kMs, &now, 0, 0, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns - 3000 * kMs);
	EXPECT_EQ(t.flags, 0);
	// Zero or from the future: the dequeue time, flagged.
	bb_v4l2_buffer_time(mono_soe, 0, &now, 0, 0, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns);
	EXPECT_EQ(t.flags, BB_SAMPLE_TIME_EST);
	bb_v4l2_buffer_time(mono_soe, now.mono_ns + kMs, &now, 0, 0, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns);
	EXPECT_EQ(t.flags, BB_SAMPLE_TIME_EST);
	// Unknown clock, nearer monotonic: kept, flagged.
	bb_v4l2_buffer_time(V4L2_BUF_FLAG_TSTAMP_SRC_SOE, now.mono_ns - kMs, &now, 0, 0, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns - kMs);
	EXPECT_EQ(t.flags, BB_SAMPLE_TIME_EST);
	// Unknown clock, guessed but implausibly old: the dequeue time.
	bb_v4l2_buffer_time(V4L2_BUF_FLAG_TSTAMP_SRC_SOE, now.real_ns - 5000 * kMs, &now, 0, 0, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns);
	// EOF without a known frame time: only the exposure comes off.
	bb_v4l2_buffer_time(V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC, now.mono_ns - kMs, &now, 0, 8 * kMs, &t);
	EXPECT_EQ(t.t_exposure_start_ns, now.mono_ns - 9 * kMs);
	EXPECT_EQ(t.t_meas_ns, now.mono_ns - 5 * kMs);
}

TEST(V4l2Capture, SequenceGapsAreCountedAsDrops)
{
	// GIVEN frames 0, 1, 2, 5, 6, 10 (2 + 3 missing)
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	std::vector<uint32_t> seqs;
	for (uint32_t s : {0u, 1u, 2u, 5u, 6u, 10u}) {
		ASSERT_TRUE(dev.produce(s, dev.mono_ns - kMs));
		bb_camera_frame f;
		const int idx = bb_v4l2_capture_dequeue(cap, 0, &f);
		ASSERT_GE(idx, 0);
		seqs.push_back(f.frame.hdr.seq);
		EXPECT_EQ(f.frame.sequence, s);
		ASSERT_EQ(bb_v4l2_capture_release(cap, (uint32_t)idx), 0);
	}
	// THEN five drops, and hdr.seq shows the gaps
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->drops, 5u);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->frames, 6u);
	EXPECT_EQ(seqs, (std::vector<uint32_t>{0, 1, 2, 5, 6, 10}));
}

TEST(V4l2Capture, ErrorBuffersAreRequeuedNotHandedOut)
{
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - kMs, V4L2_BUF_FLAG_ERROR));
	ASSERT_TRUE(dev.produce(1, dev.mono_ns - kMs));
	bb_camera_frame f;
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	EXPECT_EQ(f.frame.sequence, 1u);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->errors, 1u);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->drops, 0u);
	EXPECT_EQ(dev.queued.size(), 3u); // the bad one went straight back
}

TEST(V4l2Capture, TimeoutAndAllBuffersHeld)
{
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	bb_camera_frame f;
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 0, &f), -EINVAL); // not streaming yet
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 10, &f), -EAGAIN); // nothing produced
	for (uint32_t s = 0; s < 4; s++) {
		ASSERT_TRUE(dev.produce(s, dev.mono_ns - kMs));
		ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	}
	// Every buffer with the caller: no poll (vb2 would say POLLERR), -EAGAIN.
	const size_t mark = dev.log.size();
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 10, &f), -EAGAIN);
	EXPECT_EQ(dev.log.size(), mark);
	EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_STREAMING);
	EXPECT_EQ(bb_v4l2_capture_release(cap, 9), -EINVAL);
}

TEST(V4l2Capture, LostDeviceRecoversWithBackoff)
{
	// GIVEN a streaming camera
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	bb_camera_frame f;
	for (uint32_t s = 0; s < 3; s++) {
		ASSERT_TRUE(dev.produce(s, dev.mono_ns - kMs));
		const int idx = bb_v4l2_capture_dequeue(cap, 0, &f);
		ASSERT_GE(idx, 0);
		ASSERT_EQ(bb_v4l2_capture_release(cap, (uint32_t)idx), 0);
	}

	// WHEN it is unplugged
	dev.unplug();
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 100, &f), -ENODEV);

	// THEN it is LOST, everything released, counted
	EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_LOST);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->lost, 1u);
	EXPECT_EQ(dev.open_fds, 0);
	EXPECT_EQ(dev.mapped, 0);
	EXPECT_EQ(dev.dmabuf_fds, 0);
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 0, &f), -ENODEV);

	// AND recovery waits for the backoff, then doubles it while the device is away
	uint64_t t = dev.mono_ns;
	EXPECT_EQ(bb_v4l2_capture_next_retry_ns(cap), t + BB_V4L2_RETRY_MIN_NS);
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t + 1), -EAGAIN);
	t += BB_V4L2_RETRY_MIN_NS;
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t), -ENOENT);
	EXPECT_EQ(bb_v4l2_capture_next_retry_ns(cap), t + BB_V4L2_RETRY_MIN_NS);
	t += BB_V4L2_RETRY_MIN_NS;
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t), -ENOENT);
	EXPECT_EQ(bb_v4l2_capture_next_retry_ns(cap), t + 2 * BB_V4L2_RETRY_MIN_NS);
	for (int i = 0; i < 10; i++) {
		t = bb_v4l2_capture_next_retry_ns(cap);
		EXPECT_EQ(bb_v4l2_capture_recover(cap, t), -ENOENT);
	}
	EXPECT_EQ(bb_v4l2_capture_next_retry_ns(cap) - t, BB_V4L2_RETRY_MAX_NS);

	// WHEN it comes back (its sequence restarts at 0)
	dev.replug();
	t = bb_v4l2_capture_next_retry_ns(cap);
	ASSERT_EQ(bb_v4l2_capture_recover(cap, t), 0) << bb_v4l2_capture_error(cap);

	// THEN it streams again and hdr.seq carries on after the old stream
	EXPECT_EQ(bb_v4l2_capture_state(cap), BB_V4L2_STREAMING);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->reopened, 1u);
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - kMs));
	ASSERT_GE(bb_v4l2_capture_dequeue(cap, 0, &f), 0);
	EXPECT_EQ(f.frame.sequence, 0u);
	EXPECT_EQ(f.frame.hdr.seq, 3u);
	EXPECT_EQ(bb_v4l2_capture_counters(cap)->drops, 0u);
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t), -EINVAL); // not lost
}

TEST(V4l2Capture, FrameHeldAcrossLossStaysMappedUntilReleased)
{
	FakeV4l2 dev;
	Capture cap(dev, yuyv1080());
	ASSERT_EQ(bb_v4l2_capture_open(cap), 0);
	ASSERT_EQ(bb_v4l2_capture_start(cap), 0);
	ASSERT_TRUE(dev.produce(42, dev.mono_ns - kMs));
	bb_camera_frame held;
	const int idx = bb_v4l2_capture_dequeue(cap, 0, &held);
	ASSERT_GE(idx, 0);

	dev.unplug();
	bb_camera_frame f;
	EXPECT_EQ(bb_v4l2_capture_dequeue(cap, 0, &f), -ENODEV);
	EXPECT_EQ(dev.mapped, 1); // the caller still reads it
	EXPECT_EQ(static_cast<const uint8_t *>(held.frame.cpu)[100], 42);
	dev.replug();
	const uint64_t t = bb_v4l2_capture_next_retry_ns(cap);
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t), -EBUSY);
	EXPECT_EQ(bb_v4l2_capture_release(cap, (uint32_t)idx), 0);
	EXPECT_EQ(dev.mapped, 0);
	EXPECT_EQ(bb_v4l2_capture_recover(cap, t), 0);
}

TEST(V4l2FrameSource, WrapsTheDriver)
{
	FakeV4l2 dev;
	dev.sizes = {{1280, 720}};
	const bb_v4l2_io io = dev.io();
	bb::capture::V4l2FrameSource src(dev.path, yuyv1080(), &io);
	EXPECT_EQ(src.state(), bb::capture::SourceState::kClosed);
	ASSERT_EQ(src.open(), 0);
	EXPECT_EQ(src.state(), bb::capture::SourceState::kReady);
	const bb::capture::FrameFormat fmt = src.format();
	EXPECT_EQ(fmt.width_px, 1280u);
	EXPECT_EQ(fmt.fourcc, BB_CAMERA_FOURCC_YUYV);
	EXPECT_DOUBLE_EQ(fmt.fps_hz, 30.0);
	EXPECT_TRUE(fmt.dmabuf);
	ASSERT_EQ(src.start(), 0);
	bb::capture::Frame f;
	EXPECT_EQ(src.next(&f, 0), -EAGAIN);
	ASSERT_TRUE(dev.produce(0, dev.mono_ns - kMs));
	ASSERT_TRUE(dev.produce(2, dev.mono_ns - kMs));
	ASSERT_EQ(src.next(&f, 0), 0);
	ASSERT_EQ(src.release(f), 0);
	ASSERT_EQ(src.next(&f, 0), 0);
	EXPECT_EQ(src.counters().drops, 1u);
	EXPECT_EQ(src.counters().frames, 2u);
	dev.unplug();
	EXPECT_EQ(src.release(f), -ENODEV);
	EXPECT_EQ(src.state(), bb::capture::SourceState::kLost);
	EXPECT_EQ(src.counters().lost, 1u);
	src.stop();
	EXPECT_EQ(src.state(), bb::capture::SourceState::kClosed);
}
