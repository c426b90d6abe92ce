// SPDX-License-Identifier: MIT
#include <bb/live/recording_setup.h>

#include <bb/config/config.h>
#include <bb/log/channels.h>
#include <bb/time.h>

namespace bb::live {

mcap::WriterOptions recordingWriterOptions(const Config &cfg, const std::string &version)
{
	mcap::WriterOptions o;
	o.library = version;
	switch (cfg.outputs.recording.compression) {
	case Compression::kLz4:
		o.compression = mcap::Compression::Lz4;
		break;
	case Compression::kNone:
		o.compression = mcap::Compression::None;
		break;
	case Compression::kZstd:
	default:
		o.compression = mcap::Compression::Zstd;
		break;
	}
	o.chunk_duration_ns = (uint64_t)cfg.outputs.recording.chunk_duration_ms * BB_NS_PER_MS;
	return o;
}

void addRecordingMetadata(mcap::Writer &w, const Config &cfg, const std::string &config_path,
			  const std::string &version)
{
	bb_clock_pair clocks;
	bb_time_clock_pair(&clocks);
	w.addMetadata(rec::kSessionMetadata, {{"bridgebox_version", version},
					      {"clock_mono_ns", std::to_string(clocks.t_mono_ns)},
					      {"clock_utc_ns", std::to_string(clocks.t_utc_ns)},
					      {"clock_uncertainty_ns", std::to_string(clocks.uncertainty_ns)}});
	w.addMetadata(rec::kConfigMetadata, {{"path", config_path}, {"yaml", configToYaml(cfg)}});
}

int addSerialChannel(mcap::Writer &w, const SerialPortConfig &c)
{
	return w.addChannel(rec::serialTopic(c.name), rec::kSerialEncoding, 0,
			    {{"input", c.name},
			     {"device", c.device},
			     {"baud_bd", std::to_string(c.baud_bd)},
			     {"data_bits", std::to_string(c.data_bits)},
			     {"parity", enumName(c.parity)},
			     {"stop_bits", std::to_string(c.stop_bits)},
			     {"role", enumName(c.role)},
			     {"latency_ms", std::to_string(c.latency_ms)}});
}

int addUdpChannel(mcap::Writer &w, const UdpInputConfig &c)
{
	return w.addChannel(rec::udpTopic(c.name), rec::kUdpEncoding, 0,
			    {{"input", c.name},
			     {"bind_address", c.bind_address},
			     {"port", std::to_string(c.port)},
			     {"role", enumName(c.role)},
			     {"latency_ms", std::to_string(c.latency_ms)}});
}

int addImuChannel(mcap::Writer &w, const ImuConfig &c)
{
	return w.addChannel(rec::imuTopic("imu0"), rec::kImuFifoEncoding, 0,
			    {{"input", "imu"},
			     {"chip", enumName(c.chip)},
			     {"odr_hz", std::to_string(c.odr_hz)},
			     {"accel_range_g", std::to_string(c.accel_range_g)},
			     {"gyro_range_dps", std::to_string(c.gyro_range_dps)},
			     {"device", "/dev/i2c-" + std::to_string(c.i2c_bus)},
			     {"address", std::to_string(c.address)},
			     {"packet", "3"}});
}

int addCameraChannel(mcap::Writer &w, const CameraSensorConfig &c)
{
	return w.addChannel(rec::cameraTopic("cam0"), rec::kFrameEncoding, 0,
			    {{"input", "camera"},
			     {"backend", enumName(c.backend)},
			     {"device", c.device},
			     {"record_format", enumName(c.record_format)},
			     {"jpeg_quality", std::to_string(c.record_jpeg_quality)}});
}

} // namespace bb::live
