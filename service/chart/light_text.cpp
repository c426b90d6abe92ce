// SPDX-License-Identifier: MIT
// Light characters as chart text (light_text.h). The abbreviations are
// those of IHO INT 1 (section P, "Lights") as S-52's LITDSN01 writes them;
// the spaces between rhythm, colour and period are the form the light
// parser (bb/core/light_rhythm.h) reads.
#include <bb/chart/light_text.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace bb::chart {

namespace {

// LITCHR -> abbreviation; "" for values S-57 does not define.
const char *rhythmAbbreviation(int litchr)
{
	switch (litchr) {
	case 1: return "F";
	case 2: return "Fl";
	case 3: return "LFl";
	case 4: return "Q";
	case 5: return "VQ";
	case 6: return "UQ";
	case 7: return "Iso";
	case 8: return "Oc";
	case 9: return "IQ";
	case 10: return "IVQ";
	case 11: return "IUQ";
	case 12: return "Mo";
	case 13: return "FFl";
	case 14: return "Fl+LFl";
	case 15: return "OcFl";
	case 16: return "FLFl";
	case 17: return "Al.Oc";
	case 18: return "Al.LFl";
	case 19: return "Al.Fl";
	case 20: return "Al.Gr";
	case 25: return "Q+LFl";
	case 26: return "VQ+LFl";
	case 27: return "UQ+LFl";
	case 28: return "Al";
	case 29: return "Al.FFl";
	default: return "";
	}
}

// SIGGRP "(2)(1)" -> {"2", "1"}; "()" -> {""}. False when it is not a
// sequence of parenthesised groups of digits, capitals (Morse letters) and
// '+' (composite groups "2+1"), or is absurdly long.
bool splitGroups(const std::string &siggrp, std::vector<std::string> *groups)
{
	groups->clear();
	if (siggrp.size() > 32)
		return false;
	size_t i = 0;
	while (i < siggrp.size()) {
		if (siggrp[i] != '(')
			return false;
		const size_t close = siggrp.find(')', i);
		if (close == std::string::npos)
			return false;
		const std::string g = siggrp.substr(i + 1, close - i - 1);
		for (char c : g)
			if (!((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || c == '+'))
				return false;
		groups->push_back(g);
		i = close + 1;
	}
	return true;
}

// "(n)" unless the group is a single flash ("", "1").
std::string groupText(const std::string &g)
{
	return g.empty() || g == "1" ? "" : "(" + g + ")";
}

std::string periodText(double s)
{
	char buf[32];
	const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, s);
	return std::string(buf, r.ptr) + "s";
}

} // namespace

std::string lightColourText(const std::string &colour)
{
	std::string out;
	std::istringstream in(colour);
	std::string item;
	while (std::getline(in, item, ',')) {
		char *end = nullptr;
		const long v = std::strtol(item.c_str(), &end, 10);
		if (item.empty() || *end != '\0')
			continue;
		switch (v) {
		case 1: out += "W"; break;
		case 3: out += "R"; break;
		case 4: out += "G"; break;
		case 5: out += "Bu"; break;
		case 6: out += "Y"; break;
		case 9: out += "Am"; break;
		case 10: out += "Vi"; break;
		case 11: out += "Or"; break;
		default: break;
		}
	}
	return out;
}

std::string lightCharacterText(const LightCharacter &light)
{
	const std::string rhythm = rhythmAbbreviation(light.litchr);
	if (rhythm.empty())
		return "";
	std::vector<std::string> groups;
	if (!splitGroups(light.siggrp, &groups))
		return "";
	// A composite rhythm takes one group per part ("Q(6)+LFl"); a simple
	// one its only group. More groups than parts is a malformed record.
	std::string text;
	const size_t plus = rhythm.find('+');
	if (plus != std::string::npos) {
		if (groups.size() > 2)
			return "";
		const std::string g1 = groups.size() > 0 ? groupText(groups[0]) : "";
		const std::string g2 = groups.size() > 1 ? groupText(groups[1]) : "";
		text = rhythm.substr(0, plus) + g1 + "+" + rhythm.substr(plus + 1) + g2;
	} else {
		if (groups.size() > 1)
			return "";
		text = rhythm + (groups.empty() ? "" : groupText(groups[0]));
	}
	const std::string colour = lightColourText(light.colour);
	if (!colour.empty())
		text += " " + colour;
	if (light.litchr != 1 && std::isfinite(light.sigper_s) && light.sigper_s > 0 && light.sigper_s <= 600)
		text += " " + periodText(light.sigper_s);
	return text;
}

} // namespace bb::chart
