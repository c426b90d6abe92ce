// SPDX-License-Identifier: MIT
// The chart in use, as the state panel prints it (overlay_chart.h).
#include <bb/overlay/overlay_chart.h>

namespace bb::overlay {

std::string chartPanelText(const OverlayChart &c)
{
	if (!c.loaded)
		return "no chart";
	if (c.located && !c.covered)
		return "own ship outside chart coverage";
	std::string s = "chart " + c.cell;
	if (!c.edition.empty())
		s += " ed " + c.edition;
	if (!c.update.empty())
		s += " upd " + c.update;
	if (!c.issue_date.empty())
		s += " " + c.issue_date;
	if (c.located)
		s += " \xc2\xb7 " + (c.zoc.empty() ? std::string("ZOC not charted") : "ZOC " + c.zoc);
	return s;
}

} // namespace bb::overlay
