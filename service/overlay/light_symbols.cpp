// SPDX-License-Identifier: MIT
// Charted lights (docs/OVERLAY.md, "Lights"): the flare at the top of a lit
// aid, on or off by the light's rhythm at the frame's time, its character in
// the label, and a sectored light's sectors on the sea.
//
// Colours follow S-52's light flares (LIGHTS11 red, LIGHTS12 green,
// LIGHTS13 yellow for white, yellow, amber and orange lights; magenta,
// LITDEF11, for any other or unknown colour): a white light is drawn yellow
// as on every ECDIS, because white is the colour of the labels.
#include "compose_internal.h"

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/core/light_character.h>
#include <bb/overlay/light_symbols.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bb::overlay {

namespace {

constexpr double kEarthRadius_m = 6371000.0;
constexpr float kFlareRadius_px = 5.0f;
// Sectors are drawn for lights this near own ship: arcs around the light
// at kArcShare of its range from own ship, within [kArcMin_m, kArcMax_m]
// (S-52 draws them at a fixed size on the screen, 25 mm: a fixed share of
// the range keeps them about as large in the picture, where a fixed radius
// in metres would be a flat line at a mile), and the limits out to
// kLegMax_m, where they cross the water own ship is in.
constexpr double kSectorsWithin_m = 10000.0;
constexpr double kArcShare = 0.3, kArcMin_m = 200.0, kArcMax_m = 1500.0;
constexpr double kLegMax_m = 3704.0; // 2 NM

// Clockwise angle from a to b in [0, 360).
double clockwise_deg(double a, double b)
{
	double d = std::fmod(b - a, 360.0);
	return d < 0 ? d + 360.0 : d;
}

// The colour letters of a character: the first word after the rhythm made
// only of W, R, G, Y, Bu, Am, Vi, Or ("Fl(2) R 6s" -> "R"); "" if none.
std::string colourOf(const std::string &character)
{
	std::istringstream in(character);
	std::string w;
	in >> w; // the rhythm
	while (in >> w) {
		size_t i = 0;
		for (; i < w.size(); i++) {
			const std::string two = w.substr(i, 2);
			if (two == "Bu" || two == "Am" || two == "Vi" || two == "Or")
				i++;
			else if (w[i] != 'W' && w[i] != 'R' && w[i] != 'G' && w[i] != 'Y')
				break;
		}
		if (i == w.size())
			return w;
	}
	return "";
}

} // namespace

bool bearingInLightSector(double sectr1_deg, double sectr2_deg, double bearing_deg)
{
	return clockwise_deg(sectr1_deg, bearing_deg) <= clockwise_deg(sectr1_deg, sectr2_deg);
}

int lightSectorAt(const OverlayLight &light, double bearing_deg)
{
	if (!std::isfinite(bearing_deg))
		return -1;
	for (size_t i = 0; i < light.sectors.size(); i++)
		if (bearingInLightSector(light.sectors[i].sectr1_deg, light.sectors[i].sectr2_deg, bearing_deg))
			return int(i);
	return -1;
}

double lightPhaseTime_s(int64_t t_utc_ns, uint64_t t_ns)
{
	// Whole seconds and the rest apart: 1.7e18 ns does not fit a double's
	// 53 bits to the nanosecond, seconds since 1970 do to 0.3 us.
	if (t_utc_ns != INT64_MIN)
		return (double)(t_utc_ns / 1000000000) + (double)(t_utc_ns % 1000000000) * 1e-9;
	return (double)(t_ns / 1000000000u) + (double)(t_ns % 1000000000u) * 1e-9;
}

bool lightFlashing(const std::string &character, double t_s)
{
	core::LightSignal s;
	std::string why;
	if (core::parseLightCharacter(character, &s, &why) < 0)
		return true;
	return core::lightIsOn(s, t_s);
}

std::string lightLabelLine(const OverlayTarget &t)
{
	const OverlayLight &l = t.light;
	if (l.character.empty() && l.sectors.empty())
		return "";
	if (l.sectors.empty())
		return l.character;
	const int i = lightSectorAt(l, t.bearing_deg);
	if (i < 0)
		return (l.character.empty() ? std::string("light") : l.character) + " \xc2\xb7 obscured here";
	const OverlayLightSector &s = l.sectors[i];
	const std::string c = s.character.empty() ? l.character : s.character;
	return c + " \xc2\xb7 in " + (s.colour.empty() ? std::string("its") : s.colour) + " sector";
}

