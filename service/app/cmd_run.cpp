// SPDX-License-Identifier: MIT
// bridgebox run --config FILE: the box. Input threads (bb/live/input_threads.h) feed the
// pipeline (service/pipeline) in arrival order; each camera frame is drawn
// with its overlay on the configured display (KMS on HDMI, or offscreen).
// SIGINT/SIGTERM stop cleanly; SIGHUP reloads the configuration, and a bad
// new one is rejected with check-config's messages while the old one stays
// in force. A status line goes to stderr every 5 s (the journal on the box).
#include "cli.h"
#include "load_config.h"

#include <bb/capture/frame_codec.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/live/input_threads.h>
#include <bb/live/run_recording.h>
#include <bb/output/gl_frame_renderer.h>
#include <bb/output/video_still_sink.h>
#include <bb/pipeline/pipeline.h>
#include <bb/time.h>
#include <bb/vision/vision_stage.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <getopt.h>
#include <iostream>
#include <sys/stat.h>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox run [--config FILE] [--duration S] [--display auto|kms|offscreen|none]\n"
	"                     [--out DIR]\n\n"
	"Run the box: read the configured inputs, fuse, draw the overlay on each camera\n"
	"frame and show it (KMS on HDMI, or offscreen). Without a camera the overlay is\n"
	"drawn on a blank background at the configured frame rate.\n\n"
	"  --config FILE   bridgebox.yaml (default: the built-in default.yaml)\n"
	"  --duration S    stop after S seconds (tests); default: until SIGINT/SIGTERM\n"
	"  --display D     instead of outputs.display.backend\n"
	"  --out DIR       also write DIR/run.mp4 and a still every 10 s\n"
	"  --pose-log FILE every frame's pose, all digits (compare with `replay --pose-log`)\n"
	"SIGHUP reloads the configuration file (a bad file is rejected, the old one stays);\n"
	"SIGUSR1 switches the palette day -> dusk -> night -> day.\n";

std::atomic<int> g_signal{0};

void onSignal(int sig)
{
	g_signal = sig;
}

struct RunOptions {
	std::string config_path;
	double duration_s = 0;
	std::string display; // "" = from the config
	std::string out_dir;
	std::string pose_log;
};

