// SPDX-License-Identifier: MIT
// The serial driver, framer and decoders together against a real
// pseudo-terminal: a writer process sends GGA/HDT at the pace of a 4800 Bd
// line with noise mixed in (binary garbage, a bad checksum, a half sentence
// cut by a new one), then the device vanishes and comes back under the same
// name (a USB adapter unplugged and plugged in). The reader decodes every
// good sentence, rejects every bad one with the right reason, and reopens.
#include <bb/nmea.h>
#include <bb/nmea_framer.h>
#include <bb/serial.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

const bb_serial_config k4800{4800, 8, 1, BB_SERIAL_PARITY_NONE};

std::string withChecksum(const std::string &body)
{
	unsigned sum = 0;
	for (char c : body)
		sum ^= (unsigned char)c;
	char buf[8];
	std::snprintf(buf, sizeof buf, "*%02X\r\n", sum);
	return "$" + body + buf;
}

// One "session" of the talker: 10 good sentences and 3 faults, at 4800 Bd.
std::string talkerBytes(int session)
{
	std::string out;
	for (int i = 0; i < 5; i++) {
		char gga[128];
		std::snprintf(gga, sizeof gga, "GPGGA,1200%02d.00,2529.56793,S,04829.32639,W,1,12,0.9,5.0,M,0.0,M,,",
			      session * 10 + i);
		out += withChecksum(gga);
		out += withChecksum("HEHDT," + std::to_string(100 + i) + ".5,T");
	}
	out += std::string("\x01\xff\x80 binary noise \x00\x7f", 20);        // garbage between sentences
	std::string bad = withChecksum("HEHDT,200.0,T");
	bad[bad.size() - 3] = bad[bad.size() - 3] == '0' ? '1' : '0';         // bad checksum
	out += bad;
	out += "$GPGGA,120059.00,2529.5";                                    // cut by the next '$'
	out += withChecksum("HEHDT,300.0,T");
	return out;
}

// Child: write the bytes to the pty master at the line's pace (the sleep
// paces the producer, it waits for nothing), then stay until the reader says
// it has every byte: the device vanishes when the master closes, and a
// hang-up drops what the reader has not read yet. The 10 s bound only ends a
// broken run; the reader's own loop gives up at the same time.
void writer(int master, const std::string &bytes, int drained)
{
	const useconds_t char_us = 10 * 1000000 / 4800;
	for (size_t i = 0; i < bytes.size(); i += 8) {
		const size_t n = std::min<size_t>(8, bytes.size() - i);
		if (write(master, bytes.data() + i, n) != (ssize_t)n)
			_exit(1);
		usleep((useconds_t)n * char_us);
	}
	pollfd p{drained, POLLIN, 0};
	_exit(poll(&p, 1, 10000) == 1 ? 0 : 2);
}

struct Reader {
	bb_nmea_framer framer;
	int hdt = 0, gga = 0;
	explicit Reader()
	{
		bb_nmea_framer_config c{};
		c.max_length = 82;
		c.require_checksum = true;
		bb_nmea_framer_init(&framer, &c);
	}
	void feed(const uint8_t *p, size_t n)
	{
		while (n > 0) {
			bb_nmea_sentence s;
			size_t used = 0;
			const int ret = bb_nmea_framer_push(&framer, p, n, &used, &s);
			p += used;
			n -= used;
			if (ret == -EAGAIN)
				break;
			bb_nmea_message m;
			if (ret == 0 && bb_nmea_framer_decode(&framer, &s, &m) == 0) {
				hdt += m.type == BB_NMEA_HDT;
				gga += m.type == BB_NMEA_GGA;
			}
		}
	}
};

} // namespace

TEST(PtyDecode, DecodesAt4800BdWithNoiseAndSurvivesTheDeviceVanishing)
{
	const std::string link = "/tmp/bb-pty-" + std::to_string(getpid());
	Reader r;
	bb_serial *dev = nullptr;
	int reopened = 0;
	for (int session = 0; session < 2; session++) {
		// GIVEN a talker on a fresh pty behind a stable name
		int master, slave;
		char name[64];
		ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
		unlink(link.c_str());
		ASSERT_EQ(symlink(name, link.c_str()), 0);
		// The reader (re)opens by the stable name. The pty and the link
		// exist already: the open has nothing to wait for.
		ASSERT_EQ(bb_serial_open(&dev, link.c_str(), &k4800), 0);
		reopened += session > 0;
		const std::string bytes = talkerBytes(session);
		int drained[2];
		ASSERT_EQ(pipe2(drained, O_CLOEXEC), 0);
		const pid_t pid = fork();
		ASSERT_GE(pid, 0);
		if (pid == 0) {
			close(slave);
			close(drained[1]);
			writer(master, bytes, drained[0]);
		}
		close(drained[0]);
		// WHEN the reader reads until the talker goes away
		close(master); // the child holds its own copy
		bool gone = false;
		size_t got = 0;
		const uint64_t stop = bb_time_monotonic_ns() + 10 * BB_NS_PER_S;
		while (!gone && bb_time_monotonic_ns() < stop) {
			pollfd p{bb_serial_fd(dev), POLLIN, 0};
			poll(&p, 1, 100);
			uint8_t buf[256];
			uint64_t t;
			int n;
			while ((n = bb_serial_read(dev, buf, sizeof buf, &t)) > 0) {
				r.feed(buf, (size_t)n);
				got += (size_t)n;
			}
			if (got >= bytes.size() && drained[1] >= 0) {
				close(drained[1]); // every byte is in: the talker may go
				drained[1] = -1;
			}
			if (n == -ENODEV) {
				gone = true;
				bb_serial_close(dev);
				dev = nullptr;
			}
		}
		if (drained[1] >= 0)
			close(drained[1]);
		int status = 0;
		waitpid(pid, &status, 0);
		close(slave);
		EXPECT_TRUE(gone) << "the vanished device was not noticed";
		EXPECT_EQ(WEXITSTATUS(status), 0);
	}
	unlink(link.c_str());
	// THEN every good sentence was decoded once, and each fault counted.
	EXPECT_EQ(reopened, 1);
	EXPECT_EQ(r.gga, 10);
	EXPECT_EQ(r.hdt, 12);
	EXPECT_EQ(r.framer.counters.bad_checksum, 2u);
	EXPECT_EQ(r.framer.counters.truncated, 2u);
	EXPECT_GE(r.framer.counters.bytes_discarded, 40u);
}
