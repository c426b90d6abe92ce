// SPDX-License-Identifier: MIT
// The recorder's IMU and camera inputs: the IMU is the register-level model
// of the ICM-42688-P behind the bus interface (tests/unit/imu), running on
// the real clock; the camera is a replayed recording through the same
// FrameSource interface a V4L2 or libcamera camera has.
#include <bb/live/recorder.h>

#include "icm42688_model.h"

#include <bb/capture/replay_frame_source.h>
#include <bb/imu_timestamper.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_reader.h>
#include <bb/log/mcap_writer.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

// The model's bus, with the model's time following CLOCK_MONOTONIC.
struct LiveModel {
	icm_model m;
	bb_i2c_bus model_bus{};
	static void motion(void *, uint64_t t_ns, double a[3], double g[3])
	{
		const double t = (double)t_ns * 1e-9;
		a[0] = 0.3 * std::sin(t);
		a[1] = 0;
		a[2] = 9.81;
		g[0] = g[1] = 0;
		g[2] = 0.01;
	}
	static int xfer(void *ctx, uint8_t addr, const uint8_t *wr, size_t wl, uint8_t *rd, size_t rl)
	{
		auto *self = static_cast<LiveModel *>(ctx);
		icm_model_advance(&self->m, bb_time_monotonic_ns());
		return self->model_bus.ops->xfer(self->model_bus.ctx, addr, wr, wl, rd, rl);
	}
	static void close(void *) {}
	bb_i2c_bus_ops ops{xfer, close};
	LiveModel()
	{
		icm_model_init(&m, 25.0, motion, nullptr);
		icm_model_advance(&m, bb_time_monotonic_ns());
		icm_model_bus(&m, &model_bus);
	}
	~LiveModel() { icm_model_free(&m); }
	int open(bb_i2c_bus *bus)
	{
		bus->ops = &ops;
		bus->ctx = this;
		std::snprintf(bus->name, sizeof bus->name, "model");
		return 0;
	}
};

std::string tmp(const char *name)
{
	return "/tmp/bb-rec-dev-" + std::to_string(getpid()) + "-" + name;
}

} // namespace

TEST(RecorderImu, RecordsRawFifoBurstsThatReplayToSamples)
{
	LiveModel model;
	bb::Config cfg;
	cfg.sensors.imu.enabled = true;
	cfg.sensors.imu.odr_hz = 200;
	bb::live::RecordOptions o;
	o.out_path = tmp("imu.mcap");
	o.duration_s = 3.0;
	o.open_imu_bus = [&](const std::string &path, bb_i2c_bus *bus) {
		EXPECT_EQ(path, "/dev/i2c-1");
		return model.open(bus);
	};
	bb::live::RecordResult r;
	std::ostringstream log;
	ASSERT_EQ(bb::live::runRecorder(cfg, o, nullptr, &r, log), 0) << log.str();
	std::printf("imu: %llu samples in %llu bursts, state %s\n", (unsigned long long)r.imu.samples,
		    (unsigned long long)r.imu.bursts, r.imu.state.c_str());
	EXPECT_TRUE(r.imu.configured);
	EXPECT_EQ(r.imu.state, "OK");
	// 200 Hz for about 3 s less the start-up (reset, settling).
	EXPECT_GT(r.imu.samples, 450u);
	EXPECT_GT(r.imu.bursts, 120u); // read every 10-15 ms

	// The recording holds the raw bytes: replay's timestamper turns them
	// back into the same number of samples, in order, at 5 ms spacing once
	// the clock fit has a few bursts (the first second steps it into place).
	bb::mcap::Reader reader;
	ASSERT_EQ(reader.open(o.out_path), 0);
	const bb_imu_chip *chip = bb_imu_chip_find("icm42688p");
	bb_imu_config ic{};
	ic.odr_hz = 200;
	ic.accel_range_g = cfg.sensors.imu.accel_range_g;
	ic.gyro_range_dps = cfg.sensors.imu.gyro_range_dps;
	bb_imu_timestamper ts;
	ASSERT_EQ(bb_imu_timestamper_init(&ts, chip, &ic, 0, 0), 0);
	std::vector<bb_imu_sample> out(BB_IMU_MAX_BURST_SAMPLES);
	uint64_t n = 0, last = 0, first = 0;
	double worst_late_us = 0;
	bb::mcap::Message m;
	while (reader.next(&m) > 0) {
		if (reader.channels().at(m.channel_id).topic != bb::rec::imuTopic("imu0"))
			continue;
		const int k = bb_imu_timestamper_feed(&ts, m.data.data(), m.data.size(), m.log_time_ns, 0, out.data(),
						      out.size());
		ASSERT_GE(k, 0);
		for (int i = 0; i < k; i++) {
			if (!first)
				first = out[i].hdr.t_meas_ns;
			if (last) {
				EXPECT_GT(out[i].hdr.t_meas_ns, last);
				if (out[i].hdr.t_meas_ns - first > 1500000000ULL)
					worst_late_us = std::max(
						worst_late_us, std::fabs((double)(out[i].hdr.t_meas_ns - last) - 5e6) / 1e3);
			}
			last = out[i].hdr.t_meas_ns;
			EXPECT_NEAR(out[i].accel_m_s2[2], 9.81, 0.01);
		}
		n += (uint64_t)k;
	}
	EXPECT_EQ(n, r.imu.samples);
	std::printf("sample spacing error after 1.5 s: %.1f us worst\n", worst_late_us);
	// Loose enough for a loaded CI machine or QEMU, where reads come late.
	EXPECT_LT(worst_late_us, 500.0);
	unlink(o.out_path.c_str());
}

