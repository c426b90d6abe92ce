// SPDX-License-Identifier: MIT
#include <bb/live/recorder.h>

#include <bb/live/config_sources.h>
#include <bb/live/recording_setup.h>
#include <bb/live/source_poller.h>

#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/ingest/input_layer.h>
#include <bb/log/mcap_writer.h>
#include <bb/time.h>

#include <memory>

namespace bb::live {

namespace {

// The recorder's wait when nothing is due: short enough to see a stop soon.
constexpr int kMaxWaitMs = 100;

// Where each source's readings go: its channel and, for frames, the encoder.
class RecordingSink
{
public:
	RecordingSink(const Config &cfg, mcap::Writer &w, ingest::InputLayer &layer, RecordResult *r)
		: cfg_(cfg), w_(w), layer_(layer), r_(r)
	{
	}

	// Adds the channel of every source. 0 or -errno.
	int addChannels(const std::vector<std::unique_ptr<LiveSource>> &sources, std::ostream &log)
	{
		for (const std::unique_ptr<LiveSource> &s : sources) {
			int ret = 0;
			switch (s->kind()) {
			case ingest::InputKind::kSerial:
				ret = serial_.emplace_back(addSerialChannel(w_, cfg_.sensors.serial[s->port()]));
				break;
			case ingest::InputKind::kUdp:
				ret = udp_.emplace_back(addUdpChannel(w_, cfg_.sensors.udp[s->port()]));
				break;
			case ingest::InputKind::kImu:
				ret = imu_ = addImuChannel(w_, cfg_.sensors.imu);
				break;
			case ingest::InputKind::kFrame:
				ret = addCamera(log);
				break;
			default:
				break;
			}
			if (ret < 0)
				return ret;
		}
		return 0;
	}

	int operator()(const Reading &rd)
	{
		int ret = 0;
		switch (rd.kind) {
		case ingest::InputKind::kSerial:
			layer_.feed({rd.kind, rd.port, rd.t_ns, 0, rd.data, rd.len}, no_sinks_);
			ret = w_.write((uint16_t)serial_[rd.port], rd.t_ns, bb_time_monotonic_ns(), rd.data, rd.len);
			break;
		case ingest::InputKind::kUdp:
			layer_.feed({rd.kind, rd.port, rd.t_ns, 0, rd.data, rd.len}, no_sinks_);
			ret = w_.write((uint16_t)udp_[rd.port], rd.t_ns, rd.t_ns, rd.data, rd.len);
			break;
		case ingest::InputKind::kImu:
			ret = w_.write((uint16_t)imu_, rd.t_ns, bb_time_monotonic_ns(), rd.data, rd.len);
			break;
		case ingest::InputKind::kFrame:
			return frame(*rd.frame);
		default:
			return 0;
		}
		if (ret >= 0)
			r_->messages++;
		return ret < 0 ? ret : 0;
	}

	const ingest::InputLayer::Sinks no_sinks_;
	uint64_t camera_bytes = 0, encode_errors = 0;

private:
	int addCamera(std::ostream &log)
	{
		const CameraSensorConfig &c = cfg_.sensors.camera;
		if (c.record_format == FrameRecording::kOff) {
			log << "record: camera: sensors.camera.record_format is off; frames are not recorded\n";
			return 0;
		}
		capture::EncoderOptions eo;
		eo.format = c.record_format == FrameRecording::kRaw ? capture::RecordFormat::kRaw : capture::RecordFormat::kJpeg;
		eo.jpeg_quality = c.record_jpeg_quality;
		enc_ = std::make_unique<capture::FrameEncoder>(eo);
		return camera_ = addCameraChannel(w_, c);
	}

	int frame(const capture::Frame &f)
	{
		if (!enc_)
			return 0;
		if (enc_->encode(f, &msg_) < 0) {
			encode_errors++;
			return 0;
		}
		const int ret = w_.write((uint16_t)camera_, f.frame.hdr.t_meas_ns, f.frame.hdr.t_rx_ns, msg_.data(),
					 msg_.size());
		if (ret < 0)
			return ret;
		r_->messages++;
		camera_bytes += msg_.size();
		return 0;
	}

