// SPDX-License-Identifier: MIT
// What an AIS aid to navigation (type 21) adds to its symbol and label
// (docs/OVERLAY.md, "AIS aids to navigation"): a virtual aid is a diamond,
// as IMO SN.1/Circ.243/Rev.2 and IALA G1081 draw an AIS AtoN, never the box
// that says a mark is there to be seen; an aid off position, not on the
// chart, or reported away from its charted place says so in its label.
#include "compose_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bb::overlay::detail {

void virtualAidSymbol(const Box &b, float width, Rgba c, DrawList *out)
{
	// The diamond's corners on the middles of the box's sides, and a dot
	// at its centre where the position is: there is nothing to see there.
	const float cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
	Polyline l;
	l.width_px = width;
	l.colour = c;
	l.closed = true;
	l.points = {{cx, b.y0}, {b.x1, cy}, {cx, b.y1}, {b.x0, cy}};
	out->lines.push_back(l);
	const float r = std::max(1.5f, 0.08f * (b.x1 - b.x0));
	Polygon dot;
	dot.colour = c;
	dot.points = {{cx - r, cy - r}, {cx + r, cy - r}, {cx + r, cy + r}, {cx - r, cy + r}};
	out->fills.push_back(dot);
}

bool isAisAid(const OverlayTarget &t)
{
	return !t.is_ship && !t.is_aircraft && !t.is_radar && (t.sources & kFromAis);
}

std::string aidFlagLines(const OverlayTarget &t)
{
	std::string s;
	if (t.off_position)
		s += "\nOFF POSITION";
	if (!isAisAid(t))
		return s;
	const bool charted = t.sources & kFromChart;
	if (t.virtual_aid)
		s += charted ? "\nvirtual AIS AtoN (V-AIS)" : "\nvirtual AIS AtoN (V-AIS), not charted";
	else if (!charted)
		s += "\nAIS AtoN, not charted";
	if (charted && std::isfinite(t.ais_offset_m)) {
		char b[64];
		std::snprintf(b, sizeof b, "\nAIS pos. differs %.0f m", t.ais_offset_m);
		s += b;
	}
	return s;
}

void colourLabelLine(const Frame &f, const std::string &line, Rgba colour, DrawList *out)
{
	if (out->texts.empty())
		return;
	Text &label = out->texts.back();
	const std::string key = "\n" + line;
	const size_t at = label.utf8.find(key);
	if (at == std::string::npos)
		return;
	// The line's top: k lines below the first, k the lines before it (every
	// line is as high as the renderer's line height, so the difference of
	// the heights of k + 1 lines and of one line is k of them).
	const std::string before = label.utf8.substr(0, at);
	const float one = (*f.measure)("X", label.size_px, label.bold).y;
	const float k_lines = (*f.measure)(before + "\nX", label.size_px, label.bold).y;
	Text over;
	over.utf8 = line;
	over.pos = {label.pos.x, label.pos.y + (k_lines - one)};
	over.anchor = label.anchor;
	over.size_px = label.size_px;
	over.bold = true;
	over.colour = colour;
	over.padding_px = 0;
	// In the label the line becomes spaces at least as wide, so that its
	// background still covers it and nothing shows beneath the colour.
	const float w = (*f.measure)(line, label.size_px, true).x;
	std::string blank;
	while ((*f.measure)(blank, label.size_px, label.bold).x < w && blank.size() < 4 * line.size())
		blank += ' ';
	label.utf8.replace(at + 1, line.size(), blank);
	out->texts.push_back(over);
}

} // namespace bb::overlay::detail