TEST(RecorderImu, MissingBusIsRetriedAndReportedNotFatal)
{
	bb::Config cfg;
	cfg.sensors.imu.enabled = true;
	bb::live::RecordOptions o;
	o.out_path = tmp("nobus.mcap");
	o.duration_s = 0.3;
	o.reopen_interval_ns = 100000000;
	int tries = 0;
	o.open_imu_bus = [&](const std::string &, bb_i2c_bus *) {
		tries++;
		return -ENOENT;
	};
	bb::live::RecordResult r;
	std::ostringstream log;
	ASSERT_EQ(bb::live::runRecorder(cfg, o, nullptr, &r, log), 0);
	EXPECT_GE(tries, 2);
	EXPECT_EQ(r.imu.state, "NOT OPEN");
	EXPECT_NE(log.str().find("imu: cannot open /dev/i2c-1"), std::string::npos) << log.str();
	unlink(o.out_path.c_str());
}

TEST(RecorderCamera, RecordsFramesWithTheirCaptureTimes)
{
	// A recording with three JPEG frames, replayed as if it were a camera.
	const std::string src = tmp("frames-in.mcap"), dst = tmp("frames-out.mcap");
	{
		bb::mcap::Writer w;
		ASSERT_EQ(w.open(src, {}), 0);
		const int ch = w.addChannel(bb::rec::cameraTopic("cam0"), bb::rec::kFrameEncoding, 0, {});
		ASSERT_GT(ch, 0);
		for (uint32_t k = 0; k < 3; k++) {
			bb::rec::FrameHeader h{};
			std::memcpy(h.magic, "BBFR", 4);
			h.version = 1;
			h.header_bytes = sizeof h;
			h.sequence = k;
			h.fourcc = bb::rec::fourcc('M', 'J', 'P', 'G');
			h.width = 16;
			h.height = 16;
			h.t_exposure_start_ns = 5000000000ULL + k * 100000000ULL;
			h.t_meas_ns = h.t_exposure_start_ns + 2000000;
			std::string msg((const char *)&h, sizeof h);
			msg += std::string("\xff\xd8 jpeg bytes \xff\xd9", 16) + std::to_string(k);
			ASSERT_EQ(w.write((uint16_t)ch, h.t_meas_ns, h.t_meas_ns + 30000000, msg.data(), msg.size()), 0);
		}
		ASSERT_EQ(w.close(), 0);
	}
	bb::Config cfg;
	cfg.sensors.camera.backend = bb::CameraBackend::kV4l2;
	bb::live::RecordOptions o;
	o.out_path = dst;
	o.duration_s = 0.3;
	o.open_camera = [&](const bb::CameraSensorConfig &, std::string *) {
		return std::make_unique<bb::capture::ReplayFrameSource>(src);
	};
	bb::live::RecordResult r;
	std::ostringstream log;
	ASSERT_EQ(bb::live::runRecorder(cfg, o, nullptr, &r, log), 0) << log.str();
	EXPECT_EQ(r.camera.frames, 3u);
	bb::mcap::Reader reader;
	ASSERT_EQ(reader.open(dst), 0);
	bb::mcap::Message m;
	uint32_t k = 0;
	while (reader.next(&m) > 0) {
		if (reader.channels().at(m.channel_id).topic != bb::rec::cameraTopic("cam0"))
			continue;
		bb::rec::FrameHeader h;
		ASSERT_TRUE(bb::rec::parseFrameHeader(m.data.data(), m.data.size(), &h));
		EXPECT_EQ(h.sequence, k);
		EXPECT_EQ(m.log_time_ns, 5002000000ULL + k * 100000000ULL); // the exposure midpoint
		// MJPEG is stored as it came.
		EXPECT_EQ(std::string((const char *)m.data.data() + sizeof h, m.data.size() - sizeof h),
			  std::string("\xff\xd8 jpeg bytes \xff\xd9", 16) + std::to_string(k));
		k++;
	}
	EXPECT_EQ(k, 3u);
	unlink(src.c_str());
	unlink(dst.c_str());
}
