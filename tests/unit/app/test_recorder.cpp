// SPDX-License-Identifier: MIT
// The recorder against real pseudo-terminals: bytes arrive unchanged with
// ordered receive stamps, a vanished device is reopened, a device missing at
// start is waited for, and a file source is paced at its baud rate.
#include <bb/live/config_sources.h>
#include <bb/live/recorder.h>

#include <bb/log/channels.h>
#include <bb/log/mcap_reader.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <pty.h>
#include <sstream>
#include <string>
#include <thread>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace {

struct Pty {
	int master = -1, slave = -1;
	char name[64] = {};
	Pty() { EXPECT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0); }
	void close()
	{
		::close(slave);
		::close(master);
	}
};

// Write like a 4800 Bd UART: one sentence, then its line time.
void writePaced(int fd, const std::string &s)
{
	ASSERT_EQ(write(fd, s.data(), s.size()), (ssize_t)s.size());
	usleep((useconds_t)(s.size() * 10 * 1000000ULL / 4800));
}

bb::Config configWithPort(const std::string &device, int baud)
{
	bb::Config cfg;
	bb::SerialPortConfig p;
	p.name = "gnss";
	p.device = device;
	p.baud_bd = baud;
	cfg.sensors.serial.push_back(p);
	return cfg;
}

struct Read {
	std::string bytes;
	std::vector<uint64_t> t_ns;
	bool truncated = true;
	size_t metadata = 0;
};

Read readBack(const std::string &path)
{
	Read r;
	bb::mcap::Reader reader;
	EXPECT_EQ(reader.open(path), 0);
	bb::mcap::Message m;
	while (reader.next(&m) > 0) {
		EXPECT_EQ(reader.channels().at(m.channel_id).topic, "/serial/gnss");
		r.bytes.append(m.data.begin(), m.data.end());
		r.t_ns.push_back(m.log_time_ns);
	}
	r.truncated = reader.truncated();
	r.metadata = reader.metadata().size();
	return r;
}

// A recorder running in a thread until finish(). Tests wait for what it
// has done (RecordProgress), never for a fixed time.
struct RecorderRun {
	bb::live::RecordOptions opts;
	bb::live::RecordProgress progress;
	std::atomic<bool> stop{false};
	bb::live::RecordResult result;
	std::ostringstream log;
	int rc = -1;
	std::thread thread;

	RecorderRun(const bb::Config &cfg, const std::string &out)
	{
		opts.out_path = out;
		opts.reopen_interval_ns = 50 * BB_NS_PER_MS;
		opts.progress = &progress;
		thread = std::thread([this, cfg] { rc = bb::live::runRecorder(cfg, opts, &stop, &result, log); });
	}
	// Wait (up to 10 s, a loaded CI machine) until done() holds, then one
	// more full pass so whatever the pass saw is also written.
	template <class F> bool waitUntil(F done)
	{
		const uint64_t deadline = bb_time_monotonic_ns() + 10 * BB_NS_PER_S;
		while (!done()) {
			if (bb_time_monotonic_ns() > deadline)
				return false;
			usleep(1000);
		}
		const uint64_t pass = progress.passes.load();
		while (progress.passes.load() < pass + 2)
			usleep(1000);
		return true;
	}
	void finish()
	{
		stop = true;
		thread.join();
	}
};

std::string tmpPath(const char *name)
{
	return std::string("/tmp/bb-rec-") + std::to_string(getpid()) + "-" + name;
}

} // namespace

TEST(Recorder, ResolvesFileSourcesAgainstTheConfigFolder)
{
	EXPECT_EQ(bb::live::resolveDevicePath("data/x.log", "/etc/bb/cfg.yaml"), "/etc/bb/data/x.log");
	EXPECT_EQ(bb::live::resolveDevicePath("/dev/ttyAMA0", "/etc/bb/cfg.yaml"), "/dev/ttyAMA0");
	EXPECT_EQ(bb::live::resolveDevicePath("x.log", "cfg.yaml"), "x.log");
	EXPECT_EQ(bb::live::resolveDevicePath("x.log", ""), "x.log");
}

TEST(Recorder, RecordsAPtyAndReopensItWhenItComesBack)
{
	// GIVEN a recorder on a symlink to a pty (as udev names /dev/bb-gnss)
	const std::string link = tmpPath("tty"), out = tmpPath("pty.mcap");
	unlink(link.c_str());
	Pty first;
	ASSERT_EQ(symlink(first.name, link.c_str()), 0);
	RecorderRun run(configWithPort(link, 4800), out);
	// (tcflush at open drops what came before: wait for the open)
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.ports_open == 1; }));

	// WHEN sentences arrive, the device vanishes, comes back and sends more
	std::string sent;
	for (int i = 0; i < 5; i++) {
		const std::string s = "$GPHDT,12" + std::to_string(i) + ".0,T*00\r\n";
		writePaced(first.master, s);
		sent += s;
	}
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.serial_bytes == sent.size(); }));
	first.close();
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.ports_open == 0; }));
	Pty second;
	unlink(link.c_str());
	ASSERT_EQ(symlink(second.name, link.c_str()), 0);
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.ports_open == 1; }));
	for (int i = 0; i < 5; i++) {
		const std::string s = "$GPHDT,13" + std::to_string(i) + ".0,T*00\r\n";
		writePaced(second.master, s);
		sent += s;
	}
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.serial_bytes == sent.size(); }));
	run.finish();
	second.close();

	// THEN every byte was recorded once, in order, with ordered stamps,
	// and the reopen was counted.
	ASSERT_EQ(run.rc, 0) << run.log.str();
	ASSERT_EQ(run.result.ports.size(), 1u);
	EXPECT_EQ(run.result.ports[0].reopens, 1u) << run.log.str();
	EXPECT_EQ(run.result.ports[0].bytes, sent.size());
	const Read r = readBack(out);
	EXPECT_EQ(r.bytes, sent);
	EXPECT_FALSE(r.truncated);
	EXPECT_EQ(r.metadata, 2u); // bb.session and bb.config
	for (size_t i = 1; i < r.t_ns.size(); i++)
		EXPECT_GE(r.t_ns[i], r.t_ns[i - 1]);
	EXPECT_NE(run.log.str().find("vanished"), std::string::npos) << run.log.str();
	unlink(link.c_str());
	unlink(out.c_str());
}

