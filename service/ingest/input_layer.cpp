// SPDX-License-Identifier: MIT
#include <bb/ingest/input_layer.h>

#include <bb/config/config.h>

namespace bb::ingest {

const char *inputKindName(InputKind k)
{
	switch (k) {
	case InputKind::kSerial:
		return "serial";
	case InputKind::kUdp:
		return "udp";
	case InputKind::kImu:
		return "imu";
	case InputKind::kFrame:
		return "frame";
	case InputKind::kTick:
		return "tick";
	case InputKind::kBlankFrame:
		return "blank-frame";
	}
	return "?";
}

NmeaSamplerConfig nmeaSamplerConfig(const SerialPortConfig &p, uint16_t source)
{
	NmeaSamplerConfig nc;
	nc.source = source;
	nc.baud_bd = p.baud_bd;
	nc.latency_ns = (uint64_t)p.latency_ms * 1000000ULL;
	nc.max_sentence_length = p.max_sentence_length;
	nc.require_checksum = p.require_checksum;
	nc.roll_sign = p.roll_positive == RollPositive::kPortDown ? -1.0f : 1.0f;
	nc.pitch_sign = p.pitch_positive == PitchPositive::kBowDown ? -1.0f : 1.0f;
	nc.heave_sign = p.heave_positive == HeavePositive::kDown ? -1.0f : 1.0f;
	return nc;
}

NmeaSamplerConfig nmeaSamplerConfig(const UdpInputConfig &u, uint16_t source)
{
	const SerialPortConfig defaults;
	NmeaSamplerConfig nc;
	nc.source = source;
	nc.baud_bd = 0; // a datagram arrives whole: no line time to correct
	nc.latency_ns = (uint64_t)u.latency_ms * 1000000ULL;
	nc.max_sentence_length = defaults.max_sentence_length;
	nc.require_checksum = defaults.require_checksum;
	return nc;
}

InputLayer::InputLayer(const Config &cfg)
{
	// Sources number the serial ports first, then the UDP inputs, as the
	// samples' `source` field says in docs/PIPELINE.md.
	for (size_t i = 0; i < cfg.sensors.serial.size(); i++)
		serial_.emplace_back(nmeaSamplerConfig(cfg.sensors.serial[i], (uint16_t)i));
	for (size_t i = 0; i < cfg.sensors.udp.size(); i++)
		udp_.emplace_back(nmeaSamplerConfig(cfg.sensors.udp[i], (uint16_t)(cfg.sensors.serial.size() + i)));
	if (cfg.sensors.imu.enabled) {
		const bb_imu_chip *chip = bb_imu_chip_find(enumName(cfg.sensors.imu.chip));
		bb_imu_config ic{};
		ic.odr_hz = cfg.sensors.imu.odr_hz;
		ic.accel_range_g = cfg.sensors.imu.accel_range_g;
		ic.gyro_range_dps = cfg.sensors.imu.gyro_range_dps;
		have_imu_ = chip && bb_imu_timestamper_init(&imu_ts_, chip, &ic, 0, 0) == 0;
		imu_c_.configured = have_imu_;
		imu_buf_.resize(BB_IMU_MAX_BURST_SAMPLES);
	}
}

bool InputLayer::feed(const RawInput &in, const Sinks &sinks)
{
	switch (in.kind) {
	case InputKind::kSerial:
		if (in.port < serial_.size())
			serial_[in.port].feed(in.data, in.len, in.t_ns, sinks.nmea);
		else
			unknown_port_++;
		return true;
	case InputKind::kUdp:
		if (in.port < udp_.size())
			udp_[in.port].feed(in.data, in.len, in.t_ns, sinks.nmea);
		else
			unknown_port_++;
		return true;
	case InputKind::kImu: {
		if (!have_imu_) {
			unknown_port_++;
			return true;
		}
		imu_c_.bursts++;
		imu_c_.bytes += in.len;
		const int n = bb_imu_timestamper_feed(&imu_ts_, in.data, in.len, in.t_ns, 0, imu_buf_.data(),
						      imu_buf_.size());
		if (n < 0) {
			imu_c_.rejected_bursts++;
			return true;
		}
		imu_c_.samples += (uint64_t)n;
		if (n > 0 && sinks.imu)
			sinks.imu(imu_buf_.data(), n);
		return true;
	}
	default:
		return false;
	}
}

void InputLayer::flush(const Sinks &sinks)
{
	for (NmeaSampler &s : serial_)
		s.flush(sinks.nmea);
	for (NmeaSampler &s : udp_)
		s.flush(sinks.nmea);
}

} // namespace bb::ingest