// One run with one configuration. Returns 0 when stopped, 1 when a valid new
// configuration was loaded into *cfg (run again), -errno on a fatal error.
int runOnce(Config *cfg, route::Route *rt, chart::ChartSet *charts, const RunOptions &o, uint64_t t_end_ns)
{
	render::DisplayKind kind = render::DisplayKind::kAuto;
	const std::string want = !o.display.empty() ? o.display : enumName(cfg->outputs.display.backend);
	if (render::parseDisplayKind(want, &kind) < 0) {
		std::fprintf(stderr, "run: --display: '%s' is not auto, kms, offscreen or none\n", want.c_str());
		return -EINVAL;
	}
	const int w = cfg->installation.camera.image_size_px[0], h = cfg->installation.camera.image_size_px[1];
	std::unique_ptr<output::GlFrameRenderer> renderer;
	if (kind != render::DisplayKind::kNone) {
		renderer = std::make_unique<output::GlFrameRenderer>();
		std::string why;
		const int ret = renderer->init(w, h, &why, kind, cfg->outputs.display.connector);
		std::fprintf(stderr, "run: display %s%s%s\n", ret < 0 ? "unavailable" : renderer->describe().c_str(),
			     why.empty() ? "" : ": ", why.c_str());
		if (ret < 0)
			renderer.reset(); // fusion and outputs go on without a picture
	}
	pipeline::Pipeline p(*cfg, std::move(renderer));
	// Vision in the frame path, on every vision.every_n_frames-th frame:
	// the same frames a replay of this run's recording takes (docs/VISION.md).
	if (cfg->vision.enabled)
		p.setVision(vision::makeVisionStage(*cfg));
	if (!rt->waypoints.empty())
		p.setRoute(*rt);
	if (!charts->cells.empty())
		p.setCharts(*charts);
	std::unique_ptr<output::VideoStillSink> video;
	if (!o.out_dir.empty()) {
		mkdir(o.out_dir.c_str(), 0755);
		output::VideoStillOptions vo;
		vo.dir = o.out_dir;
		vo.name = "run";
		vo.fps = cfg->sensors.camera.fps_hz;
		vo.still_every_s = 10;
		video = std::make_unique<output::VideoStillSink>(vo);
		p.addSink(video.get());
	}
	std::ofstream pose_log;
	if (!o.pose_log.empty()) {
		pose_log.open(o.pose_log);
		p.setPoseLog(&pose_log);
	}
	live::RunRecording recording;
	recording.open(*cfg, o.config_path, versionString(), std::cerr);
	live::SourceOptions so;
	so.config_path = o.config_path;
	so.lifecycle.log_prefix = "run: ";
	live::InputThreads inputs(*cfg, so, std::cerr);
	inputs.start();
	int palette = (int)cfg->overlays.palette;

	const double fps = cfg->sensors.camera.fps_hz;
	const uint64_t frame_ns = (uint64_t)(1e9 / fps);
	uint64_t next_blank = bb_time_monotonic_ns(), next_status = next_blank + 5 * BB_NS_PER_S;
	uint64_t frames = 0;
	double latency_ms_max = 0, latency_ms_sum = 0;
	int result = 0;
	live::CameraFrameCopy frame;
	// Signals are handled from here on; scripts wait for this line.
	std::fprintf(stderr, "run: running\n");
	while (true) {
		const int sig = g_signal.exchange(0);
		if (sig == SIGINT || sig == SIGTERM)
			break;
		if (sig == SIGUSR1) { // the bridge's light changed: day -> dusk -> night -> day
			palette = (palette + 1) % 3;
			p.setPalette(palette);
			std::fprintf(stderr, "run: palette %s\n", palette == 0 ? "day" : palette == 1 ? "dusk" : "night");
		}
		if (sig == SIGHUP) {
			Config fresh;
			route::Route fresh_route;
			chart::ChartSet fresh_charts;
			std::fprintf(stderr, "run: SIGHUP: reloading %s\n", o.config_path.c_str());
			if (!o.config_path.empty() &&
			    loadConfigOrReport(o.config_path, &fresh, std::cerr, &fresh_route, &fresh_charts)) {
				*cfg = fresh;
				*rt = fresh_route;
				*charts = std::move(fresh_charts);
				result = 1;
				break;
			}
			std::fprintf(stderr, "run: the new configuration is rejected; the old one stays in force\n");
		}
		const uint64_t now = bb_time_monotonic_ns();
		if (t_end_ns && now >= t_end_ns)
			break;
		// Recorded before it is fed: what the pipeline saw is what a
		// replay of the recording will feed it, in the same order.
		for (live::InputItem &it : inputs.take(10)) {
			recording.item(it);
			p.input(it.raw());
		}
		int ret = 0;
		if (inputs.takeFrame(&frame)) {
			if (!recording.frame(frame))
				recording.blankFrame(frame.frame.frame.hdr.t_meas_ns);
			ret = p.frame(frame.frame);
			const double ms = (double)(bb_time_monotonic_ns() - frame.frame.frame.hdr.t_meas_ns) * 1e-6;
			latency_ms_max = std::max(latency_ms_max, ms);
			latency_ms_sum += ms;
			frames++;
		} else if (!inputs.hasCamera() && bb_time_monotonic_ns() >= next_blank) {
			// No camera: the overlay alone, on the frame clock.
			ingest::RawInput blank;
			blank.kind = ingest::InputKind::kBlankFrame;
			blank.t_ns = bb_time_monotonic_ns();
			const uint64_t t = blank.t_ns;
			recording.blankFrame(t);
			ret = p.input(blank);
			const double ms = (double)(bb_time_monotonic_ns() - t) * 1e-6;
			latency_ms_max = std::max(latency_ms_max, ms);
			latency_ms_sum += ms;
			frames++;
			next_blank += frame_ns;
			if (next_blank < t)
				next_blank = t + frame_ns; // behind: skip, do not catch up
		}
		if (ret < 0)
			std::fprintf(stderr, "run: frame: %s\n", bb_strerror(ret));
		recording.tick(bb_time_monotonic_ns());
		if (bb_time_monotonic_ns() >= next_status) {
			const live::InputCounters c = inputs.counters();
			std::fprintf(stderr, "run: %s | capture to present: mean %.0f ms, max %.0f ms | camera %llu frames, "
					     "%llu dropped | input waits %llu\n",
				     p.statusLine().c_str(), frames ? latency_ms_sum / frames : 0.0, latency_ms_max,
				     (unsigned long long)c.frames, (unsigned long long)c.frames_dropped,
				     (unsigned long long)c.producer_waits);
			next_status += 5 * BB_NS_PER_S;
		}
	}
	inputs.stop();
	for (live::InputItem &it : inputs.take(0)) // what the threads queued as they stopped
		recording.item(it);
	if (video)
		video->close();
	if (recording.active()) {
		const uint64_t n = recording.messages();
		const int rc = recording.close();
		std::fprintf(stderr, "run: recording %s: %llu messages%s\n", recording.path().c_str(), (unsigned long long)n,
			     rc < 0 ? " (close failed)" : "");
	}
	const live::InputCounters c = inputs.counters();
	std::printf("run: %s\n", p.statusLine().c_str());
	std::printf("run: %llu pictures, capture to present mean %.1f ms, max %.1f ms; camera frames %llu, dropped %llu\n",
		    (unsigned long long)frames, frames ? latency_ms_sum / frames : 0.0, latency_ms_max,
		    (unsigned long long)c.frames, (unsigned long long)c.frames_dropped);
	return result;
}

} // namespace

