// SPDX-License-Identifier: MIT
// ReplayFrameSource over a small MCAP written here with our writer: frames
// come back in order, with their recorded timestamps, from the right
// channel; damaged records are skipped and counted; gaps count as drops.
#include <bb/capture/frame_codec.h>
#include <bb/capture/replay_frame_source.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_writer.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

using namespace bb;
using namespace bb::capture;

namespace {

struct Rec {
	uint32_t seq;
	uint64_t t_start_ns, t_meas_ns, t_rx_ns;
	uint32_t fourcc, w, h;
	std::vector<uint8_t> payload;
};

std::vector<uint8_t> message(const Rec &r)
{
	rec::FrameHeader h{};
	std::memcpy(h.magic, "BBFR", 4);
	h.version = 1;
	h.header_bytes = sizeof(h);
	h.sequence = r.seq;
	h.fourcc = r.fourcc;
	h.width = r.w;
	h.height = r.h;
	h.t_exposure_start_ns = r.t_start_ns;
	h.exposure_us = 2000;
	h.t_meas_ns = r.t_meas_ns;
	std::vector<uint8_t> m(sizeof(h) + r.payload.size());
	std::memcpy(m.data(), &h, sizeof(h));
	if (!r.payload.empty())
		std::memcpy(m.data() + sizeof(h), r.payload.data(), r.payload.size());
	return m;
}

class ReplaySourceTest : public ::testing::Test {
protected:
	void SetUp() override
	{
		char tmpl[] = "/tmp/bb-replay-XXXXXX.mcap";
		const int fd = mkstemps(tmpl, 5);
		ASSERT_GE(fd, 0);
		::close(fd);
		path_ = tmpl;
	}
	void TearDown() override { unlink(path_.c_str()); }

	// Two cameras interleaved with a serial channel; "fwd" has a gap (seq 3
	// missing) and one damaged record.
	void writeRecording()
	{
		mcap::Writer w;
		mcap::WriterOptions o;
		o.chunk_size_bytes = 4096;
		ASSERT_EQ(w.open(path_, o), 0);
		const int serial = w.addChannel(rec::serialTopic("gnss"), rec::kSerialEncoding, 0, {});
		const int fwd = w.addChannel(rec::cameraTopic("fwd"), rec::kFrameEncoding, 0, {});
		const int aft = w.addChannel(rec::cameraTopic("aft"), rec::kFrameEncoding, 0, {});
		ASSERT_GT(serial, 0);
		ASSERT_GT(fwd, 0);
		ASSERT_GT(aft, 0);
		const uint64_t t0 = 5000000000ull;
		for (uint32_t k = 0; k < 6; k++) {
			const uint64_t ts = t0 + k * 33333333ull;
			const std::string nmea = "$GPHDT,123.4,T*00\r\n";
			ASSERT_EQ(w.write((uint16_t)serial, ts, ts, nmea.data(), nmea.size()), 0);
			if (k == 3)
				continue; // dropped by the camera
			Rec r{k, ts, ts + 1000000, ts + 9000000, BB_CAMERA_FOURCC_YUYV, 4, 2,
			      std::vector<uint8_t>(16, (uint8_t)(10 * k))};
			fwd_.push_back(r);
			const std::vector<uint8_t> m = message(r);
			ASSERT_EQ(w.write((uint16_t)fwd, r.t_meas_ns, r.t_rx_ns, m.data(), m.size()), 0);
			Rec a = r;
			a.fourcc = BB_CAMERA_FOURCC_MJPG;
			a.payload = {0xFF, 0xD8, (uint8_t)k, 0xFF, 0xD9};
			const std::vector<uint8_t> am = message(a);
			ASSERT_EQ(w.write((uint16_t)aft, a.t_meas_ns, a.t_rx_ns, am.data(), am.size()), 0);
			if (k == 1) {
				std::vector<uint8_t> bad = m;
				bad.resize(sizeof(rec::FrameHeader) + 3); // payload cut short
				ASSERT_EQ(w.write((uint16_t)fwd, r.t_meas_ns, r.t_rx_ns, bad.data(), bad.size()), 0);
			}
		}
		ASSERT_EQ(w.close(), 0);
	}

	std::string path_;
	std::vector<Rec> fwd_;
};

} // namespace

