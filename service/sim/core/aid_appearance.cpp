// SPDX-License-Identifier: MIT
#include <bb/sim/aid_appearance.h>

#include <string>

namespace bb::sim {

namespace {

// Surface colours (linear RGB) of painted buoys in daylight.
const Rgb kRed{0.62f, 0.04f, 0.03f};
const Rgb kGreen{0.02f, 0.36f, 0.10f};
const Rgb kYellow{0.85f, 0.62f, 0.02f};
const Rgb kBlack{0.025f, 0.025f, 0.025f};
const Rgb kWhite{0.80f, 0.80f, 0.78f};

std::vector<ColourBand> bands(std::initializer_list<Rgb> colours)
{
	std::vector<ColourBand> b;
	const float n = (float)colours.size();
	float i = 0;
	for (const Rgb &c : colours)
		b.push_back({c, ++i / n});
	return b;
}

BuoyShape shapeNamed(const std::string &s, BuoyShape fallback)
{
	if (s == "can")
		return BuoyShape::kCan;
	if (s == "cone")
		return BuoyShape::kCone;
	if (s == "sphere")
		return BuoyShape::kSphere;
	if (s == "pillar")
		return BuoyShape::kPillar;
	if (s == "spar")
		return BuoyShape::kSpar;
	return fallback;
}

} // namespace

Rgb lightRgb(core::LightColour c)
{
	switch (c) {
	case core::LightColour::kRed: return {1.0f, 0.12f, 0.08f};
	case core::LightColour::kGreen: return {0.15f, 1.0f, 0.35f};
	case core::LightColour::kYellow: return {1.0f, 0.85f, 0.2f};
	case core::LightColour::kBlue: return {0.3f, 0.45f, 1.0f};
	case core::LightColour::kWhite: break;
	}
	return {1.0f, 0.97f, 0.9f};
}

Aid aidAppearance(const AidSpec &spec, uint32_t id, const Eigen::Vector3d &p_w_m)
{
	Aid a;
	a.id = id;
	a.p_w_m = p_w_m;
	a.height_m = (float)spec.height_m;
	a.diameter_m = (float)spec.diameter_m;
	const bool region_a = spec.region == Region::kA;
	BuoyShape shape = BuoyShape::kPillar;
	switch (spec.category) {
	case IalaCategory::kPort: // region A red, region B green; can
		shape = BuoyShape::kCan;
		a.bands = bands({region_a ? kRed : kGreen});
		a.topmark = Topmark::kCan;
		a.topmark_colour = region_a ? kRed : kGreen;
		break;
	case IalaCategory::kStarboard: // region A green, region B red; cone
		shape = BuoyShape::kCone;
		a.bands = bands({region_a ? kGreen : kRed});
		a.topmark = Topmark::kCone;
		a.topmark_colour = region_a ? kGreen : kRed;
		break;
	case IalaCategory::kNorth: // black above yellow, cones up
		a.bands = bands({kYellow, kBlack});
		a.topmark = Topmark::kTwoConesUp;
		a.topmark_colour = kBlack;
		break;
	case IalaCategory::kEast: // black, yellow band; cones base to base
		a.bands = bands({kBlack, kYellow, kBlack});
		a.topmark = Topmark::kTwoConesApart;
		a.topmark_colour = kBlack;
		break;
	case IalaCategory::kSouth: // yellow above black, cones down
		a.bands = bands({kBlack, kYellow});
		a.topmark = Topmark::kTwoConesDown;
		a.topmark_colour = kBlack;
		break;
	case IalaCategory::kWest: // yellow, black band; cones point to point
		a.bands = bands({kYellow, kBlack, kYellow});
		a.topmark = Topmark::kTwoConesTogether;
		a.topmark_colour = kBlack;
		break;
	case IalaCategory::kIsolatedDanger: // black with a red band, two spheres
		a.bands = bands({kBlack, kRed, kBlack});
		a.topmark = Topmark::kTwoSpheres;
		a.topmark_colour = kBlack;
		break;
	case IalaCategory::kSafeWater: // red and white, red sphere
		shape = BuoyShape::kSphere;
		a.bands = bands({kRed, kWhite, kRed, kWhite});
		a.topmark = Topmark::kSphere;
		a.topmark_colour = kRed;
		break;
	case IalaCategory::kSpecial: // yellow, yellow cross
		shape = BuoyShape::kCan;
		a.bands = bands({kYellow});
		a.topmark = Topmark::kCross;
		a.topmark_colour = kYellow;
		break;
	}
	a.shape = shapeNamed(spec.shape, shape);
	if (!spec.light_character.empty()) {
		core::LightSignal lc;
		std::string why;
		if (core::parseLightCharacter(spec.light_character, &lc, &why) == 0) {
			a.light.present = true;
			a.light.colour = lightRgb(lc.colour);
			a.light.height_m = (float)spec.height_m * 1.35f + 0.4f;
			for (double d : lc.on_off_s)
				a.light.on_off_s.push_back((float)d);
			if (lc.period_s == 0)
				a.light.on_off_s = {1.0f, 0.0f};
			// A fixed phase per aid, so lights of one channel do not flash in step.
			a.light.phase_s = (float)((id * 0.37) - (int)(id * 0.37));
		}
	}
	return a;
}

} // namespace bb::sim
