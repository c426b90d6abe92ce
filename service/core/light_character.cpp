// SPDX-License-Identifier: MIT
// Timings follow the IALA Recommendation E-110 conventions: a flash is
// shorter than the dark between flashes; quick = 60 per minute, very quick
// = 120 per minute; a long flash lasts at least 2 s.
#include <bb/core/light_character.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace bb::core {

namespace {

bool parseColour(const std::string &w, LightColour *c)
{
	if (w == "W")
		*c = LightColour::kWhite;
	else if (w == "R")
		*c = LightColour::kRed;
	else if (w == "G")
		*c = LightColour::kGreen;
	else if (w == "Y")
		*c = LightColour::kYellow;
	else if (w == "Bu")
		*c = LightColour::kBlue;
	else
		return false;
	return true;
}

// "Fl(3)" -> ("Fl", 3); "Fl" -> ("Fl", 1). False on a malformed group.
bool parseGroup(const std::string &w, std::string *kind, int *n)
{
	const size_t open = w.find('(');
	*n = 1;
	*kind = w.substr(0, open);
	if (open == std::string::npos)
		return true;
	if (w.back() != ')')
		return false;
	char *end = nullptr;
	const long v = std::strtol(w.c_str() + open + 1, &end, 10);
	if (end != w.c_str() + w.size() - 1 || v < 1 || v > 9)
		return false;
	*n = (int)v;
	return true;
}

// Append n flashes of `on` separated by `gap` (the last gap not added).
void flashes(std::vector<double> &v, int n, double on, double gap)
{
	for (int i = 0; i < n; i++) {
		v.push_back(on);
		v.push_back(i + 1 < n ? gap : 0.0);
	}
}

} // namespace

int parseLightCharacter(const std::string &text, LightSignal *out, std::string *why)
{
	std::istringstream in(text);
	std::string rhythm, word;
	if (!(in >> rhythm)) {
		*why = "empty light character";
		return -EINVAL;
	}
	LightSignal c;
	double period = 0;
	bool have_colour = false;
	while (in >> word) {
		if (!have_colour && parseColour(word, &c.colour)) {
			have_colour = true;
		} else if (word.size() > 1 && word.back() == 's') {
			char *end = nullptr;
			period = std::strtod(word.c_str(), &end);
			if (end != word.c_str() + word.size() - 1 || !(period > 0 && period <= 120)) {
				*why = "bad period '" + word + "' (expected seconds like 6s, at most 120s)";
				return -EINVAL;
			}
		} else {
			*why = "unexpected '" + word + "' (expected a colour W, R, G, Y, Bu and a period like 6s)";
			return -EINVAL;
		}
	}
	std::string first = rhythm, second;
	const size_t plus = rhythm.find('+');
	if (plus != std::string::npos) {
		first = rhythm.substr(0, plus);
		second = rhythm.substr(plus + 1);
	}
	std::string kind;
	int n;
	if (!parseGroup(first, &kind, &n)) {
		*why = "bad group in '" + rhythm + "'";
		return -EINVAL;
	}
	std::vector<double> v;
	if (kind == "F" && second.empty()) {
		c.period_s = 0;
		*out = c;
		return 0;
	} else if (kind == "Q" || kind == "VQ") {
		const double cycle = kind == "Q" ? 1.0 : 0.5;
		flashes(v, n, cycle * 0.4, cycle * 0.6);
		if (second == "LFl")
			v.insert(v.end(), {cycle * 0.6, 0.0, 2.0, 0.0});
		else if (!second.empty()) {
			*why = "unsupported combination '" + rhythm + "'";
			return -EINVAL;
		}
		if (period == 0 && n == 1 && second.empty())
			period = cycle;
	} else if (!second.empty()) {
		*why = "unsupported combination '" + rhythm + "'";
		return -EINVAL;
	} else if (kind == "Fl") {
		flashes(v, n, 0.5, 1.0);
	} else if (kind == "LFl") {
		flashes(v, n, 2.0, 2.0);
	} else if (kind == "Iso") {
		if (n != 1 || period == 0) {
			*why = "Iso needs a period and no group";
			return -EINVAL;
		}
		v = {period / 2, 0.0};
	} else if (kind == "Oc") {
		// Occulting: a long light, then n eclipses of 1 s with 1 s of light
		// between them; the long light takes the rest of the period.
		v.push_back(0.0);
		for (int i = 0; i < n; i++) {
			v.push_back(1.0);
			if (i + 1 < n)
				v.push_back(1.0);
		}
	} else {
		*why = "unsupported rhythm '" + kind + "' (F, Fl, LFl, Q, VQ, Iso, Oc)";
		return -EINVAL;
	}
	double used = 0;
	for (double d : v)
		used += d;
	if (period == 0) {
		*why = "'" + rhythm + "' needs a period like 6s";
		return -EINVAL;
	}
	if (used > period + 1e-9) {
		*why = "the flashes of '" + rhythm + "' take longer than the period";
		return -EINVAL;
	}
	// The list alternates on, off, ...; the rest of the period is dark after
	// the last flash, or (occulting) the long light before the eclipses.
	if (kind == "Oc")
		v.front() += period - used;
	else
		v.back() += period - used;
	c.period_s = period;
	c.on_off_s = v;
	*out = c;
	return 0;
}

bool lightIsOn(const LightSignal &c, double t_s)
{
	if (c.period_s <= 0 || c.on_off_s.empty())
		return true;
	double t = std::fmod(t_s, c.period_s);
	if (t < 0)
		t += c.period_s;
	for (size_t i = 0; i < c.on_off_s.size(); i++) {
		if (t < c.on_off_s[i])
			return i % 2 == 0;
		t -= c.on_off_s[i];
	}
	return false;
}

} // namespace bb::core
