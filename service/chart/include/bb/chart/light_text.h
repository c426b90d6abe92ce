// SPDX-License-Identifier: MIT
// An S-57 LIGHTS record as the abbreviation a chart prints beside the light
// (IHO INT 1 section P, the S-52 presentation library's LITDSN01 text):
// "Fl(2) R 6s", "Q(6)+LFl W 15s", "Iso G 4s", "F Y" (docs/CHART.md,
// "Light characters"). The words are separated by spaces, the form
// bb::core::parseLightCharacter() (bb/core/light_character.h) reads, so a
// charted light can be flashed.
#pragma once

#include <bb/chart/chart_types.h>

#include <string>

namespace bb::chart {

/**
 * lightCharacterText() - the chart abbreviation of a light: rhythm (LITCHR:
 * 1 F, 2 Fl, 3 LFl, 4 Q, 5 VQ, 6 UQ, 7 Iso, 8 Oc, 9 IQ, 10 IVQ, 11 IUQ,
 * 12 Mo, 13 FFl, 14 Fl+LFl, 15 OcFl, 16 FLFl, 17 Al.Oc, 18 Al.LFl,
 * 19 Al.Fl, 20 Al.Gr, 25 Q+LFl, 26 VQ+LFl, 27 UQ+LFl, 28 Al, 29 Al.FFl) with
 * its group (SIGGRP "(2)" -> "Fl(2)", "(6)(1)" with LITCHR 25 ->
 * "Q(6)+LFl"; "()" and "(1)" print nothing), then the colours (COLOUR
 * 1 W, 3 R, 4 G, 5 Bu, 6 Y, 9 Am, 10 Vi, 11 Or; "1,3" -> "WR"), then the
 * period (SIGPER in seconds, shortest form: "6s", "2.5s"; not for F).
 * @light: the LIGHTS attributes (Aid::light)
 *
 * Return: the text, or "" when the light's character is not charted
 * (LITCHR 0), is not an S-57 value, or its SIGGRP is malformed: a wrong
 * character would mislead more than none. A colour or period that is not
 * charted, or absurd (a period not in (0, 600] s), is left out.
 */
std::string lightCharacterText(const LightCharacter &light);

/**
 * lightColourText() - the colour letters of an S-57 COLOUR list as a light
 * colour: "3" -> "R", "1,3" -> "WR"; values that are no light colour
 * (2 black, 7 grey, 8 brown, 12 magenta, 13 pink) or not numbers are left
 * out. Return: the letters, "" when none.
 */
std::string lightColourText(const std::string &colour);

} // namespace bb::chart
