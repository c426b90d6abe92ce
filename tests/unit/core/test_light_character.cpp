// SPDX-License-Identifier: MIT
// Light characters into on/off sequences (bb/core/light_character.h), the
// parser the simulator, the configuration and the overlay share.
#include <bb/core/light_character.h>

#include <gtest/gtest.h>

#include <cerrno>

namespace {

TEST(LightCharacter, Rhythms)
{
	bb::core::LightSignal c;
	std::string why;
	ASSERT_EQ(bb::core::parseLightCharacter("Fl(2) R 6s", &c, &why), 0) << why;
	EXPECT_EQ(c.colour, bb::core::LightColour::kRed);
	EXPECT_DOUBLE_EQ(c.period_s, 6);
	EXPECT_TRUE(bb::core::lightIsOn(c, 0.2));
	EXPECT_FALSE(bb::core::lightIsOn(c, 0.9));
	EXPECT_TRUE(bb::core::lightIsOn(c, 1.7));
	EXPECT_FALSE(bb::core::lightIsOn(c, 3.0));
	EXPECT_TRUE(bb::core::lightIsOn(c, 6.2)); // repeats
	ASSERT_EQ(bb::core::parseLightCharacter("Q G", &c, &why), 0) << why;
	EXPECT_DOUBLE_EQ(c.period_s, 1.0);
	ASSERT_EQ(bb::core::parseLightCharacter("Oc W 4s", &c, &why), 0) << why;
	EXPECT_TRUE(bb::core::lightIsOn(c, 1.0));  // occulting: mostly light
	EXPECT_FALSE(bb::core::lightIsOn(c, 3.5)); // the eclipse ends the period
	ASSERT_EQ(bb::core::parseLightCharacter("F Y", &c, &why), 0);
	EXPECT_TRUE(bb::core::lightIsOn(c, 123.4));
	EXPECT_EQ(bb::core::parseLightCharacter("Fl(5) R 2s", &c, &why), -EINVAL); // does not fit
	EXPECT_EQ(bb::core::parseLightCharacter("Mo(A) W 8s", &c, &why), -EINVAL);
	EXPECT_EQ(bb::core::parseLightCharacter("Fl R", &c, &why), -EINVAL); // needs a period
}

// What the chart formatter (bb/chart/light_text.h) writes for the NOAA
// cell, period included for Q, parses to the same timings.
TEST(LightCharacter, ChartForms)
{
	bb::core::LightSignal c;
	std::string why;
	ASSERT_EQ(bb::core::parseLightCharacter("Q Y 1s", &c, &why), 0) << why;
	EXPECT_EQ(c.colour, bb::core::LightColour::kYellow);
	EXPECT_DOUBLE_EQ(c.period_s, 1.0);
	EXPECT_TRUE(bb::core::lightIsOn(c, 0.1));
	EXPECT_FALSE(bb::core::lightIsOn(c, 0.5));
	ASSERT_EQ(bb::core::parseLightCharacter("Iso R 6s", &c, &why), 0) << why;
	EXPECT_TRUE(bb::core::lightIsOn(c, 2.9));
	EXPECT_FALSE(bb::core::lightIsOn(c, 3.1));
	ASSERT_EQ(bb::core::parseLightCharacter("Fl W 5s", &c, &why), 0) << why;
	EXPECT_TRUE(bb::core::lightIsOn(c, 0.4));
	EXPECT_FALSE(bb::core::lightIsOn(c, 0.6));
	EXPECT_TRUE(bb::core::lightIsOn(c, -4.9)); // before t = 0: the same phase
	EXPECT_EQ(bb::core::parseLightCharacter("", &c, &why), -EINVAL);
	EXPECT_EQ(bb::core::parseLightCharacter("Fl W 5s extra", &c, &why), -EINVAL);
	EXPECT_EQ(bb::core::parseLightCharacter("Fl(0) W 5s", &c, &why), -EINVAL);
	EXPECT_EQ(bb::core::parseLightCharacter("Fl W 1e400s", &c, &why), -EINVAL);
	EXPECT_EQ(bb::core::parseLightCharacter("Fl W nans", &c, &why), -EINVAL);
}

} // namespace
