// SPDX-License-Identifier: MIT
// Light characters as printed on charts (IALA abbreviations): "Fl(2) R 6s",
// "Q(6)+LFl W 15s", "Iso G 4s", "F Y". Parsed into a colour and a repeating
// list of on/off durations: the simulator renders its lights with them, the
// configuration checks `charted_aids[].light` with them, and the overlay
// shows a charted light's flash phase with them (docs/OVERLAY.md).
#pragma once

#include <string>
#include <vector>

namespace bb::core {

enum class LightColour { kWhite, kRed, kGreen, kYellow, kBlue };

struct LightSignal {
	LightColour colour = LightColour::kWhite;
	double period_s = 0;          // 0 for a fixed light
	std::vector<double> on_off_s; // on, off, on, off, ... summing to period_s
};

// Returns 0, or -EINVAL with *why saying what is wrong. Supported: F, Fl,
// Fl(n), LFl, Q, Q(n), VQ, VQ(n), Q(n)+LFl, VQ(n)+LFl, Iso, Oc, Oc(n); colours
// W, R, G, Y, Bu; a period "<seconds>s" (required unless F, Q or VQ).
int parseLightCharacter(const std::string &text, LightSignal *out, std::string *why);

// Whether the light shows at time t (seconds, with the phase already added).
bool lightIsOn(const LightSignal &c, double t_s);

} // namespace bb::core
