// SPDX-License-Identifier: MIT
#include "replay_out.h"

#include "gl_frame_renderer.h"

#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/log/channels.h>
#include <bb/output/video_writer.h>
#include <bb/pipeline/pipeline.h>
#include <bb/time.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sys/stat.h>

namespace bb::app {

namespace {

// Writes the video and, every still_every_s of the voyage, a PNG still.
class OutputSink : public pipeline::PictureSink
{
public:
	OutputSink(const ReplayOutOptions &o) : o_(o) {}
	int open(int w, int h, double fps, std::ostream &log)
	{
		const std::string path = o_.dir + "/overlay.mp4";
		const int ret = video_.open(path, w, h, fps);
		if (ret < 0) {
			log << "replay: " << path << ": " << video_.errorMessage() << "\n";
			return ret;
		}
		return 0;
	}
	int picture(const uint8_t *rgb, int w, int h, uint64_t t_ns) override
	{
		if (t0_ == 0)
			t0_ = t_ns;
		const int ret = video_.write(rgb, w * 3);
		if (ret < 0)
			return ret;
		const double t_s = (double)(t_ns - t0_) * 1e-9;
		if (t_s + 1e-9 >= next_still_s_) {
			char name[64];
			std::snprintf(name, sizeof name, "/still-%03.0fs.png", t_s);
			cv::Mat img(h, w, CV_8UC3, const_cast<uint8_t *>(rgb)), bgr;
			cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
			if (!cv::imwrite(o_.dir + name, bgr))
				return -EIO;
			stills_.push_back(name + 1);
			next_still_s_ += o_.still_every_s;
		}
		return 0;
	}
	int close() { return video_.close(); }
	std::string codec() const { return video_.codecName(); }
	int64_t frames() const { return video_.framesWritten(); }
	const std::vector<std::string> &stills() const { return stills_; }

private:
	ReplayOutOptions o_;
	output::VideoWriter video_;
	uint64_t t0_ = 0;
	double next_still_s_ = 5;
	std::vector<std::string> stills_;
};

} // namespace

int replayToOutput(mcap::Reader &reader, const std::string &path, const ReplayOutOptions &o, std::ostream &log)
{
	std::string yaml;
	for (const auto &[name, kv] : reader.metadata())
		if (name == rec::kConfigMetadata && kv.count("yaml"))
			yaml = kv.at("yaml");
	Config cfg;
	std::vector<ConfigError> errors;
	if (yaml.empty() || loadConfigString(yaml, "(recorded bb.config)", cfg, errors) < 0) {
		log << "replay: " << path << ": no usable bb.config in the recording (ports, installation)\n";
		return -EINVAL;
	}
	if (mkdir(o.dir.c_str(), 0755) < 0 && errno != EEXIST) {
		log << "replay: " << o.dir << ": " << bb_strerror(-errno) << "\n";
		return -errno;
	}
	const int w = cfg.installation.camera.image_size_px[0], h = cfg.installation.camera.image_size_px[1];
	auto renderer = std::make_unique<GlFrameRenderer>();
	std::string why;
	int ret = renderer->init(w, h, &why);
	if (ret < 0) {
		log << "replay: cannot render: " << why << "\n";
		return ret;
	}
	pipeline::Pipeline p(cfg, std::move(renderer));
	if (o.palette >= 0)
		p.setPalette(o.palette);
	OutputSink out(o);
	const double fps = o.fps > 0 ? o.fps : cfg.sensors.camera.fps_hz;
	if ((ret = out.open(w, h, fps, log)) < 0)
		return ret;
	p.addSink(&out);

	// Channels -> inputs, by the recorded configuration's names.
	enum Kind { kSerial, kUdp, kImu, kCamera };
	std::map<uint16_t, std::pair<Kind, size_t>> route;
	for (const auto &[id, ch] : reader.channels()) {
		const std::string name = ch.topic.substr(ch.topic.rfind('/') + 1);
		if (ch.message_encoding == rec::kSerialEncoding) {
			for (size_t i = 0; i < cfg.sensors.serial.size(); i++)
				if (cfg.sensors.serial[i].name == name)
					route[id] = {kSerial, i};
		} else if (ch.message_encoding == rec::kUdpEncoding) {
			for (size_t i = 0; i < cfg.sensors.udp.size(); i++)
				if (cfg.sensors.udp[i].name == name)
					route[id] = {kUdp, i};
		} else if (ch.message_encoding == rec::kImuFifoEncoding) {
			route[id] = {kImu, 0};
		} else if (ch.message_encoding == rec::kFrameEncoding) {
			bool have = false;
			for (auto &[k, v] : route)
				have = have || v.first == kCamera;
			if (!have) // the first camera
				route[id] = {kCamera, 0};
		}
	}
	const uint64_t wall0 = bb_time_monotonic_ns();
	double frame_ms_sum = 0, frame_ms_max = 0, e2e_ms_sum = 0, e2e_ms_max = 0;
	uint64_t frames = 0;
	mcap::Message m;
	int r;
	while ((r = reader.next(&m)) > 0) {
		const auto it = route.find(m.channel_id);
		if (it == route.end()) {
			p.tick(m.log_time_ns);
			continue;
		}
		switch (it->second.first) {
		case kSerial:
			p.serialBytes(it->second.second, m.data.data(), m.data.size(), m.log_time_ns);
			break;
		case kUdp:
			p.udpDatagram(it->second.second, m.data.data(), m.data.size(), m.log_time_ns);
			break;
		case kImu:
			p.imuBurst(m.data.data(), m.data.size(), m.log_time_ns);
			break;
		case kCamera: {
			capture::Frame f{};
			if (capture::frameFromMessage(m.data.data(), m.data.size(), &f) < 0)
				break;
			f.frame.hdr.t_rx_ns = m.publish_time_ns;
			const uint64_t t0 = bb_time_monotonic_ns();
			if ((ret = p.frame(f)) < 0) {
				log << "replay: frame at " << f.frame.hdr.t_meas_ns << " ns: " << bb_strerror(ret) << "\n";
				out.close();
				return ret;
			}
			const double ms = (double)(bb_time_monotonic_ns() - t0) * 1e-6;
			frame_ms_sum += ms;
			frame_ms_max = std::max(frame_ms_max, ms);
			// Capture to present: exposure midpoint to the buffer's arrival
			// (recorded), plus what this machine took to draw it.
			const double e2e = (double)(m.publish_time_ns - f.frame.hdr.t_meas_ns) * 1e-6 + ms;
			e2e_ms_sum += e2e;
			e2e_ms_max = std::max(e2e_ms_max, e2e);
			frames++;
			break;
		}
		}
	}
	ret = out.close();
	const double wall_s = (double)(bb_time_monotonic_ns() - wall0) * 1e-9;
	const pipeline::PipelineStats &st = p.stats();

	std::ofstream sum(o.dir + "/summary.txt");
	sum << "bridgebox replay --out: " << path << "\n"
	    << "video: overlay.mp4, " << out.frames() << " frames, " << out.codec() << ", " << w << "x" << h << " @ "
	    << fps << " fps\n"
	    << "stills:";
	for (const std::string &s : out.stills())
		sum << " " << s;
	sum << "\n"
	    << "status at the end: " << p.statusLine() << "\n"
	    << "frames: " << st.frames_in << " in, " << st.frames_rendered << " rendered, " << st.frames_undecodable
	    << " undecodable, " << st.frames_faded << " with faded symbols, " << st.frames_without_pose
	    << " without a pose\n";
	char b[256];
	std::snprintf(b, sizeof b, "pose age at the frame (frame time - filter time): mean %.0f ms, max %.0f ms; "
				   "extrapolated past the newest IMU sample: max %.1f ms\n",
		      st.pose_age_n ? st.pose_age_ms_sum / st.pose_age_n : 0.0,
		      st.pose_age_ms_max, st.extrapolated_ms_max);
	sum << b;
	std::snprintf(b, sizeof b, "processing per frame (decode, pose, compose, render, read back, encode): mean %.1f ms, "
				   "max %.1f ms; %.1f s of wall time\n",
		      frames ? frame_ms_sum / frames : 0.0, frame_ms_max, wall_s);
	sum << b;
	std::snprintf(b, sizeof b, "capture to present (exposure midpoint -> picture ready, the recorded arrival plus "
				   "this machine's processing): mean %.1f ms, max %.1f ms\n",
		      frames ? e2e_ms_sum / frames : 0.0, e2e_ms_max);
	sum << b << "banners (frames):\n";
	for (const auto &[text, n] : st.banners)
		sum << "  " << n << "  " << text << "\n";
	if (!sum)
		return -EIO;
	if (r < 0)
		log << "replay: " << path << ": read error: " << bb_strerror(r) << "\n";
	return ret < 0 ? ret : 0;
}

} // namespace bb::app