	const Config &cfg_;
	mcap::Writer &w_;
	ingest::InputLayer &layer_;
	RecordResult *r_;
	std::vector<int> serial_, udp_;
	int imu_ = -1, camera_ = -1;
	std::unique_ptr<capture::FrameEncoder> enc_;
	std::vector<uint8_t> msg_;
};

PortStats portStats(const SourceStats &s, const ingest::NmeaSampler &d)
{
	PortStats ps;
	ps.name = s.name;
	ps.bytes = s.bytes;
	ps.reads = s.reads;
	ps.reopens = s.reopens;
	ps.open_failures = s.open_failures;
	ps.is_file = s.is_file;
	const bb_nmea_counters &c = d.counters();
	ps.sentences = c.sentences_ok;
	ps.decoded = c.decoded;
	ps.rejected = c.bad_checksum + c.too_long + c.bad_characters + c.truncated + c.bad_tag_block;
	ps.fixes = d.fixes();
	return ps;
}

void deviceStats(const LiveSource &src, const RecordingSink &sink, RecordResult *r)
{
	const SourceStats s = src.stats();
	const bool opened = s.open || s.reopens || s.vanished || !s.state.empty();
	if (src.kind() == ingest::InputKind::kImu) {
		r->imu.configured = true;
		r->imu.bursts = s.reads;
		r->imu.bytes = s.bytes;
		r->imu.samples = s.samples;
		r->imu.samples_lost = s.samples_lost;
		r->imu.bus_errors = s.errors;
		r->imu.state = opened ? s.state : "NOT OPEN";
	} else if (src.kind() == ingest::InputKind::kFrame) {
		r->camera.configured = true;
		r->camera.frames = s.reads;
		r->camera.bytes = sink.camera_bytes;
		r->camera.encode_errors = sink.encode_errors;
		r->camera.drops = s.drops;
		r->camera.lost = s.lost;
		r->camera.state = opened ? s.state : "NOT OPEN";
	}
}

} // namespace

int runRecorder(const Config &cfg, const RecordOptions &opts, const std::atomic<bool> *stop,
		RecordResult *result, std::ostream &log)
{
	mcap::Writer writer;
	int ret = writer.open(opts.out_path, recordingWriterOptions(cfg, opts.version));
	if (ret < 0) {
		log << "record: cannot create " << opts.out_path << ": " << bb_strerror(ret) << "\n";
		return ret;
	}
	addRecordingMetadata(writer, cfg, opts.config_path, opts.version);

	SourceOptions so;
	so.config_path = opts.config_path;
	so.lifecycle.reopen_interval_ns = opts.reopen_interval_ns;
	so.lifecycle.log_prefix = "record: ";
	so.open_imu_bus = opts.open_imu_bus;
	so.open_camera = opts.open_camera;
	std::vector<std::unique_ptr<LiveSource>> sources = sourcesFromConfig(cfg, so, log);

	// The live counters: what the box's own input layer makes of the bytes
	// as they are recorded (the same counts `replay` prints later).
	ingest::InputLayer layer(cfg);
	RecordingSink sink(cfg, writer, layer, result);
	if ((ret = sink.addChannels(sources, log)) < 0) {
		log << "record: cannot add a channel: " << bb_strerror(ret) << "\n";
		return ret;
	}
	if (sources.empty())
		log << "record: the configuration has no inputs; recording the session only\n";

	SourcePoller poller;
	std::vector<LiveSource *> serial;
	bool devices = false;
	for (const std::unique_ptr<LiveSource> &s : sources) {
		poller.add(s.get());
		if (s->kind() == ingest::InputKind::kSerial)
			serial.push_back(s.get());
		devices |= s->kind() == ingest::InputKind::kImu || s->kind() == ingest::InputKind::kFrame;
	}
	const uint64_t t_start = bb_time_monotonic_ns();
	const uint64_t t_end = opts.duration_s > 0 ? t_start + (uint64_t)(opts.duration_s * 1e9) : 0;
	uint64_t next_flush = t_start + BB_NS_PER_S;
	int write_error = 0;
	const Sink to_file = [&sink](const Reading &r) { return sink(r); };

	while (!(stop && stop->load()) && !write_error) {
		const uint64_t now = bb_time_monotonic_ns();
		if (t_end && now >= t_end)
			break;
		// Serial file sources end; devices and sockets do not, so a
		// recording of files alone stops when every file is read.
		bool files_done = !serial.empty() && !devices;
		for (const LiveSource *s : serial)
			files_done = files_done && s->finished();
		if (files_done)
			break;
		if ((ret = poller.pass(kMaxWaitMs, to_file, log)) < 0) {
			log << "record: write failed: " << bb_strerror(ret) << "\n";
			write_error = ret;
			break;
		}
		if (opts.progress) {
			uint32_t open = 0;
			uint64_t bytes = 0, failures = 0;
			for (const LiveSource *s : serial) {
				const SourceStats st = s->stats();
				open += st.open;
				bytes += st.bytes;
				failures += st.open_failures;
			}
			opts.progress->ports_open = open;
			opts.progress->serial_bytes = bytes;
			opts.progress->open_failures = failures;
			opts.progress->messages = result->messages;
			opts.progress->passes++;
		}
		const uint64_t t = bb_time_monotonic_ns();
		if (t >= next_flush) {
			// Bounded loss on power failure: close the chunk and sync.
			ret = writer.flush();
			if (ret < 0) {
				log << "record: flush failed: " << bb_strerror(ret) << "\n";
				write_error = ret;
			}
			next_flush = t + BB_NS_PER_S;
		}
	}

	layer.flush(sink.no_sinks_);
	for (const std::unique_ptr<LiveSource> &s : sources) {
		if (s->kind() == ingest::InputKind::kSerial)
			result->ports.push_back(portStats(s->stats(), layer.serial(s->port())));
		else if (s->kind() == ingest::InputKind::kUdp)
			result->ports.push_back(portStats(s->stats(), layer.udp(s->port())));
		else
			deviceStats(*s, sink, result);
	}
	sources.clear(); // every device closed before the file is
	ret = writer.close();
	if (ret < 0 && !write_error) {
		log << "record: closing " << opts.out_path << " failed: " << bb_strerror(ret) << "\n";
		write_error = ret;
	}
	return write_error;
}

} // namespace bb::live
