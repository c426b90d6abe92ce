// SPDX-License-Identifier: MIT
#include "recorder.h"
#include "cli.h"
#include "record_sources.h"
#include "recording_setup.h"
#include "serial_input.h"

#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/log/channels.h>
#include <bb/ingest/input_layer.h>
#include <bb/log/mcap_writer.h>
#include <bb/serial.h>
#include <bb/udp.h>
#include <bb/time.h>

#include <algorithm>
#include <cerrno>
#include <memory>
#include <poll.h>
#include <unistd.h>

namespace bb::app {

namespace {

// One configured UDP input.
struct UdpInput {
	UdpInputConfig cfg;
	bb_udp *sock = nullptr;
	uint16_t channel = 0;
	PortStats stats;
};

} // namespace

std::string resolveDevicePath(const std::string &device, const std::string &config_path)
{
	if (device.empty() || device[0] == '/' || config_path.empty())
		return device;
	const size_t slash = config_path.rfind('/');
	if (slash == std::string::npos)
		return device;
	return config_path.substr(0, slash + 1) + device;
}

int runRecorder(const Config &cfg, const RecordOptions &opts, const std::atomic<bool> *stop,
		RecordResult *result, std::ostream &log)
{
	mcap::Writer writer;
	int ret = writer.open(opts.out_path, recordingWriterOptions(cfg));
	if (ret < 0) {
		log << "record: cannot create " << opts.out_path << ": " << bb_strerror(ret) << "\n";
		return ret;
	}
	addRecordingMetadata(writer, cfg, opts.config_path);

	struct Port {
		std::unique_ptr<SerialInput> in;
		uint16_t channel = 0;
	};
	std::vector<Port> ports;
	for (const SerialPortConfig &c : cfg.sensors.serial) {
		Port p;
		p.in = std::make_unique<SerialInput>(c, resolveDevicePath(c.device, opts.config_path), opts.reopen_interval_ns);
		ret = addSerialChannel(writer, c);
		if (ret < 0) {
			log << "record: cannot add channel for " << c.name << ": " << bb_strerror(ret) << "\n";
			return ret;
		}
		p.channel = static_cast<uint16_t>(ret);
		ports.push_back(std::move(p));
	}
	std::vector<UdpInput> udps;
	for (const UdpInputConfig &c : cfg.sensors.udp) {
		UdpInput u;
		u.cfg = c;
		u.stats.name = c.name;
		ret = addUdpChannel(writer, c);
		if (ret < 0)
			return ret;
		u.channel = static_cast<uint16_t>(ret);
		ret = bb_udp_open(&u.sock, c.bind_address.c_str(), (uint16_t)c.port);
		if (ret < 0) {
			// A socket that cannot be bound is a configuration problem of
			// this host, not of the sensor: say so and record the rest.
			log << "record: " << c.name << ": cannot bind " << c.bind_address << ":" << c.port << ": "
			    << bb_strerror(ret) << "\n";
			u.stats.open_failures++;
			u.sock = nullptr;
		}
		udps.push_back(u);
	}
	ImuRecorder imu;
	CameraRecorder camera;
	if ((ret = imu.setup(cfg, opts, writer, log)) < 0 || (ret = camera.setup(cfg, opts, writer, log)) < 0) {
		log << "record: cannot add a channel: " << bb_strerror(ret) << "\n";
		return ret;
	}
	const bool devices = imu.nextDue() != UINT64_MAX || camera.nextDue() != UINT64_MAX;
	if (ports.empty() && udps.empty() && !devices)
		log << "record: the configuration has no inputs; recording the session only\n";

	// The live counters: what the box's own input layer makes of the bytes
	// as they are recorded (the same counts `replay` prints later).
	ingest::InputLayer layer(cfg);
	const ingest::InputLayer::Sinks no_sinks;
	const uint64_t t_start = bb_time_monotonic_ns();
	const uint64_t t_end = opts.duration_s > 0 ? t_start + (uint64_t)(opts.duration_s * 1e9) : 0;
	uint64_t next_flush = t_start + BB_NS_PER_S;
	int write_error = 0;
	std::vector<uint8_t> buf(4096);

	while (!(stop && stop->load()) && !write_error) {
		uint64_t now = bb_time_monotonic_ns();
		if (t_end && now >= t_end)
			break;
		bool all_files_done = !ports.empty() && !devices;
		std::vector<pollfd> fds;
		bool pacing = false;
		for (Port &p : ports) {
			const int fd = p.in->prepare(now, log);
			all_files_done = all_files_done && p.in->finished();
			if (p.in->pacing())
				pacing = true; // regular files are always readable: pace by time
			else if (fd >= 0)
				fds.push_back({fd, POLLIN, 0});
		}
		for (const UdpInput &u : udps)
			if (u.sock)
				fds.push_back({bb_udp_fd(u.sock), POLLIN, 0});
		if (all_files_done)
			break;
		if (camera.fd() >= 0)
			fds.push_back({camera.fd(), POLLIN, 0});
		int timeout_ms = pacing ? 10 : 100;
		for (uint64_t due : {imu.nextDue(), camera.nextDue()})
			if (due != UINT64_MAX)
				timeout_ms = std::min<int>(timeout_ms, due > now ? (int)((due - now) / BB_NS_PER_MS) : 0);
		poll(fds.data(), fds.size(), timeout_ms);
		now = bb_time_monotonic_ns();
		if ((ret = imu.step(now, writer, result, log)) < 0 || (ret = camera.step(now, writer, result, log)) < 0) {
			log << "record: write failed: " << bb_strerror(ret) << "\n";
			write_error = ret;
			break;
		}

		for (size_t i = 0; i < ports.size(); i++) {
			Port &p = ports[i];
			uint64_t t_rx = 0;
			const int n = p.in->read(now, buf.data(), buf.size(), &t_rx, log);
			if (n <= 0)
				continue;
			layer.feed({ingest::InputKind::kSerial, (uint16_t)i, t_rx, 0, buf.data(), (size_t)n}, no_sinks);
			ret = writer.write(p.channel, t_rx, bb_time_monotonic_ns(), buf.data(), (size_t)n);
			if (ret < 0) {
				log << "record: write failed: " << bb_strerror(ret) << "\n";
				write_error = ret;
				break;
			}
			result->messages++;
		}
		for (size_t i = 0; i < udps.size(); i++) {
			UdpInput &u = udps[i];
			uint64_t t_rx = 0;
			int n;
			while (u.sock && !write_error && (n = bb_udp_read(u.sock, buf.data(), buf.size(), &t_rx)) >= 0) {
				u.stats.bytes += (uint64_t)n;
				u.stats.reads++;
				layer.feed({ingest::InputKind::kUdp, (uint16_t)i, t_rx, 0, buf.data(), (size_t)n}, no_sinks);
				ret = writer.write(u.channel, t_rx, t_rx, buf.data(), (size_t)n);
				if (ret < 0) {
					log << "record: write failed: " << bb_strerror(ret) << "\n";
					write_error = ret;
					break;
				}
				result->messages++;
			}
		}
		if (opts.progress) {
			uint32_t open = 0;
			uint64_t bytes = 0, failures = 0;
			for (const Port &p : ports) {
				open += p.in->isOpen();
				bytes += p.in->stats().bytes;
				failures += p.in->stats().open_failures;
			}
			opts.progress->ports_open = open;
			opts.progress->serial_bytes = bytes;
			opts.progress->open_failures = failures;
			opts.progress->messages = result->messages;
			opts.progress->passes++;
		}
		if (now >= next_flush && !write_error) {
			// Bounded loss on power failure: close the chunk and sync.
			ret = writer.flush();
			if (ret < 0) {
				log << "record: flush failed: " << bb_strerror(ret) << "\n";
				write_error = ret;
			}
			next_flush = now + BB_NS_PER_S;
		}
	}

	layer.flush(no_sinks);
	auto framing = [](PortStats ps, const ingest::NmeaSampler &d) {
		const bb_nmea_counters &c = d.counters();
		ps.sentences = c.sentences_ok;
		ps.decoded = c.decoded;
		ps.rejected = c.bad_checksum + c.too_long + c.bad_characters + c.truncated + c.bad_tag_block;
		ps.fixes = d.fixes();
		return ps;
	};
	for (size_t i = 0; i < ports.size(); i++)
		result->ports.push_back(framing(ports[i].in->stats(), layer.serial(i)));
	ports.clear();
	for (size_t i = 0; i < udps.size(); i++) {
		bb_udp_close(udps[i].sock);
		result->ports.push_back(framing(udps[i].stats, layer.udp(i)));
	}
	imu.finish(result);
	camera.finish(result);
	ret = writer.close();
	if (ret < 0 && !write_error) {
		log << "record: closing " << opts.out_path << " failed: " << bb_strerror(ret) << "\n";
		write_error = ret;
	}
	return write_error;
}

} // namespace bb::app
