// SPDX-License-Identifier: MIT
// bridgebox replay FILE.mcap: a recording through the box's own path, the
// one RecordingRouter and the Pipeline (the input layer, the filter, the
// targets; with --out the overlay and its renderer), as fast as possible or
// at recorded speed. The summary on stdout depends only on the recording (a
// golden for tests); wall-clock figures go to stderr. What the reader lost
// is reported; exit 0 clean, 1 damaged, 2 nothing readable.
#include "cli.h"
#include "replay_report.h"

#include <bb/chart/chart_loader.h>
#include <bb/chart/charted_aids.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/log/recording_scan.h>
#include <bb/output/replay_out.h>
#include <bb/core/frames.h>
#include <bb/ingest/recording_router.h>
#include <bb/log/channels.h>
#include <bb/nav/safety_messages.h>
#include <bb/nav/target_table.h>
#include <bb/pipeline/replay.h>
#include <bb/route/ecdis_route.h>
#include <bb/route/route_io.h>
#include <bb/vision/vision_stage.h>
#include <bb/time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <getopt.h>
#include <iostream>
#include <map>
#include <memory>

namespace bb::app {

namespace {

const char kUsage[] =
	"usage: bridgebox replay [--speed max|recorded] [--rate FACTOR] [--report DIR]\n"
	"                        [--out DIR [--still-every S] [--palette day|dusk|night]]\n"
	"                        [--route FILE.rtz|FILE.gpx] [--vision] FILE.mcap\n\n"
	"Run a recording's raw sensor data through the drivers' parsing code and\n"
	"print what was read, per channel.\n\n"
	"  --speed max       as fast as possible (default)\n"
	"  --speed recorded  at the pace the data was recorded\n"
	"  --rate FACTOR     recorded pace times FACTOR (implies --speed recorded)\n"
	"  --report DIR      also run the fusion filter; for a simulated voyage write its\n"
	"                    errors against the ground truth to DIR (plots, summary.json/.md)\n"
	"  --settle S        leave the first S seconds out of the 'settled' figures (60)\n"
	"  --out DIR         run the whole pipeline (fusion, targets, overlay, render) and write\n"
	"                    what the monitor would have shown: DIR/overlay.mp4, stills, summary.txt\n"
	"  --still-every S   a PNG still every S seconds of the voyage (30)\n"
	"  --palette P       day, dusk or night instead of the recording's\n"
	"  --pose-log FILE   every frame's pose, all digits (compare with `run --pose-log`)\n"
	"  --route FILE      follow and draw this planned route (RTZ or GPX) instead of the\n"
	"                    one the recorded configuration names (read if it is still there)\n"
	"  --vision          run vision on the frames (horizon, marks; vision.enabled) and let it\n"
	"                    aid the filter (fusion.camera.enabled), whatever the recording's\n"
	"                    configuration says (docs/VISION.md)\n\n"
	"Exit status: 0 the recording was clean, 1 it was damaged (cut, CRC errors: what\n"
	"was lost is listed), 2 nothing was readable or the command line was wrong.\n";

// Sleep until the recording's log time `t_ns` is due on the wall clock.
void pace(uint64_t t_ns, uint64_t t0_log_ns, uint64_t t0_wall_ns, double rate)
{
	const uint64_t due = t0_wall_ns + (uint64_t)((double)(t_ns - t0_log_ns) / rate);
	struct timespec ts;
	ts.tv_sec = (time_t)(due / BB_NS_PER_S);
	ts.tv_nsec = (long)(due % BB_NS_PER_S);
	while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
	}
}

// Per configured input: what the one input layer made of its bytes.
void printInputSummary(const mcap::Reader &reader, const ingest::RecordingRouter &router,
		       const ingest::InputLayer &in, mcap::RecordingScan &scan, const Config &cfg)
{
	// The channels that carried each port (normally one).
	std::map<std::pair<int, size_t>, mcap::ChannelTally> by_port;
	std::map<std::pair<int, size_t>, std::string> topic;
	for (const auto &[id, ch] : reader.channels()) {
		ingest::RawInput proto;
		if (!router.routeOf(id, &proto) ||
		    (proto.kind != ingest::InputKind::kSerial && proto.kind != ingest::InputKind::kUdp))
			continue;
		const auto key = std::make_pair((int)proto.kind, (size_t)proto.port);
		const mcap::ChannelTally &t = scan.per_channel[id];
		by_port[key].messages += t.messages;
		by_port[key].bytes += t.bytes;
		topic[key] += (topic[key].empty() ? "" : ", ") + ch.topic;
	}
	auto port = [&](bool serial, size_t i, const ingest::NmeaSampler &d) {
		const auto key = std::make_pair((int)(serial ? ingest::InputKind::kSerial : ingest::InputKind::kUdp), i);
		const mcap::ChannelTally &ct = by_port[key];
		const bb_nmea_counters &c = d.counters();
		std::printf("%s %s (%s): %llu bytes in %llu %s, %llu sentences framed, %llu decoded, %llu fixes, "
			    "%llu headings\n",
			    serial ? "serial" : "udp", serial ? cfg.sensors.serial[i].name.c_str() : cfg.sensors.udp[i].name.c_str(),
			    topic[key].empty() ? "no channel" : topic[key].c_str(), (unsigned long long)ct.bytes,
			    (unsigned long long)ct.messages, serial ? "reads" : "datagrams",
			    (unsigned long long)c.sentences_ok, (unsigned long long)c.decoded,
			    (unsigned long long)d.fixes(), (unsigned long long)d.headings());
		if (d.waterSpeeds() > 0)
			std::printf("  %llu speeds through water\n", (unsigned long long)d.waterSpeeds());
		if (d.ratesOfTurn() > 0)
			std::printf("  %llu rates of turn\n", (unsigned long long)d.ratesOfTurn());
		if (d.attitudes() > 0)
			std::printf("  %llu roll/pitch readings\n", (unsigned long long)d.attitudes());
		std::printf("  rejected: %llu bad checksum, %llu too long, %llu bad characters, %llu truncated, "
			    "%llu bad tag block; %llu unknown talker, %llu proprietary, %llu unknown sentence, "
			    "%llu malformed, %llu out of range; %llu bytes between sentences\n",
			    (unsigned long long)c.bad_checksum, (unsigned long long)c.too_long,
			    (unsigned long long)c.bad_characters, (unsigned long long)c.truncated,
			    (unsigned long long)c.bad_tag_block, (unsigned long long)c.unknown_talker,
			    (unsigned long long)c.proprietary, (unsigned long long)c.unknown_sentence,
			    (unsigned long long)c.malformed, (unsigned long long)c.out_of_range,
			    (unsigned long long)c.bytes_discarded);
		for (const auto &[type, n] : d.sentences())
			std::printf("  %-8s %llu\n", type.c_str(), (unsigned long long)n);
		for (const auto &[type, n] : d.aisTypes())
			std::printf("  AIS %-4d %llu\n", type, (unsigned long long)n);
		if (d.aisRejected())
			std::printf("  AIS rejected %llu\n", (unsigned long long)d.aisRejected());
	};
	for (size_t i = 0; i < in.serialPorts(); i++)
		port(true, i, in.serial(i));
	for (size_t i = 0; i < in.udpPorts(); i++)
		port(false, i, in.udp(i));
	const ingest::ImuInputCounters &imu = in.imu();
	if (imu.configured)
		std::printf("imu: %llu bursts, %llu bytes, %llu samples, %llu bursts rejected\n",
			    (unsigned long long)imu.bursts, (unsigned long long)imu.bytes,
			    (unsigned long long)imu.samples, (unsigned long long)imu.rejected_bursts);
	for (const auto &[id, u] : router.unrouted())
		std::printf("not replayed: %s: %s (%llu messages)\n", u.topic.c_str(), u.why.c_str(),
			    (unsigned long long)u.messages);
}

} // namespace

