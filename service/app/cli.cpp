// SPDX-License-Identifier: MIT
#include "cli.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace bb::app {

const Command *commands()
{
	static const Command list[] = {
		{"version", "print the version and build", cmdVersion},
		{"check-config", "validate a configuration file", cmdCheckConfig},
		{"config-schema", "print the reference of every configuration key", cmdConfigSchema},
		{"run", "run the box: inputs, fusion, overlay on the display", cmdRun},
		{"probe", "list the IMU, GPIO chips and cameras this box can see", cmdProbe},
		{"record", "record the configured sensors' raw data to MCAP", cmdRecord},
		{"replay", "run a recording through the drivers' parsing code", cmdReplay},
		{"info", "list a recording's channels, counts and time span", cmdInfo},
		{"nmea-decode", "decode NMEA 0183 sentences to JSON Lines", cmdNmeaDecode},
		{"ais-decode", "decode AIVDM/AIVDO messages to JSON Lines", cmdAisDecode},
		{"route-info", "print a route file's (RTZ, GPX) waypoints, legs and wheel-over points", cmdRouteInfo},
		{"chart-info", "print what the loader reads from S-57 ENC cells", cmdChartInfo},
		{"calibrate", "calibrate the camera: intrinsics from chessboard views, mounting from ship points", cmdCalibrate},
		{"frames", "write a recording's camera frames as JPEG files", cmdFrames},
		{"sim", "simulate a voyage into a recording with ground truth", cmdSim},
		{"check-scenario", "validate a simulator scenario", cmdCheckScenario},
		{"scenario-schema", "print the reference of every scenario key", cmdScenarioSchema},
		{"contact-sheet", "render a scenario's camera under each visual condition", cmdContactSheet},
		{"envelope", "measure the filter over the operating envelope of simulated voyages", cmdEnvelope},
		{"vision-eval", "measure the vision modules on the simulator's camera frames", cmdVisionEval},
		{nullptr, nullptr, nullptr},
	};
	return list;
}

} // namespace bb::app
