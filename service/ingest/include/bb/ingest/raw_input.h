// SPDX-License-Identifier: MIT
// One raw input of the box, as a driver delivered it: the bytes of one
// serial read or one UDP datagram, one IMU FIFO burst, a camera frame
// message, or a tick of the box's clock. `bridgebox run` makes these from
// its input threads, every replay from a recording's channels
// (RecordingRouter); both hand them to the same Pipeline::input().
#pragma once

#include <cstddef>
#include <cstdint>

namespace bb::ingest {

enum class InputKind : uint8_t {
	kSerial,     // bytes of one read(2) of a serial port; t = receive time of the first byte
	kUdp,        // one datagram; t = receive time
	kImu,        // one FIFO burst, the bytes as read; t = when the read returned
	kFrame,      // a recorded camera frame message (rec::FrameHeader + payload); t = exposure
		     // midpoint, t_publish = when the driver received the buffer
	kTick,       // the box's clock advanced without data (live: the frame clock when no
		     // camera runs); recorded so that a replay advances the filter alike
	kBlankFrame, // the box drew the overlay without a camera picture at t
};

struct RawInput {
	InputKind kind = InputKind::kSerial;
	uint16_t port = 0;          // kSerial: index in sensors.serial; kUdp: in sensors.udp
	uint64_t t_ns = 0;          // CLOCK_MONOTONIC
	uint64_t t_publish_ns = 0;  // kFrame only
	const uint8_t *data = nullptr;
	size_t len = 0;
};

const char *inputKindName(InputKind k);

} // namespace bb::ingest