int cmdReplay(int argc, char **argv)
{
	static const option opts[] = {
		{"speed", required_argument, nullptr, 's'},
		{"rate", required_argument, nullptr, 'r'},
		{"report", required_argument, nullptr, 'R'},
		{"settle", required_argument, nullptr, 'S'},
		{"out", required_argument, nullptr, 'O'},
		{"still-every", required_argument, nullptr, 'E'},
		{"palette", required_argument, nullptr, 'P'},
		{"pose-log", required_argument, nullptr, 'L'},
		{"route", required_argument, nullptr, 'T'},
		{"vision", no_argument, nullptr, 'V'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	double rate = 0.0; // 0: as fast as possible
	std::string report_dir, pose_log_path, route_path;
	output::ReplayOutOptions out_opts;
	double settle_s = 60.0;
	bool vision = false;
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "h", opts, nullptr)) != -1) {
		switch (c) {
		case 's':
			if (!std::strcmp(optarg, "max")) {
				rate = 0.0;
			} else if (!std::strcmp(optarg, "recorded")) {
				rate = 1.0;
			} else {
				std::fprintf(stderr, "bridgebox replay: --speed: '%s' is not max or recorded\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'r':
			if (!parseSeconds(optarg, &rate) || rate <= 0.0) {
				std::fprintf(stderr, "bridgebox replay: --rate: '%s' is not a positive number\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'R':
			report_dir = optarg;
			break;
		case 'L':
			pose_log_path = optarg;
			break;
		case 'T':
			route_path = optarg;
			break;
		case 'V':
			vision = true;
			break;
		case 'O':
			out_opts.dir = optarg;
			break;
		case 'E':
			if (!parseSeconds(optarg, &out_opts.still_every_s) || out_opts.still_every_s <= 0) {
				std::fprintf(stderr, "bridgebox replay: --still-every: '%s' is not a time in seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'P':
			out_opts.palette = !std::strcmp(optarg, "day") ? 0 : !std::strcmp(optarg, "dusk") ? 1
					   : !std::strcmp(optarg, "night")                             ? 2
												       : -2;
			if (out_opts.palette == -2) {
				std::fprintf(stderr, "bridgebox replay: --palette: '%s' is not day, dusk or night\n", optarg);
				return kExitBadInput;
			}
			break;
		case 'S':
			if (!parseSeconds(optarg, &settle_s) || settle_s < 0.0) {
				std::fprintf(stderr, "bridgebox replay: --settle: '%s' is not a time in seconds\n", optarg);
				return kExitBadInput;
			}
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (optind + 1 != argc)
		return usage(kUsage, false);
	if (!report_dir.empty() && !replayReportBuilt()) {
		std::fprintf(stderr, "bridgebox replay: --report is not in this build: the box binary is linked "
				     "without the evaluation (bb_eval); run `bridgebox replay --report` instead\n");
		return kExitBadInput;
	}
	const std::string path = argv[optind];
	mcap::Reader reader;
	int ret = mcap::openRecording(reader, path, "replay");
	if (ret < 0)
		return kExitBadInput;

	// The configuration the recording was made with: which ports, their
	// framing, the installation. Without one (another tool's file) the
	// defaults, with a port for each channel's `input`.
	Config cfg;
	std::string why;
	const int cfg_ret = ingest::recordedConfig(reader.metadata(), &cfg, &why);
	if (cfg_ret < 0 && (!report_dir.empty() || !out_opts.dir.empty() || cfg_ret == -EINVAL)) {
		std::fprintf(stderr, "bridgebox replay: %s: cannot run the box's path: %s\n", path.c_str(), why.c_str());
		return kExitBadInput;
	}
	if (cfg_ret < 0)
		cfg = ingest::configFromChannels(reader.channels());

	// The charts the recorded configuration named, where they were
	// (relative to its path), as `run` loaded them: their aids join the
	// recorded charted_aids, their quality goes to the chart panel. Charts
	// that are gone or do not load are only noted, like the route.
	std::string recorded_path;
	for (const auto &[name, kv] : reader.metadata())
		if (name == rec::kConfigMetadata && kv.count("path"))
			recorded_path = kv.at("path");
	chart::ChartSet charts;
	if (cfg_ret == 0 && !cfg.charts.empty()) {
		std::vector<std::string> paths;
		for (const ChartSource &c : cfg.charts)
			paths.push_back(resolveConfigPath(recorded_path, c.path));
		std::vector<chart::ChartError> errors;
		if (chart::loadCharts(paths, chart::LoadOptions{}, charts, errors) == 0) {
			const IalaRegion region = cfg.charted_aids.empty() ? IalaRegion::kA : cfg.charted_aids.front().region;
			cfg.charted_aids = chart::aidsOf(chart::mergeChartedAids(cfg.charted_aids, charts, region));
		} else {
			std::fprintf(stderr, "bridgebox replay: the recorded charts are not readable here (%s): no chart\n",
				     errors.empty() ? "?" : errors[0].format().c_str());
			charts.cells.clear();
		}
	}

	std::unique_ptr<pipeline::FrameRenderer> renderer;
	if (!out_opts.dir.empty() && output::prepareReplayOut(cfg, out_opts, &renderer, std::cerr) < 0)
		return kExitFailure;
	if (vision) {
		cfg.vision.enabled = true;
		cfg.fusion.camera.enabled = true;
	}
	pipeline::Pipeline p(cfg, std::move(renderer));
	if (cfg.vision.enabled)
		p.setVision(vision::makeVisionStage(cfg));
	if (!charts.cells.empty())
		p.setCharts(charts);
	// The route: --route's, else the one the recorded configuration named,
	// where it was (relative to the recorded config's path). A bad --route
	// is an error; a recorded one that is gone is only noted: the
	// recording replays as it did without it.
	if (route_path.empty() && cfg_ret == 0 && !cfg.route.empty()) {
		route::Route r;
		std::vector<route::RouteError> errors;
		const std::string rp = route::resolveRoutePath(recorded_path, cfg.route);
		if (route::readRouteFile(rp, r, errors) == 0)
			p.setRoute(r);
		else
			std::fprintf(stderr, "bridgebox replay: the recorded route %s is not readable here: no route drawn\n",
				     rp.c_str());
	} else if (!route_path.empty()) {
		route::Route r;
		std::vector<route::RouteError> errors;
		if (route::readRouteFile(route_path, r, errors) != 0) {
			for (const route::RouteError &e : errors)
				std::fprintf(stderr, "bridgebox replay: %s\n", e.format().c_str());
			return kExitBadInput;
		}
		p.setRoute(r);
	}
	if (out_opts.palette >= 0)
		p.setPalette(out_opts.palette);
	std::unique_ptr<output::VideoStillSink> sink;
	if (!out_opts.dir.empty()) {
		output::VideoStillOptions vo;
		vo.dir = out_opts.dir;
		vo.fps = out_opts.fps > 0 ? out_opts.fps : cfg.sensors.camera.fps_hz;
		vo.still_every_s = out_opts.still_every_s;
		sink = std::make_unique<output::VideoStillSink>(vo);
		p.addSink(sink.get());
	}
	std::ofstream pose_log;
	if (!pose_log_path.empty()) {
		pose_log.open(pose_log_path);
		if (!pose_log) {
			std::fprintf(stderr, "bridgebox replay: %s: cannot write\n", pose_log_path.c_str());
			return kExitFailure;
		}
		p.setPoseLog(&pose_log);
	}
	std::unique_ptr<ReplayReport> truth;
	if (!report_dir.empty())
		truth = makeReplayReport(cfg, reader);

	ingest::RecordingRouter router(cfg);
	mcap::RecordingScan scan;
	output::ReplayTiming timing;
	uint64_t t0_log = 0, t_frame0 = 0;
	bool first = true;
	const uint64_t t0_wall = bb_time_monotonic_ns();
	pipeline::ReplayHooks hooks;
	hooks.before = [&](const mcap::Message &m) {
		mcap::tallyMessage(&scan, m);
		if (first) {
			t0_log = m.log_time_ns;
			first = false;
		}
		if (rate > 0.0 && m.log_time_ns > t0_log)
			pace(m.log_time_ns, t0_log, t0_wall, rate);
		if (truth)
			truth->onMessage(m, reader, p);
		t_frame0 = bb_time_monotonic_ns();
	};
	hooks.after = [&](const mcap::Message &m, const ingest::RawInput *in) {
		if (!in || in->kind != ingest::InputKind::kFrame || !sink)
			return;
		const double ms = (double)(bb_time_monotonic_ns() - t_frame0) * 1e-6;
		timing.frame_ms_sum += ms;
		timing.frame_ms_max = std::max(timing.frame_ms_max, ms);
		// Capture to present: exposure midpoint to the buffer's arrival
		// (recorded), plus what this machine took to draw it.
		const double e2e = ((double)m.publish_time_ns - (double)m.log_time_ns) * 1e-6 + ms;
		timing.e2e_ms_sum += e2e;
		timing.e2e_ms_max = std::max(timing.e2e_ms_max, e2e);
		timing.frames++;
	};
	ret = pipeline::replayRecording(reader, p, router, hooks);
	p.flush();
	const uint64_t wall_ns = bb_time_monotonic_ns() - t0_wall;
	timing.wall_s = (double)wall_ns * 1e-9;

	std::printf("replay: %s (%s)\n", path.c_str(), mcap::recordingState(reader));
	std::printf("messages: %llu over %s s of log time\n", (unsigned long long)scan.messages,
		    mcap::formatSeconds(scan.last_log_time_ns - scan.first_log_time_ns).c_str());
	std::printf("configuration: %s\n", cfg_ret == 0 ? "as recorded (bb.config)"
						       : "none recorded: defaults, a port for each channel's input");
	printInputSummary(reader, router, p.inputs(), scan, cfg);
	const fusion::FusionStatus &st = p.fusion().status();
	std::printf("fusion: %llu IMU samples, %llu GNSS fixes (%llu fused, %llu rejected), %llu headings "
		    "(%llu fused, %llu rejected); final %s %s\n",
		    (unsigned long long)p.stats().imu_samples, (unsigned long long)p.stats().gnss_fixes,
		    (unsigned long long)st.gnss.fused, (unsigned long long)st.gnss.rejected,
		    (unsigned long long)p.stats().headings, (unsigned long long)st.heading.fused,
		    (unsigned long long)st.heading.rejected, fusion::modeName(st.mode),
		    fusion::reasonsText(st.reasons).c_str());
	if (st.water.received > 0)
		std::printf("speed log: %llu speeds through water (%llu fused, %llu rejected, %llu invalid); current "
			    "%.2f m/s north, %.2f m/s east\n",
			    (unsigned long long)st.water.received, (unsigned long long)st.water.fused,
			    (unsigned long long)st.water.rejected, (unsigned long long)st.water.invalid,
			    p.fusion().current().x(), p.fusion().current().y());
	if (cfg.vision.enabled) {
		const pipeline::VisionStats &v = p.visionStats();
		const Eigen::Vector3d m = p.fusion().mountSigma_rad();
		std::printf("vision: %llu frames (%llu not taken), horizon in %llu; %llu marks detected, %llu associated "
			    "(%llu ambiguous, %llu near no charted aid); filter: %llu marks fused, %llu rejected, horizon %llu "
			    "fused, %llu rejected; mounting sigma %.3f %.3f %.3f deg\n",
			    (unsigned long long)v.frames, (unsigned long long)v.frames_dropped, (unsigned long long)v.horizons,
			    (unsigned long long)v.detections, (unsigned long long)v.associated,
			    (unsigned long long)v.ambiguous, (unsigned long long)v.unassociated,
			    (unsigned long long)st.camera_marks.fused, (unsigned long long)st.camera_marks.rejected,
			    (unsigned long long)st.horizon.fused, (unsigned long long)st.horizon.rejected,
			    rad2deg(m.x()), rad2deg(m.y()), rad2deg(m.z()));
	}
	if (st.gnss_suspect_events > 0)
		std::printf("GNSS suspect %llu times: fixes the inertial motion could not explain (spoofing or a "
			    "receiver fault), not fused until they agreed again\n",
			    (unsigned long long)st.gnss_suspect_events);
	if (st.attitude.received > 0)
		std::printf("motion sensor: %llu roll/pitch readings (%llu fused, %llu rejected, %llu invalid, %llu "
			    "between fused ones)\n",
			    (unsigned long long)st.attitude.received, (unsigned long long)st.attitude.fused,
			    (unsigned long long)st.attitude.rejected, (unsigned long long)st.attitude.invalid,
			    (unsigned long long)st.attitude_skipped);
	std::printf("targets: %llu AIS reports\n", (unsigned long long)p.stats().ais_reports);
	const route::EcdisRouteCounters &ec = p.ecdisRoute().counters();
	if (ec.waypoints + ec.route_sentences + ec.rejected > 0)
		std::printf("ECDIS: %llu WPL, %llu RTE, %llu routes (%s), %llu rejected, %llu incomplete\n",
			    (unsigned long long)ec.waypoints, (unsigned long long)ec.route_sentences,
			    (unsigned long long)ec.routes,
			    p.routeFromFile() ? "not followed: a route file is loaded" : "followed",
			    (unsigned long long)ec.rejected, (unsigned long long)ec.incomplete);
	const nav::TableCounters &tc = p.targets().counters();
	if (tc.aids_matched + tc.aids_uncharted > 0)
		std::printf("  AIS aids to navigation: %llu merged with a charted aid, %llu not charted\n",
			    (unsigned long long)tc.aids_matched, (unsigned long long)tc.aids_uncharted);
	const nav::SafetyListCounters &sc = p.safetyTexts().counters();
	if (sc.received > 0)
		std::printf("  AIS safety texts: %llu received (%llu repeats, %llu rejected), %zu in force at the end\n",
			    (unsigned long long)sc.received, (unsigned long long)sc.refreshed,
			    (unsigned long long)sc.rejected, p.safetyTexts().active().size());
	mcap::printDamage(stdout, reader);

	int rc = mcap::recordingExitCode(reader, scan.messages, ret);
	if (ret < 0 && ret != -EBADMSG)
		std::fprintf(stderr, "bridgebox replay: %s: %s\n", path.c_str(), bb_strerror(ret));
	if (sink) {
		sink->close();
		if (!sink->error().empty())
			std::fprintf(stderr, "bridgebox replay: %s\n", sink->error().c_str());
		if (output::writeReplayOutSummary(path, out_opts, cfg, p, *sink, timing) < 0) {
			std::fprintf(stderr, "bridgebox replay: %s/summary.txt: cannot write\n", out_opts.dir.c_str());
			rc = std::max(rc, kExitFailure);
		}
		std::printf("out: %s/overlay.mp4 (%lld frames), %s/summary.txt\n", out_opts.dir.c_str(),
			    (long long)sink->frames(), out_opts.dir.c_str());
	}
	if (truth)
		rc = std::max(rc, truth->finish(path, report_dir, settle_s, p));
	const double log_s = (double)(scan.last_log_time_ns - scan.first_log_time_ns) / 1e9;
	std::fprintf(stderr, "replayed %.3f s of log time in %.3f s of wall time (%.0fx)\n", log_s,
		     timing.wall_s, timing.wall_s > 0 ? log_s / timing.wall_s : 0.0);
	return rc;
}

} // namespace bb::app