namespace detail {

Rgba lightColour(const Palette &p, const std::string &letters)
{
	const char c = letters.empty() ? '?' : letters[0];
	if (c == 'R')
		return p.port;
	if (c == 'G')
		return p.starboard;
	if (c == 'W' || c == 'Y' || letters.rfind("Am", 0) == 0 || letters.rfind("Or", 0) == 0)
		return p.cardinal; // S-52 LIGHTS13: the yellow flare
	// Magenta (S-52 LITDEF11), as bright as the palette's red.
	const float k = p.port.r;
	return {k, 0.25f * k, k, 1.0f};
}

Box drawLightFlare(const Frame &f, const OverlayTarget &t, const Box &box, double t_s, DrawList *out)
{
	const OverlayLight &l = t.light;
	const float r = kFlareRadius_px;
	const float cx = (box.x0 + box.x1) / 2, cy = box.y0 - r - 3;
	const Box flare{cx - 2 * r, cy - 2 * r, cx + 2 * r, cy + 2 * r};
	std::string character = l.character, colour = colourOf(l.character);
	bool seen = true;
	if (!l.sectors.empty()) {
		const int i = lightSectorAt(l, t.bearing_deg);
		if (i >= 0) {
			if (!l.sectors[i].character.empty())
				character = l.sectors[i].character;
			colour = l.sectors[i].colour.empty() ? colourOf(character) : l.sectors[i].colour;
		} else {
			seen = false; // obscured: the light does not show to own ship
		}
	}
	auto circle = [&](float radius, int n) {
		std::vector<Vec2> pts;
		for (int k = 0; k < n; k++) {
			const float a = (float)(2 * M_PI * k / n);
			pts.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
		}
		return pts;
	};
	const Rgba c = seen ? lightColour(f.pal, colour) : f.pal.other;
	if (seen && lightFlashing(character, t_s)) {
		Polygon halo;
		halo.colour = withAlpha(c, 0.35f * f.pal.world_alpha);
		halo.points = circle(2 * r, 20);
		out->fills.push_back(halo);
		Polygon disc;
		disc.colour = withAlpha(c, f.pal.world_alpha);
		disc.points = circle(r, 16);
		out->fills.push_back(disc);
	} else {
		// In an eclipse (or obscured): the ring stays, so that the mark
		// never blinks out of the picture.
		Polyline ring;
		ring.closed = true;
		ring.width_px = 1.5f;
		ring.colour = withAlpha(c, 0.75f * f.pal.world_alpha);
		ring.points = circle(r, 16);
		out->lines.push_back(ring);
	}
	return flare;
}

void drawLightSectors(const Frame &f, const FrameInput &in, DrawList *out)
{
	for (const OverlayTarget &t : in.targets) {
		const OverlayLight &l = t.light;
		if (l.sectors.empty() || !(t.range_m <= kSectorsWithin_m))
			continue;
		const double lat0 = t.lat_deg, lon0 = t.lon_deg;
		const double k_lon = 1.0 / (kEarthRadius_m * std::cos(deg2rad(lat0)));
		// The sea point @d_m from the light on the side of bearing-from-
		// seaward @b_deg: the light is seen on b from there.
		auto at = [&](double b_deg, double d_m) {
			const double a = deg2rad(b_deg + 180.0);
			return geodeticToEcef({lat0 + rad2deg(d_m * std::cos(a) / kEarthRadius_m),
					       lon0 + rad2deg(d_m * std::sin(a) * k_lon), in.sea_height_m});
		};
		const Rgba limit = withAlpha(f.pal.other, 0.7f * f.pal.world_alpha);
		const double arc_m = std::clamp(kArcShare * t.range_m, kArcMin_m, kArcMax_m);
		for (const OverlayLightSector &s : l.sectors) {
			const double span = clockwise_deg(s.sectr1_deg, s.sectr2_deg);
			std::vector<Eigen::Vector3d> arc;
			const int n = std::max(2, (int)std::ceil(span / 2.0) + 1);
			for (int k = 0; k < n; k++)
				arc.push_back(at(s.sectr1_deg + span * k / (n - 1), arc_m));
			addWorldLine(f, arc, 4.0f, withAlpha(lightColour(f.pal, s.colour), f.pal.world_alpha), out);
			for (double b : {s.sectr1_deg, s.sectr2_deg})
				addWorldLine(f, std::vector<Eigen::Vector3d>{at(b, 0.0), at(b, kLegMax_m)}, 1.5f, limit, out);
		}
	}
}

} // namespace detail

} // namespace bb::overlay