TEST(Recorder, WaitsForADeviceMissingAtStart)
{
	const std::string link = tmpPath("late"), out = tmpPath("late.mcap");
	unlink(link.c_str());
	RecorderRun run(configWithPort(link, 4800), out);
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.open_failures >= 2; }));
	Pty p;
	ASSERT_EQ(symlink(p.name, link.c_str()), 0);
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.ports_open == 1; }));
	writePaced(p.master, "$GPHDT,1.0,T*00\r\n");
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.serial_bytes == 17; }));
	run.finish();
	p.close();
	ASSERT_EQ(run.rc, 0) << run.log.str();
	EXPECT_GE(run.result.ports[0].open_failures, 2u);
	EXPECT_EQ(readBack(out).bytes, "$GPHDT,1.0,T*00\r\n");
	EXPECT_NE(run.log.str().find("cannot open"), std::string::npos);
	unlink(link.c_str());
	unlink(out.c_str());
}

TEST(Recorder, PacesAFileSourceAtItsBaudRate)
{
	// GIVEN a 960-byte file source at 9600 Bd (8N1: 1 ms a character)
	const std::string src = tmpPath("src.log"), out = tmpPath("file.mcap");
	std::string data;
	while (data.size() < 960)
		data += "$GPGGA,,,,,,0,,,,M,,M,,*66\r\n";
	data.resize(960);
	FILE *f = fopen(src.c_str(), "wb");
	ASSERT_TRUE(f);
	fwrite(data.data(), 1, data.size(), f);
	fclose(f);
	bb::live::RecordOptions opts;
	opts.out_path = out;
	bb::live::RecordResult result;
	std::ostringstream log;
	const uint64_t t0 = bb_time_monotonic_ns();
	// WHEN it is recorded to its end
	ASSERT_EQ(bb::live::runRecorder(configWithPort(src, 9600), opts, nullptr, &result, log), 0);
	const double wall_s = (double)(bb_time_monotonic_ns() - t0) / 1e9;
	// THEN it took the line time, not less, and the stamps span it.
	const Read r = readBack(out);
	EXPECT_EQ(r.bytes, data);
	ASSERT_GE(r.t_ns.size(), 10u);
	const double span_s = (double)(r.t_ns.back() - r.t_ns.front()) / 1e9;
	EXPECT_GE(wall_s, 0.95);
	EXPECT_GE(span_s, 0.85);
	EXPECT_LT(span_s, 2.0);
	EXPECT_TRUE(result.ports[0].is_file);
	unlink(src.c_str());
	unlink(out.c_str());
}

TEST(Recorder, RecordsUdpDatagrams)
{
	// GIVEN a UDP input on the loopback interface
	bb::Config cfg;
	bb::UdpInputConfig u;
	u.name = "lan";
	u.bind_address = "127.0.0.1";
	u.port = 40000 + getpid() % 20000;
	cfg.sensors.udp.push_back(u);
	const std::string out = tmpPath("udp.mcap");
	RecorderRun run(cfg, out);
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.passes >= 1; })); // bound before the loop
	// WHEN two datagrams arrive
	const int fd = socket(AF_INET, SOCK_DGRAM, 0);
	sockaddr_in a{};
	a.sin_family = AF_INET;
	a.sin_port = htons((uint16_t)u.port);
	a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	const std::string d1 = "$GPHDT,1.0,T*00\r\n", d2 = "\\s:AI01*00\\!AIVDM,1,1,,A,1,0*00\r\n";
	sendto(fd, d1.data(), d1.size(), 0, (sockaddr *)&a, sizeof a);
	sendto(fd, d2.data(), d2.size(), 0, (sockaddr *)&a, sizeof a);
	close(fd);
	ASSERT_TRUE(run.waitUntil([&] { return run.progress.messages == 2; }));
	run.finish();
	// THEN both are recorded, one message each, unchanged
	ASSERT_EQ(run.rc, 0) << run.log.str();
	bb::mcap::Reader reader;
	ASSERT_EQ(reader.open(out), 0);
	bb::mcap::Message m;
	std::vector<std::string> got;
	while (reader.next(&m) > 0) {
		EXPECT_EQ(reader.channels().at(m.channel_id).topic, "/udp/lan");
		got.emplace_back(m.data.begin(), m.data.end());
	}
	ASSERT_EQ(got.size(), 2u);
	EXPECT_EQ(got[0], d1);
	EXPECT_EQ(got[1], d2);
	unlink(out.c_str());
}
