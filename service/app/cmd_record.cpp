// SPDX-License-Identifier: MIT
// bridgebox record: the configured sensors' raw data to an MCAP file.
#include "cli.h"
#include "load_config.h"

#include <bb/live/recorder.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <getopt.h>
#include <iostream>

namespace bb::app {

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int)
{
	g_stop.store(true);
}

const char kUsage[] =
	"usage: bridgebox record [--config FILE] --out FILE.mcap [--duration SECONDS]\n\n"
	"Record every configured serial input, raw and timestamped, until SIGINT or\n"
	"SIGTERM, the duration, or the end of every file source. The file is synced\n"
	"once a second, so a power cut loses at most the last second.\n\n"
	"  --config FILE     configuration (default: the embedded config/default.yaml)\n"
	"  --out FILE.mcap   output recording\n"
	"  --duration S      stop after S seconds\n";

} // namespace

int cmdRecord(int argc, char **argv)
{
	static const option opts[] = {
		{"config", required_argument, nullptr, 'c'},
		{"out", required_argument, nullptr, 'o'},
		{"duration", required_argument, nullptr, 'd'},
		{"help", no_argument, nullptr, 'h'},
		{nullptr, 0, nullptr, 0},
	};
	live::RecordOptions ro;
	ro.version = versionString();
	int c;
	optind = 1;
	while ((c = getopt_long(argc, argv, "c:o:d:h", opts, nullptr)) != -1) {
		switch (c) {
		case 'c':
			ro.config_path = optarg;
			break;
		case 'o':
			ro.out_path = optarg;
			break;
		case 'd':
			if (!parseSeconds(optarg, &ro.duration_s)) {
				std::fprintf(stderr, "bridgebox record: --duration: '%s' is not a number of seconds\n",
					     optarg);
				return kExitBadInput;
			}
			break;
		default:
			return usage(kUsage, c == 'h');
		}
	}
	if (ro.out_path.empty() || optind != argc)
		return usage(kUsage, false);
	Config cfg;
	if (!loadConfigOrReport(ro.config_path, &cfg, std::cerr))
		return kExitBadInput;

	struct sigaction sa {};
	sa.sa_handler = onSignal;
	sigaction(SIGINT, &sa, nullptr);
	sigaction(SIGTERM, &sa, nullptr);

	live::RecordResult result;
	const int ret = live::runRecorder(cfg, ro, &g_stop, &result, std::cerr);
	for (const live::PortStats &p : result.ports)
		std::printf("%s: %llu bytes in %llu reads%s, %llu reopens, %llu failed opens; %llu sentences framed, "
			    "%llu decoded, %llu rejected, %llu GNSS fixes\n",
			    p.name.c_str(), (unsigned long long)p.bytes, (unsigned long long)p.reads,
			    p.is_file ? " (file source)" : "", (unsigned long long)p.reopens,
			    (unsigned long long)p.open_failures, (unsigned long long)p.sentences,
			    (unsigned long long)p.decoded, (unsigned long long)p.rejected, (unsigned long long)p.fixes);
	if (result.imu.configured)
		std::printf("imu: %llu samples in %llu FIFO reads (%llu bytes), %llu lost, %llu bus errors; %s\n",
			    (unsigned long long)result.imu.samples, (unsigned long long)result.imu.bursts,
			    (unsigned long long)result.imu.bytes, (unsigned long long)result.imu.samples_lost,
			    (unsigned long long)result.imu.bus_errors, result.imu.state.c_str());
	if (result.camera.configured)
		std::printf("camera: %llu frames (%llu bytes recorded), %llu dropped, lost %llu times; %s\n",
			    (unsigned long long)result.camera.frames, (unsigned long long)result.camera.bytes,
			    (unsigned long long)result.camera.drops, (unsigned long long)result.camera.lost,
			    result.camera.state.c_str());
	std::printf("wrote %llu messages to %s\n", (unsigned long long)result.messages,
		    ro.out_path.c_str());
	return ret < 0 ? kExitFailure : kExitOk;
}

} // namespace bb::app
