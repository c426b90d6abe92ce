// SPDX-License-Identifier: MIT
// The one device lifecycle of live sources (bb/live/live_source.h): failed
// opens retried every reopen interval and said once, a vanished device
// closed, counted and reopened, a file source that ends finished; and the
// IMU back end, whose bus must be closed when the chip driver refuses to
// open (before, `run` leaked the bus descriptor on every retry and
// `record` gave up after the first try).
#include <bb/live/backends.h>
#include <bb/live/config_sources.h>
#include <bb/live/live_source.h>
#include <bb/live/recorder.h>
#include <bb/live/source_poller.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <dirent.h>
#include <fcntl.h>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using bb::live::LiveSource;
using bb::live::Reading;

// A back end that does what the test scripted: fail the first opens, then
// deliver readings, then report the device gone.
struct Script {
	int fail_opens = 0;
	int vanish_after_reads = -1;
	int opens = 0, closes = 0, reads = 0;
};

class ScriptedBackend : public bb::live::Backend
{
public:
	explicit ScriptedBackend(Script *s) : s_(s) {}
	std::string describe() const override { return "/dev/scripted"; }
	int open(uint64_t, std::string *why) override
	{
		if (s_->fail_opens > 0) {
			s_->fail_opens--;
			*why = "No such file or directory";
			return -ENOENT;
		}
		s_->opens++;
		return 0;
	}
	int fd() const override { return -1; }
	uint64_t due(uint64_t now_ns) const override { return now_ns; }
	int read(uint64_t now_ns, const bb::live::Sink &sink, std::string *) override
	{
		if (s_->vanish_after_reads >= 0 && s_->reads >= s_->vanish_after_reads) {
			s_->vanish_after_reads = -1;
			return -ENODEV;
		}
		s_->reads++;
		static const uint8_t b[3] = {'$', 'G', 'P'};
		Reading r;
		r.t_ns = now_ns;
		r.data = b;
		r.len = sizeof b;
		return sink(r) < 0 ? -EIO : 1;
	}
	void close() override { s_->closes++; }

private:
	Script *s_;
};

bb::live::LifecycleOptions every(uint64_t ns)
{
	bb::live::LifecycleOptions o;
	o.reopen_interval_ns = ns;
	o.log_prefix = "test: ";
	return o;
}

int countOpenFds()
{
	int n = 0;
	DIR *d = opendir("/proc/self/fd");
	if (!d)
		return -1;
	while (readdir(d))
		n++;
	closedir(d);
	return n;
}

// A bus on a real descriptor (/dev/null) with a chip that never answers:
// the descriptor is what a leak would leave open.
struct FdBus {
	int opens = 0, closes = 0;
	static int xfer(void *, uint8_t, const uint8_t *, size_t, uint8_t *, size_t) { return -ENXIO; }
	static void close(void *ctx)
	{
		auto *fd = static_cast<int *>(ctx);
		::close(*fd);
		delete fd;
	}
	bb_i2c_bus_ops ops{xfer, close};
	int open(bb_i2c_bus *bus)
	{
		const int fd = ::open("/dev/null", O_RDWR | O_CLOEXEC);
		if (fd < 0)
			return -errno;
		opens++;
		bus->ops = &ops;
		bus->ctx = new int(fd);
		std::snprintf(bus->name, sizeof bus->name, "fd-bus");
		return 0;
	}
};

} // namespace

TEST(LiveSource, RetriesAFailedOpenEveryIntervalAndSaysItOnce)
{
	Script s;
	s.fail_opens = 2;
	LiveSource src("gps", bb::ingest::InputKind::kSerial, 0, std::make_unique<ScriptedBackend>(&s), every(100));
	std::ostringstream log;
	const auto sink = [](const Reading &) { return 0; };
	EXPECT_EQ(src.prepare(1000, log), -1);
	EXPECT_FALSE(src.isOpen());
	EXPECT_EQ(src.due(1000), 1100u);
	src.prepare(1050, log); // not due yet: no attempt
	EXPECT_EQ(src.stats().open_failures, 1u);
	src.prepare(1100, log);
	EXPECT_EQ(src.stats().open_failures, 2u);
	src.prepare(1200, log);
	ASSERT_TRUE(src.isOpen());
	EXPECT_EQ(src.read(1200, sink, log), 1);
	EXPECT_EQ(src.stats().reads, 1u);
	EXPECT_EQ(src.stats().bytes, 3u);
	const std::string l = log.str();
	EXPECT_EQ(l.find("cannot open"), l.rfind("cannot open")) << l; // once
	EXPECT_NE(l.find("test: gps: cannot open /dev/scripted: No such file or directory (retrying every 0 ms)"),
		  std::string::npos)
		<< l;
	EXPECT_NE(l.find("test: gps: /dev/scripted is open"), std::string::npos) << l;
}

