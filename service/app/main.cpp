// SPDX-License-Identifier: MIT
// bridgebox: the AR lookout of the bridge box. `bridgebox COMMAND --help`.
#include "cli.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

static void usage(FILE *f)
{
	std::fprintf(f, "usage: bridgebox COMMAND [ARGS]\n\ncommands:\n");
	for (const bb::app::Command *c = bb::app::commands(); c->name; c++)
		std::fprintf(f, "  %-14s %s\n", c->name, c->summary);
	std::fprintf(f, "\n`bridgebox COMMAND --help` describes a command.\n");
}

int main(int argc, char **argv)
{
	// libcamera logs INFO lines on stderr by default; only its errors
	// belong in ours. An installer's own LIBCAMERA_LOG_LEVELS wins.
	setenv("LIBCAMERA_LOG_LEVELS", "*:ERROR", 0);
	if (argc < 2) {
		usage(stderr);
		return bb::app::kExitBadInput;
	}
	if (!std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help") ||
	    !std::strcmp(argv[1], "help")) {
		usage(stdout);
		return bb::app::kExitOk;
	}
	if (!std::strcmp(argv[1], "--version"))
		return bb::app::cmdVersion(1, argv + 1);
	for (const bb::app::Command *c = bb::app::commands(); c->name; c++)
		if (!std::strcmp(argv[1], c->name))
			return c->run(argc - 1, argv + 1);
	std::fprintf(stderr, "bridgebox: unknown command '%s'\n\n", argv[1]);
	usage(stderr);
	return bb::app::kExitBadInput;
}
