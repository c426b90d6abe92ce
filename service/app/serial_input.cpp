// SPDX-License-Identifier: MIT
#include "serial_input.h"

#include <bb/err.h>
#include <bb/time.h>

#include <algorithm>
#include <cerrno>

namespace bb::app {

namespace {

bb_serial_config lineSettings(const SerialPortConfig &c)
{
	bb_serial_config l{};
	l.baud_bd = static_cast<uint32_t>(c.baud_bd);
	l.data_bits = static_cast<uint8_t>(c.data_bits);
	l.stop_bits = static_cast<uint8_t>(c.stop_bits);
	l.parity = c.parity == Parity::kEven  ? BB_SERIAL_PARITY_EVEN
		   : c.parity == Parity::kOdd ? BB_SERIAL_PARITY_ODD
					      : BB_SERIAL_PARITY_NONE;
	return l;
}

} // namespace

SerialInput::SerialInput(const SerialPortConfig &c, const std::string &path, uint64_t retry_ns)
	: cfg_(c), path_(path), line_(lineSettings(c)), retry_ns_(retry_ns)
{
	stats_.name = c.name;
}

SerialInput::~SerialInput()
{
	if (dev_)
		bb_serial_close(dev_);
}

void SerialInput::tryOpen(uint64_t now, std::ostream &log)
{
	const int ret = bb_serial_open(&dev_, path_.c_str(), &line_);
	if (ret < 0) {
		dev_ = nullptr;
		if (stats_.open_failures++ == 0)
			log << "record: " << cfg_.name << ": cannot open " << path_ << ": " << bb_strerror(ret)
			    << " (retrying every " << retry_ns_ / BB_NS_PER_MS << " ms)\n";
		next_open_ns_ = now + retry_ns_;
		return;
	}
	is_file_ = !bb_serial_is_tty(dev_);
	stats_.is_file = is_file_;
	if (ever_opened_)
		stats_.reopens++;
	if (ever_opened_ || stats_.open_failures)
		log << "record: " << cfg_.name << ": " << path_ << " is open\n";
	ever_opened_ = true;
	file_start_ns_ = now;
	file_bytes_ = 0;
}

int SerialInput::prepare(uint64_t now, std::ostream &log)
{
	if (!dev_ && !finished_ && now >= next_open_ns_)
		tryOpen(now, log);
	return dev_ && !is_file_ ? bb_serial_fd(dev_) : -1;
}

int SerialInput::read(uint64_t now, uint8_t *buf, size_t cap, uint64_t *t_rx, std::ostream &log)
{
	if (!dev_)
		return 0;
	size_t want = cap;
	if (is_file_) {
		// A file source delivers bytes at the line's baud rate, as a UART
		// would: no more than the line time since it opened allows.
		const uint64_t ct = bb_serial_char_time_ns(&line_);
		const uint64_t due = ct ? (now - file_start_ns_) / ct : UINT64_MAX;
		if (due <= file_bytes_)
			return 0;
		want = (size_t)std::min<uint64_t>(want, due - file_bytes_);
	}
	const int n = bb_serial_read(dev_, buf, want, t_rx);
	if (n > 0) {
		file_bytes_ += (uint64_t)n;
		stats_.bytes += (uint64_t)n;
		stats_.reads++;
		return n;
	}
	if (n == -ENODEV) {
		bb_serial_close(dev_);
		dev_ = nullptr;
		if (is_file_) {
			finished_ = true;
		} else {
			log << "record: " << cfg_.name << ": " << path_ << " vanished; reopening\n";
			next_open_ns_ = now + retry_ns_;
		}
		return -ENODEV;
	}
	if (n != -EAGAIN)
		log << "record: " << cfg_.name << ": read: " << bb_strerror(n) << "\n";
	return 0;
}

} // namespace bb::app