TEST(LiveSource, AVanishedDeviceIsClosedCountedAndReopened)
{
	Script s;
	s.vanish_after_reads = 1;
	LiveSource src("gps", bb::ingest::InputKind::kSerial, 0, std::make_unique<ScriptedBackend>(&s), every(100));
	std::ostringstream log;
	const auto sink = [](const Reading &) { return 0; };
	src.prepare(0, log);
	EXPECT_EQ(src.read(0, sink, log), 1);
	EXPECT_EQ(src.read(10, sink, log), 0); // gone
	EXPECT_FALSE(src.isOpen());
	EXPECT_EQ(s.closes, 1);
	EXPECT_EQ(src.stats().vanished, 1u);
	src.prepare(50, log);
	EXPECT_FALSE(src.isOpen()); // waits for the interval
	src.prepare(110, log);
	EXPECT_TRUE(src.isOpen());
	EXPECT_EQ(src.stats().reopens, 1u);
	EXPECT_NE(log.str().find("/dev/scripted vanished; reopening"), std::string::npos) << log.str();
}

TEST(LiveSource, TheSinksErrorIsPassedOn)
{
	Script s;
	LiveSource src("gps", bb::ingest::InputKind::kSerial, 0, std::make_unique<ScriptedBackend>(&s), every(100));
	std::ostringstream log;
	src.prepare(0, log);
	EXPECT_EQ(src.read(0, [](const Reading &) { return -ENOSPC; }, log), -ENOSPC);
	EXPECT_TRUE(src.isOpen()); // a failed write is not a vanished device
}

TEST(LiveSource, TheNullBackendOpensAndNeverReads)
{
	LiveSource src("none", bb::ingest::InputKind::kSerial, 0, bb::live::makeNullBackend("nothing"), every(100));
	std::ostringstream log;
	EXPECT_EQ(src.prepare(0, log), -1);
	EXPECT_TRUE(src.isOpen());
	EXPECT_EQ(src.due(0), UINT64_MAX);
	EXPECT_EQ(src.read(0, [](const Reading &) { return 0; }, log), 0);
	EXPECT_FALSE(src.finished());
	EXPECT_TRUE(log.str().empty());
}

TEST(LiveSource, AFileSourceEndsAndThePollerSaysSo)
{
	char path[] = "/tmp/bb-live-file-XXXXXX";
	const int fd = mkstemp(path);
	ASSERT_GE(fd, 0);
	const char text[] = "$GPZDA,000000.00,01,01,2026,00,00*6B\r\n";
	ASSERT_EQ(write(fd, text, sizeof text - 1), (ssize_t)(sizeof text - 1));
	::close(fd);
	bb::SerialPortConfig c;
	c.name = "file";
	c.baud_bd = 115200; // 38 bytes in about 3.3 ms
	LiveSource src("file", bb::ingest::InputKind::kSerial, 0, bb::live::makeSerialBackend(c, path, 0), every(100));
	bb::live::SourcePoller poller;
	poller.add(&src);
	std::ostringstream log;
	size_t bytes = 0;
	for (int i = 0; i < 200 && !poller.allFinished(); i++)
		ASSERT_EQ(poller.pass(10, [&](const Reading &r) { bytes += r.len; return 0; }, log), 0);
	EXPECT_TRUE(poller.allFinished());
	EXPECT_EQ(bytes, sizeof text - 1);
	EXPECT_TRUE(src.stats().is_file);
	unlink(path);
}

TEST(LiveImu, ABusWhoseChipCannotBeOpenedIsClosedAndRetried)
{
	bb::ImuConfig c;
	c.enabled = true;
	c.odr_hz = 333; // not a rate of the chip: bb_imu_open refuses it
	FdBus bus;
	LiveSource src("imu", bb::ingest::InputKind::kImu, 0,
		       bb::live::makeImuBackend(c, [&](const std::string &, bb_i2c_bus *b) { return bus.open(b); }),
		       every(100));
	std::ostringstream log;
	const int fds_before = countOpenFds();
	for (uint64_t t = 0; t <= 1000; t += 100)
		src.prepare(t, log);
	EXPECT_FALSE(src.isOpen());
	EXPECT_EQ(bus.opens, 11) << "retried through the lifecycle every interval";
	EXPECT_EQ(countOpenFds(), fds_before) << "a bus descriptor leaked";
	EXPECT_EQ(src.stats().open_failures, 11u);
	EXPECT_NE(log.str().find("imu: cannot open /dev/i2c-1: the configured ODR or ranges are not the chip's"),
		  std::string::npos)
		<< log.str();
}

TEST(LiveImu, RecordRetriesAnImuThatCannotBeOpenedWithoutLeaking)
{
	bb::Config cfg;
	cfg.sensors.imu.enabled = true;
	cfg.sensors.imu.odr_hz = 333;
	FdBus bus;
	bb::live::RecordOptions o;
	o.out_path = "/tmp/bb-live-imu-" + std::to_string(getpid()) + ".mcap";
	o.duration_s = 0.3;
	o.reopen_interval_ns = 50000000;
	o.open_imu_bus = [&](const std::string &, bb_i2c_bus *b) { return bus.open(b); };
	bb::live::RecordResult r;
	std::ostringstream log;
	const int fds_before = countOpenFds();
	ASSERT_EQ(bb::live::runRecorder(cfg, o, nullptr, &r, log), 0) << log.str();
	EXPECT_GE(bus.opens, 3) << "record gave up instead of retrying:\n" << log.str();
	EXPECT_EQ(countOpenFds(), fds_before) << "a bus descriptor leaked";
	EXPECT_EQ(r.imu.state, "NOT OPEN");
	unlink(o.out_path.c_str());
}