int cmdRun(int argc, char **argv)
{
	static const option opts[] = {
		{"config", required_argument, nullptr, 'c'},
		{"duration", required_argument, nullptr, 'd'},
		{"display", required_argument, nullptr, 'D'},
		{"out", required_argument, nullptr, 'o'},
		{"pose-log", required_argument, nullptr, 'L'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	RunOptions o;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "h", opts, nullptr)) != -1) {
		switch (c) {
		case 'c':
			o.config_path = optarg;
			break;
		case 'd':
			if (!parseSeconds(optarg, &o.duration_s) || o.duration_s <= 0) {
				std::fprintf(stderr, "bridgebox run: --duration: '%s' is not a number of seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'D':
			o.display = optarg;
			break;
		case 'o':
			o.out_dir = optarg;
			break;
		case 'L':
			o.pose_log = optarg;
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (optind != argc)
		return usage(kUsage, false);
	Config cfg;
	route::Route rt;
	chart::ChartSet charts;
	if (!loadConfigOrReport(o.config_path, &cfg, std::cerr, &rt, &charts))
		return kExitBadInput;
	struct sigaction sa {};
	sa.sa_handler = onSignal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, nullptr);
	sigaction(SIGTERM, &sa, nullptr);
	sigaction(SIGHUP, &sa, nullptr);
	sigaction(SIGUSR1, &sa, nullptr);
	const uint64_t t_end = o.duration_s > 0 ? bb_time_monotonic_ns() + (uint64_t)(o.duration_s * 1e9) : 0;
	int ret;
	while ((ret = runOnce(&cfg, &rt, &charts, o, t_end)) == 1)
		std::fprintf(stderr, "run: configuration reloaded\n");
	return ret < 0 ? kExitFailure : kExitOk;
}

} // namespace bb::app
