// SPDX-License-Identifier: MIT
// The AIS safety text banner (docs/OVERLAY.md, "AIS safety text"): the
// texts in force (types 12 and 14), most recently heard first, top centre
// below the integrity banner, on the alert colour. Screen-relative: it
// needs no pose and is drawn without one.
#include "compose_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bb::overlay::detail {

std::string safetyBannerText(const std::vector<OverlaySafetyText> &msgs, int max_lines, int max_chars)
{
	std::string s;
	const size_t shown = std::min(msgs.size(), (size_t)std::max(max_lines, 1));
	for (size_t i = 0; i < shown; i++) {
		const OverlaySafetyText &m = msgs[i];
		char b[64];
		std::snprintf(b, sizeof b, "AIS SAFETY %09u", (unsigned)m.mmsi);
		std::string line = b;
		if (!m.name.empty())
			line += " " + m.name;
		if (m.addressed) {
			// A bridge sees every text on the link; one for another ship
			// is shown too, with its addressee.
			if (m.to_own)
				std::snprintf(b, sizeof b, " to own ship");
			else
				std::snprintf(b, sizeof b, " to %09u", (unsigned)m.dest_mmsi);
			line += b;
		}
		std::string text = m.text;
		if (max_chars > 3 && text.size() > (size_t)max_chars)
			text = text.substr(0, (size_t)max_chars - 3) + "...";
		line += ": " + text;
		const double age_s = std::max(m.age_s, 0.0);
		if (age_s < 120)
			std::snprintf(b, sizeof b, "  (%.0f s ago)", std::floor(age_s));
		else
			std::snprintf(b, sizeof b, "  (%.0f min ago)", std::floor(age_s / 60));
		line += b;
		s += (i ? "\n" : "") + line;
	}
	if (msgs.size() > shown)
		s += "\n+" + std::to_string(msgs.size() - shown) + " more";
	return s;
}

void drawSafetyBanner(const Frame &f, const FrameInput &in, float top_px, DrawList *out, Box *reserved)
{
	const OverlaySettings &s = *f.s;
	const std::string text = safetyBannerText(in.safety, s.safety_lines, s.safety_chars);
	Text t;
	t.utf8 = text;
	t.size_px = s.font_px * 1.1f;
	t.bold = true;
	t.colour = f.pal.banner;
	t.background = withAlpha(f.pal.alert, 0.8f);
	t.padding_px = 8;
	t.anchor = Anchor::kTopCentre;
	t.pos = {f.cam->width() / 2.0f, top_px + 8};
	out->texts.push_back(t);
	const Vec2 sz = (*f.measure)(text, t.size_px, true);
	*reserved = {f.cam->width() / 2.0f - sz.x / 2 - 10, top_px, f.cam->width() / 2.0f + sz.x / 2 + 10,
		     top_px + 8 + sz.y + 10};
}

} // namespace bb::overlay::detail
