// SPDX-License-Identifier: MIT
// The input layer: the one owner of the per-port NMEA samplers (framer,
// decoders, GNSS epochs, AIS reassembly) and of the IMU FIFO timestamper,
// built from the configuration in force. `run`, `record` (its live
// counters), every `replay` and the tests feed it; nothing else turns raw
// bytes into samples, so a replay is by construction what the box did.
#pragma once

#include <bb/config/config_types.h>
#include <bb/imu_timestamper.h>
#include <bb/ingest/nmea_sampler.h>
#include <bb/ingest/raw_input.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bb::ingest {

// The sampler settings of a configured port: the one mapping from the
// configuration (no clamping: the key's own range holds).
NmeaSamplerConfig nmeaSamplerConfig(const SerialPortConfig &p, uint16_t source);
// UDP inputs have no framing keys of their own: a serial port's defaults.
NmeaSamplerConfig nmeaSamplerConfig(const UdpInputConfig &u, uint16_t source);

struct ImuInputCounters {
	bool configured = false;
	uint64_t bursts = 0, bytes = 0, samples = 0;
	uint64_t rejected_bursts = 0; // the timestamper refused the burst (bad length, time going back)
};

class InputLayer
{
public:
	struct Sinks {
		SampleSink nmea; // GNSS fixes, headings, AIS reports
		std::function<void(const bb_imu_sample *s, int n)> imu;
	};

	explicit InputLayer(const Config &cfg);

	// Serial, UDP and IMU inputs become samples handed to `sinks`; other
	// kinds are not the layer's (returns false).
	bool feed(const RawInput &in, const Sinks &sinks);
	// End of input: the open GNSS epochs.
	void flush(const Sinks &sinks);

	size_t serialPorts() const { return serial_.size(); }
	size_t udpPorts() const { return udp_.size(); }
	const NmeaSampler &serial(size_t i) const { return serial_[i]; }
	const NmeaSampler &udp(size_t i) const { return udp_[i]; }
	const ImuInputCounters &imu() const { return imu_c_; }
	// Inputs that named a port the configuration does not have.
	uint64_t unknownPort() const { return unknown_port_; }

private:
	std::vector<NmeaSampler> serial_, udp_;
	bool have_imu_ = false;
	bb_imu_timestamper imu_ts_{};
	std::vector<bb_imu_sample> imu_buf_;
	ImuInputCounters imu_c_;
	uint64_t unknown_port_ = 0;
};

} // namespace bb::ingest
