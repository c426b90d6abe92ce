// SPDX-License-Identifier: MIT
// The pure parts of drawing a charted light (docs/OVERLAY.md, "Lights"):
// which sector own ship is in, and whether the flare is in a flash at the
// frame's time. The composer draws with them (light_symbols.cpp).
#pragma once

#include <bb/overlay/overlay_input.h>

#include <cstdint>
#include <string>

namespace bb::overlay {

/**
 * bearingInLightSector() - whether a light seen on @bearing_deg (true, from
 * own ship towards the light) is in the sector that runs clockwise from
 * @sectr1_deg to @sectr2_deg (S-57 SECTR1/SECTR2: bearings from seaward).
 * The limits belong to the sector. Return: true inside.
 */
bool bearingInLightSector(double sectr1_deg, double sectr2_deg, double bearing_deg);

/**
 * lightSectorAt() - the sector of @light in which a light seen on
 * @bearing_deg shows. Return: its index in light.sectors; -1 when the light
 * has no sectors, or when the bearing is in none (obscured there), or the
 * bearing is not finite.
 */
int lightSectorAt(const OverlayLight &light, double bearing_deg);

/**
 * lightPhaseTime_s() - the time the flash phase is taken at: seconds since
 * 1970-01-01T00:00:00 UTC (so each light's period starts at a whole
 * multiple of it after that instant) when @t_utc_ns is known, else the
 * frame's CLOCK_MONOTONIC time @t_ns in seconds. Either way the flare
 * shows the light's rhythm, not the real light's timing: the chart does not
 * say when a light's period starts. Return: seconds.
 */
double lightPhaseTime_s(int64_t t_utc_ns, uint64_t t_ns);

/**
 * lightFlashing() - whether a light of @character is in a flash (light) at
 * @t_s (lightPhaseTime_s()). A fixed light, and a character the parser does
 * not know (bb/core/light_character.h: "Mo(U) Y 15s", "Al.Fl WR 10s"), is
 * always in light: its flare is drawn steady. Return: true when on.
 */
bool lightFlashing(const std::string &character, double t_s);

/**
 * lightLabelLine() - the label's line for a lit target: the character, and
 * for a sectored light the sector own ship is in ("Fl W 5s \u00b7 in W
 * sector"; the sector's own character when it has one) or "obscured" when
 * she is in none. Return: "" for an unlit target.
 */
std::string lightLabelLine(const OverlayTarget &t);

} // namespace bb::overlay