TEST_F(ReplaySourceTest, FramesInOrderWithTheirTimestamps)
{
	// GIVEN a recording with two cameras
	writeRecording();
	ReplayFrameSource src(path_, "fwd", 3);
	ASSERT_EQ(src.open(), 0) << src.lastError();
	ASSERT_EQ(src.start(), 0);

	// WHEN every frame of "fwd" is read
	std::vector<Frame> got;
	Frame f;
	int ret;
	while ((ret = src.next(&f, 1000)) == 0) {
		// THEN each is exactly what was recorded
		const Rec &r = fwd_.at(got.size());
		EXPECT_EQ(f.frame.hdr.t_meas_ns, r.t_meas_ns);
		EXPECT_EQ(f.t_exposure_start_ns, r.t_start_ns);
		EXPECT_EQ(f.frame.hdr.t_rx_ns, r.t_rx_ns);
		EXPECT_EQ(f.frame.hdr.seq, r.seq);
		EXPECT_EQ(f.frame.hdr.source, 3);
		EXPECT_EQ(f.frame.hdr.flags, BB_SAMPLE_VALID | BB_SAMPLE_REPLAY);
		EXPECT_EQ(f.frame.fourcc, BB_CAMERA_FOURCC_YUYV);
		EXPECT_EQ(f.frame.width, 4u);
		EXPECT_EQ(f.frame.stride, 8u);
		EXPECT_EQ(f.frame.exposure_us, 2000u);
		EXPECT_EQ(f.frame.dmabuf_fd, -1);
		ASSERT_EQ(f.frame.bytes, 16u);
		EXPECT_EQ(std::memcmp(f.frame.cpu, r.payload.data(), 16), 0);
		got.push_back(f);
		ASSERT_EQ(src.release(f), 0);
	}
	EXPECT_EQ(ret, -ENODATA);
	EXPECT_EQ(got.size(), fwd_.size());
	EXPECT_EQ(src.state(), SourceState::kEnded);
	EXPECT_EQ(src.topic(), "/camera/fwd/frames");
	const SourceCounters c = src.counters();
	EXPECT_EQ(c.frames, 5u);
	EXPECT_EQ(c.drops, 1u);  // sequence 3
	EXPECT_EQ(c.errors, 1u); // the cut record
	EXPECT_EQ(src.next(&f, 0), -ENODATA);
}

TEST_F(ReplaySourceTest, FirstCameraByDefaultAndJpegAsMjpg)
{
	writeRecording();
	// "" takes the first camera channel that has a message: "fwd" here.
	ReplayFrameSource first(path_);
	ASSERT_EQ(first.open(), 0);
	ASSERT_EQ(first.start(), 0);
	Frame f;
	ASSERT_EQ(first.next(&f, 0), 0);
	EXPECT_EQ(first.topic(), "/camera/fwd/frames");

	ReplayFrameSource aft(path_, "aft");
	ASSERT_EQ(aft.open(), 0);
	ASSERT_EQ(aft.start(), 0);
	ASSERT_EQ(aft.next(&f, 0), 0);
	EXPECT_EQ(f.frame.fourcc, BB_CAMERA_FOURCC_MJPG);
	ASSERT_EQ(f.frame.bytes, 5u);
	EXPECT_EQ(static_cast<const uint8_t *>(f.frame.cpu)[0], 0xFF);
	// Held frames keep their bytes while later ones arrive.
	Frame g;
	ASSERT_EQ(aft.next(&g, 0), 0);
	EXPECT_NE(f.buffer_index, g.buffer_index);
	EXPECT_EQ(static_cast<const uint8_t *>(f.frame.cpu)[2], 0);
	EXPECT_EQ(static_cast<const uint8_t *>(g.frame.cpu)[2], 1);
	EXPECT_EQ(aft.release(g), 0);
	EXPECT_EQ(aft.release(g), -EINVAL);
}

TEST_F(ReplaySourceTest, MissingCameraAndNotMcap)
{
	writeRecording();
	ReplayFrameSource none(path_, "mast");
	ASSERT_EQ(none.open(), 0);
	ASSERT_EQ(none.start(), 0);
	Frame f;
	EXPECT_EQ(none.next(&f, 0), -ENODATA);
	EXPECT_NE(none.lastError().find("no frames of camera \"mast\""), std::string::npos) << none.lastError();

	ReplayFrameSource missing("/nonexistent/voyage.mcap");
	EXPECT_EQ(missing.open(), -ENOENT);
	EXPECT_NE(missing.lastError().find("No such file"), std::string::npos);
}

TEST_F(ReplaySourceTest, RecordedYuyvDecodesToRgb)
{
	writeRecording();
	ReplayFrameSource src(path_, "fwd");
	ASSERT_EQ(src.open(), 0);
	ASSERT_EQ(src.start(), 0);
	Frame f;
	ASSERT_EQ(src.next(&f, 0), 0); // payload all 0: Y = U = V = 0
	FrameDecoder dec;
	RgbImage img;
	ASSERT_EQ(dec.toRgb(f, &img), 0);
	EXPECT_EQ(img.width_px, 4u);
	EXPECT_EQ(img.height_px, 2u);
	ASSERT_EQ(img.rgb.size(), 24u);
	// Y=0 (clamped to 16), U=V=0: strong green cast, as cvtColor gives.
	EXPECT_EQ(img.rgb[0], 0);
	EXPECT_EQ(img.rgb[1], 154);
	EXPECT_EQ(img.rgb[2], 0);
}
