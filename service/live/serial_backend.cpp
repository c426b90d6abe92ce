// SPDX-License-Identifier: MIT
// A serial input: a tty, polled, or a regular file replayed as a source and
// paced at the port's baud rate, as a UART would deliver it.
#include <bb/live/backends.h>

#include <bb/err.h>
#include <bb/serial.h>
#include <bb/time.h>

#include <algorithm>
#include <cerrno>

namespace bb::live {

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

// A paced file is read every this often (a tty waits in poll).
constexpr uint64_t kFilePaceNs = 10 * BB_NS_PER_MS;

class SerialBackend : public Backend
{
public:
	SerialBackend(const SerialPortConfig &c, const std::string &path, uint16_t port)
		: path_(path), port_(port), line_(lineSettings(c))
	{
	}
	~SerialBackend() override { close(); }

	std::string describe() const override { return path_; }

	int open(uint64_t now_ns, std::string *why) override
	{
		const int ret = bb_serial_open(&dev_, path_.c_str(), &line_);
		if (ret < 0) {
			dev_ = nullptr;
			*why = bb_strerror(ret);
			return ret;
		}
		is_file_ = !bb_serial_is_tty(dev_);
		file_start_ns_ = now_ns;
		file_bytes_ = 0;
		return 0;
	}

	int fd() const override { return dev_ && !is_file_ ? bb_serial_fd(dev_) : -1; }

	uint64_t due(uint64_t now_ns) const override { return dev_ && is_file_ ? now_ns + kFilePaceNs : UINT64_MAX; }

	int read(uint64_t now_ns, const Sink &sink, std::string *note) override
	{
		size_t want = sizeof buf_;
		if (is_file_) {
			// No more than the line time since the file opened allows.
			const uint64_t ct = bb_serial_char_time_ns(&line_);
			const uint64_t due = ct ? (now_ns - file_start_ns_) / ct : UINT64_MAX;
			if (due <= file_bytes_)
				return 0;
			want = (size_t)std::min<uint64_t>(want, due - file_bytes_);
		}
		Reading r;
		r.kind = ingest::InputKind::kSerial;
		r.port = port_;
		const int n = bb_serial_read(dev_, buf_, want, &r.t_ns);
		if (n > 0) {
			file_bytes_ += (uint64_t)n;
			r.data = buf_;
			r.len = (size_t)n;
			const int ret = sink(r);
			return ret < 0 ? ret : 1;
		}
		if (n == -ENODEV)
			return is_file_ ? -ENODATA : -ENODEV;
		if (n != -EAGAIN)
			*note = std::string("read: ") + bb_strerror(n);
		return 0;
	}

	void close() override
	{
		if (dev_)
			bb_serial_close(dev_);
		dev_ = nullptr;
	}

	bool isFile() const override { return is_file_; }

private:
	std::string path_;
	uint16_t port_;
	bb_serial_config line_;
	bb_serial *dev_ = nullptr;
	bool is_file_ = false;
	uint64_t file_start_ns_ = 0, file_bytes_ = 0;
	uint8_t buf_[4096];
};

} // namespace

std::unique_ptr<Backend> makeSerialBackend(const SerialPortConfig &c, const std::string &path, uint16_t port)
{
	return std::make_unique<SerialBackend>(c, path, port);
}

} // namespace bb::live
