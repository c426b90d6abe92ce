// SPDX-License-Identifier: MIT
// Chart buoys and beacons merged with the configuration's charted aids.
#include <bb/chart/charted_aids.h>

#include <bb/chart/light_text.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace bb::chart {

namespace {

std::string nameKey(const std::string &s)
{
	std::string k;
	for (unsigned char c : s)
		if (!std::isspace(c))
			k += char(std::tolower(c));
	return k;
}

// Equirectangular distance: the aids compared are metres apart.
double distance_m(double lat1, double lon1, double lat2, double lon2)
{
	constexpr double kR = 6371008.8, kRad = M_PI / 180.0;
	const double x = (lon2 - lon1) * kRad * std::cos(0.5 * (lat1 + lat2) * kRad);
	const double y = (lat2 - lat1) * kRad;
	return kR * std::hypot(x, y);
}

// A lit landmark (a lighthouse: LNDMRK with a LIGHTS on it) or a light on
// no structure: a target of its own, AidType::kLight.
bool isLitLandmarkOrLight(const Aid &a, const Cell &cell)
{
	if (a.id.object_class == "LIGHTS")
		return a.structure < 0;
	if (a.id.object_class != "LNDMRK")
		return false;
	return std::any_of(a.attached.begin(), a.attached.end(), [&cell](int i) {
		return i >= 0 && size_t(i) < cell.aids.size() && cell.aids[i].id.object_class == "LIGHTS";
	});
}

// The lights on a structure into the aid: every sectored light (SECTR1 and
// SECTR2 charted, not the whole circle) is a sector; the character is that
// of the first all-round light with a known character, else that of the
// first sector. Cell::aids in chart order, so the choice is stable.
void addLights(int aid, const Cell &cell, ChartedAid *c)
{
	std::string first_sector;
	const Aid &structure = cell.aids[aid];
	// A light on no structure is its own light.
	const std::vector<int> lights = structure.id.object_class == "LIGHTS" ? std::vector<int>{aid} : structure.attached;
	for (int i : lights) {
		if (i < 0 || size_t(i) >= cell.aids.size() || cell.aids[i].id.object_class != "LIGHTS")
			continue;
		const LightCharacter &l = cell.aids[i].light;
		const std::string text = lightCharacterText(l);
		const bool sectored = std::isfinite(l.sectr1_deg) && std::isfinite(l.sectr2_deg) &&
				      l.sectr1_deg >= 0 && l.sectr1_deg <= 360 && l.sectr2_deg >= 0 &&
				      l.sectr2_deg <= 360 && std::fmod(l.sectr2_deg - l.sectr1_deg + 720.0, 360.0) != 0.0;
		if (!sectored) {
			if (c->light.empty())
				c->light = text;
			continue;
		}
		ChartedLightSector s;
		s.sectr1_deg = l.sectr1_deg;
		s.sectr2_deg = l.sectr2_deg;
		s.colour = lightColourText(l.colour);
		s.character = text;
		s.range_nmi = std::isfinite(l.valnmr_nmi) && l.valnmr_nmi > 0 ? l.valnmr_nmi : -1;
		c->light_sectors.push_back(s);
		if (first_sector.empty())
			first_sector = text;
	}
	if (c->light.empty())
		c->light = first_sector;
}

} // namespace

std::optional<AidType> aidTypeOf(const Aid &a)
{
	const std::string &c = a.id.object_class;
	if (c.size() != 6 || (c.compare(0, 3, "BOY") != 0 && c.compare(0, 3, "BCN") != 0))
		return std::nullopt;
	const std::string kind = c.substr(3);
	if (kind == "LAT") {
		switch (a.category) {
		case 1: return AidType::kLateralPort;
		case 2: return AidType::kLateralStarboard;
		case 3: return AidType::kPreferredChannelPort;      // preferred channel to starboard: port-hand mark
		case 4: return AidType::kPreferredChannelStarboard; // preferred channel to port: starboard-hand mark
		default: return std::nullopt;
		}
	}
	if (kind == "CAR") {
		switch (a.category) {
		case 1: return AidType::kCardinalN;
		case 2: return AidType::kCardinalE;
		case 3: return AidType::kCardinalS;
		case 4: return AidType::kCardinalW;
		default: return std::nullopt;
		}
	}
	if (kind == "ISD")
		return AidType::kIsolatedDanger;
	if (kind == "SAW")
		return AidType::kSafeWater;
	if (kind == "SPP")
		return AidType::kSpecial;
	return std::nullopt;
}

std::vector<ChartedAidEntry> mergeChartedAids(const std::vector<ChartedAid> &yaml, const ChartSet &charts,
					      IalaRegion region)
{
	constexpr double kSameAid_m = 10.0;
	std::vector<ChartedAidEntry> out;
	for (const ChartedAid &y : yaml)
		out.push_back({y, "config"});

	std::map<std::string, int> name_uses;
	for (const Cell &cell : charts.cells)
		for (const Aid &a : cell.aids)
			if ((aidTypeOf(a) || isLitLandmarkOrLight(a, cell)) && !a.id.objnam.empty())
				name_uses[nameKey(a.id.objnam)]++;

	for (const Cell &cell : charts.cells) {
		const IalaRegion cell_region = cell.meta.marsys == 1 ? IalaRegion::kA
					       : cell.meta.marsys == 2 ? IalaRegion::kB : region;
		for (size_t i = 0; i < cell.aids.size(); i++) {
			const Aid &a = cell.aids[i];
			std::optional<AidType> type = aidTypeOf(a);
			if (!type && isLitLandmarkOrLight(a, cell))
				type = AidType::kLight;
			if (!type)
				continue;
			const bool configured = std::any_of(yaml.begin(), yaml.end(), [&a](const ChartedAid &y) {
				return (!a.id.objnam.empty() && nameKey(y.name) == nameKey(a.id.objnam)) ||
				       distance_m(y.lat_deg, y.lon_deg, a.position.lat_deg, a.position.lon_deg) <= kSameAid_m;
			});
			if (configured)
				continue;
			ChartedAid c;
			if (a.id.objnam.empty())
				c.name = a.id.object_class + " " + a.id.lnam;
			else if (name_uses[nameKey(a.id.objnam)] > 1)
				c.name = a.id.objnam + " (" + a.id.lnam + ")";
			else
				c.name = a.id.objnam;
			c.lat_deg = a.position.lat_deg;
			c.lon_deg = a.position.lon_deg;
			c.type = *type;
			c.region = cell_region;
			c.height_m = std::isfinite(a.height_m) ? std::clamp(a.height_m, 0.0, 200.0) : 2.0;
			addLights(int(i), cell, &c);
			out.push_back({c, "chart " + cell.meta.dsnm + " " + a.id.object_class + " LNAM " + a.id.lnam});
		}
	}
	return out;
}

std::vector<ChartedAid> aidsOf(const std::vector<ChartedAidEntry> &entries)
{
	std::vector<ChartedAid> out;
	out.reserve(entries.size());
	for (const ChartedAidEntry &e : entries)
		out.push_back(e.aid);
	return out;
}

} // namespace bb::chart
