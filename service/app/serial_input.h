// SPDX-License-Identifier: MIT
// One configured serial input as the recorder and `bridgebox run` read it:
// a tty (reopened when it vanishes, waited for when it is missing) or a
// regular file replayed as a source, paced at the port's baud rate as a UART
// would deliver it.
#pragma once

#include "recorder.h"

#include <bb/serial.h>

#include <cstdint>
#include <ostream>
#include <string>

namespace bb::app {

class SerialInput
{
public:
	SerialInput(const SerialPortConfig &c, const std::string &path, uint64_t retry_ns);
	~SerialInput();
	SerialInput(const SerialInput &) = delete;
	SerialInput &operator=(const SerialInput &) = delete;

	// Open when due. Returns the descriptor to poll (a tty), or -1.
	int prepare(uint64_t now_ns, std::ostream &log);
	// True when the source is a file that is open and must be paced by time.
	bool pacing() const { return dev_ && is_file_; }
	// Read what is there (for a file: what the line time allows by now).
	// Returns bytes read (> 0) with *t_rx_ns, 0 for nothing, -ENODEV when
	// the device went away or the file ended (already handled).
	int read(uint64_t now_ns, uint8_t *buf, size_t cap, uint64_t *t_rx_ns, std::ostream &log);
	bool finished() const { return finished_; }
	bool isOpen() const { return dev_ != nullptr; }
	const SerialPortConfig &config() const { return cfg_; }
	const PortStats &stats() const { return stats_; }

private:
	void tryOpen(uint64_t now_ns, std::ostream &log);

	SerialPortConfig cfg_;
	std::string path_;
	bb_serial_config line_{};
	uint64_t retry_ns_;
	bb_serial *dev_ = nullptr;
	bool is_file_ = false, finished_ = false, ever_opened_ = false;
	uint64_t next_open_ns_ = 0, file_start_ns_ = 0, file_bytes_ = 0;
	PortStats stats_;
};

} // namespace bb::app
