// SPDX-License-Identifier: MIT
// The serial driver against a real pseudo-terminal and the file back end.
#include <bb/serial.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <string>
#include <unistd.h>

namespace {

const bb_serial_config k4800{4800, 8, 1, BB_SERIAL_PARITY_NONE};

// Read until `want` bytes arrived or 2 s passed (poll, never a blind sleep).
std::string readFor(bb_serial *s, size_t want, uint64_t *first_t = nullptr)
{
	std::string got;
	const uint64_t deadline = bb_time_monotonic_ns() + 2 * BB_NS_PER_S;
	while (got.size() < want && bb_time_monotonic_ns() < deadline) {
		pollfd p{bb_serial_fd(s), POLLIN, 0};
		poll(&p, 1, 50);
		uint8_t buf[256];
		uint64_t t = 0;
		const int n = bb_serial_read(s, buf, sizeof buf, &t);
		if (n > 0) {
			if (got.empty() && first_t)
				*first_t = t;
			got.append(reinterpret_cast<char *>(buf), n);
		} else if (n != -EAGAIN) {
			break;
		}
	}
	return got;
}

} // namespace

TEST(Serial, RejectsBadSettings)
{
	bb_serial *s = nullptr;
	bb_serial_config c = k4800;
	c.baud_bd = 4801;
	EXPECT_EQ(bb_serial_open(&s, "/dev/null", &c), -EINVAL);
	c = k4800;
	c.data_bits = 6;
	EXPECT_EQ(bb_serial_open(&s, "/dev/null", &c), -EINVAL);
	EXPECT_EQ(bb_serial_open(&s, "/nonexistent/tty", &k4800), -ENOENT);
}

TEST(Serial, CharTime)
{
	EXPECT_EQ(bb_serial_char_time_ns(&k4800), 10ULL * 1000000000ULL / 4800ULL); // 8N1 = 10 bits
	bb_serial_config c{38400, 7, 2, BB_SERIAL_PARITY_EVEN};
	EXPECT_EQ(bb_serial_char_time_ns(&c), 11ULL * 1000000000ULL / 38400ULL);
}

TEST(Serial, ReadsFromPtyWithTimestamps)
{
	// GIVEN a pseudo-terminal opened as a 4800 Bd serial port
	int master, slave;
	char name[64];
	ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
	bb_serial *s = nullptr;
	ASSERT_EQ(bb_serial_open(&s, name, &k4800), 0);
	EXPECT_TRUE(bb_serial_is_tty(s));
	uint8_t buf[16];
	uint64_t t;
	EXPECT_EQ(bb_serial_read(s, buf, sizeof buf, &t), -EAGAIN);

	// WHEN a sentence is written at the other end
	const std::string sentence = "$GPHDT,123.4,T*31\r\n";
	const uint64_t before = bb_time_monotonic_ns();
	ASSERT_EQ(write(master, sentence.data(), sentence.size()), (ssize_t)sentence.size());
	uint64_t first_t = 0;
	const std::string got = readFor(s, sentence.size(), &first_t);

	// THEN the bytes arrive unchanged (raw mode: no CR/LF translation) and
	// the first byte is stamped no earlier than we opened the port.
	EXPECT_EQ(got, sentence);
	EXPECT_GE(first_t + 1, before - sentence.size() * bb_serial_char_time_ns(&k4800));
	EXPECT_LE(first_t, bb_time_monotonic_ns());

	// WHEN the other end goes away (a USB adapter unplugged)
	close(slave);
	close(master);
	// The hang-up wakes poll() (POLLHUP); 2 s is only the bound of a
	// regression, not a time the kernel needs.
	int ret = -EAGAIN;
	const uint64_t deadline = bb_time_monotonic_ns() + 2 * BB_NS_PER_S;
	while (ret == -EAGAIN && bb_time_monotonic_ns() < deadline) {
		pollfd p{bb_serial_fd(s), POLLIN, 0};
		poll(&p, 1, 100);
		ret = bb_serial_read(s, buf, sizeof buf, &t);
	}
	// THEN the driver says the device is gone
	EXPECT_EQ(ret, -ENODEV);
	bb_serial_close(s);
}

TEST(Serial, FileBackEndReadsToEnd)
{
	char path[] = "/tmp/bb-serial-XXXXXX";
	const int fd = mkstemp(path);
	ASSERT_GE(fd, 0);
	const std::string data(1000, 'x');
	ASSERT_EQ(write(fd, data.data(), data.size()), (ssize_t)data.size());
	close(fd);

	bb_serial *s = nullptr;
	ASSERT_EQ(bb_serial_open(&s, path, &k4800), 0);
	EXPECT_FALSE(bb_serial_is_tty(s));
	std::string got;
	uint8_t buf[300];
	uint64_t t, last_t = 0;
	int n;
	while ((n = bb_serial_read(s, buf, sizeof buf, &t)) > 0) {
		got.append(reinterpret_cast<char *>(buf), n);
		EXPECT_GE(t, last_t); // stamps never go backwards
		last_t = t;
	}
	EXPECT_EQ(n, -ENODEV);
	EXPECT_EQ(got, data);
	bb_serial_close(s);
	unlink(path);
}
