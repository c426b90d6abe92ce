// SPDX-License-Identifier: MIT
// The AIS safety texts in force (docs/AIS.md, "Safety related text"): a
// repeat refreshes, texts expire, the list is capped, untrusted text is
// sanitised.
#include <bb/nav/safety_messages.h>

#include <gtest/gtest.h>

#include <cerrno>

namespace bb::nav {
namespace {

constexpr uint64_t kSec_ns = 1000000000ull;
constexpr uint64_t kT0_ns = 1000 * kSec_ns;

TEST(NavSafetyText, SanitisingKeepsPrintableAsciiOnly)
{
	EXPECT_EQ(sanitizeAisText("  SUBMARINE   EXERCISE@@@", 161), "SUBMARINE EXERCISE");
	EXPECT_EQ(sanitizeAisText(std::string("A\x1b[2JB\nC\x00" "D\xff", 11), 161), "A?[2JB?C?D?");
	EXPECT_EQ(sanitizeAisText("", 161), "");
	// Capped: the cut ends in "...", never longer than the cap.
	const std::string s = sanitizeAisText(std::string(400, 'X'), 20);
	EXPECT_EQ(s.size(), 20u);
	EXPECT_EQ(s, std::string(17, 'X') + "...");
}

TEST(NavSafetyText, ArbitraryBytesNeverGetThrough)
{
	// Fuzz-like: random bytes of random lengths (a fixed seed) come out as
	// printable ASCII within the cap, or are rejected; never a crash.
	uint32_t x = 12345;
	auto next = [&x]() { return x = x * 1664525u + 1013904223u; };
	SafetyMessageList l;
	ASSERT_EQ(l.init({}), 0);
	for (int i = 0; i < 2000; i++) {
		std::string raw(next() % 400, '\0');
		for (char &c : raw)
			c = (char)(next() >> 24);
		const std::string s = sanitizeAisText(raw, 161);
		ASSERT_LE(s.size(), 161u);
		for (char c : s)
			ASSERT_TRUE(c >= 0x20 && c <= 0x7e) << (int)c;
		const int r = l.add(710000000 + (next() % 5), 14, 0, 0, raw, kT0_ns + (uint64_t)i * kSec_ns);
		ASSERT_TRUE(r == 0 || r == 1 || r == -EINVAL);
	}
	EXPECT_LE(l.active().size(), l.params().max_messages);
	for (const SafetyMessage &m : l.active())
		EXPECT_LE(m.text.size(), 161u);
}

TEST(NavSafetyText, RepeatOfTheSameTextRefreshesInsteadOfDuplicating)
{
	SafetyMessageList l;
	ASSERT_EQ(l.init({}), 0);
	EXPECT_EQ(l.add(710001234, 14, 0, 0, "BUOY ADRIFT 25-30S 048-20W", kT0_ns), 0);
	EXPECT_EQ(l.add(710009876, 14, 0, 0, "DIVERS DOWN", kT0_ns + 5 * kSec_ns), 0);
	// The same text from the same station, with different padding
	EXPECT_EQ(l.add(710001234, 14, 0, 0, "BUOY ADRIFT  25-30S 048-20W@@", kT0_ns + 60 * kSec_ns), 1);
	ASSERT_EQ(l.active().size(), 2u);
	// THEN it is one message, heard again now, the most recent first
	const SafetyMessage &m = l.active()[0];
	EXPECT_EQ(m.mmsi, 710001234u);
	EXPECT_EQ(m.first_ns, kT0_ns);
	EXPECT_EQ(m.last_ns, kT0_ns + 60 * kSec_ns);
	EXPECT_EQ(m.repeats, 1u);
	EXPECT_FALSE(m.addressed);
	EXPECT_EQ(l.counters().refreshed, 1u);
	// The same text from another station is another message.
	EXPECT_EQ(l.add(710005555, 14, 0, 0, "DIVERS DOWN", kT0_ns + 61 * kSec_ns), 0);
	EXPECT_EQ(l.active().size(), 3u);
}

TEST(NavSafetyText, TextsExpireAfterTheyWereLastHeard)
{
	SafetyMessageList l;
	SafetyListParams p;
	p.expiry_s = 600;
	ASSERT_EQ(l.init(p), 0);
	ASSERT_EQ(l.add(710001234, 14, 0, 0, "OLD", kT0_ns), 0);
	ASSERT_EQ(l.add(710009876, 14, 0, 0, "REFRESHED", kT0_ns), 0);
	ASSERT_EQ(l.add(710009876, 14, 0, 0, "REFRESHED", kT0_ns + 300 * kSec_ns), 1);
	EXPECT_EQ(l.expire(kT0_ns + 600 * kSec_ns), 0); // exactly the expiry: still in force
	EXPECT_EQ(l.expire(kT0_ns + 601 * kSec_ns), 1);
	ASSERT_EQ(l.active().size(), 1u);
	EXPECT_EQ(l.active()[0].text, "REFRESHED");
	EXPECT_EQ(l.expire(kT0_ns + 901 * kSec_ns), 1);
	EXPECT_TRUE(l.active().empty());
	EXPECT_EQ(l.counters().expired, 2u);
}

TEST(NavSafetyText, ListIsCappedDroppingTheLeastRecentlyHeard)
{
	SafetyMessageList l;
	SafetyListParams p;
	p.max_messages = 3;
	ASSERT_EQ(l.init(p), 0);
	for (int i = 0; i < 5; i++)
		ASSERT_EQ(l.add(710000001 + i, 14, 0, 0, "TEXT " + std::to_string(i), kT0_ns + i * kSec_ns), 0);
	ASSERT_EQ(l.active().size(), 3u);
	EXPECT_EQ(l.active()[0].text, "TEXT 4");
	EXPECT_EQ(l.active()[2].text, "TEXT 2");
	EXPECT_EQ(l.counters().displaced, 2u);
}

TEST(NavSafetyText, AddressedTextsKeepTheirAddresseeAndBadOnesAreRejected)
{
	SafetyMessageList l;
	ASSERT_EQ(l.init({}), 0);
	ASSERT_EQ(l.add(710001234, 12, 710005555, 710007777, "KEEP CLEAR", kT0_ns), 0);
	ASSERT_EQ(l.add(710001234, 12, 710007777, 710007777, "CALL CH 16", kT0_ns), 0);
	EXPECT_TRUE(l.active()[1].addressed);
	EXPECT_EQ(l.active()[1].dest_mmsi, 710005555u);
	EXPECT_FALSE(l.active()[1].to_own);
	EXPECT_TRUE(l.active()[0].to_own);
	EXPECT_EQ(l.add(0, 14, 0, 0, "NO SENDER", kT0_ns), -EINVAL);
	EXPECT_EQ(l.add(710001234, 8, 0, 0, "NOT A TEXT TYPE", kT0_ns), -EINVAL);
	EXPECT_EQ(l.add(710001234, 14, 0, 0, "  @@@", kT0_ns), -EINVAL);
	EXPECT_EQ(l.add(710001234, 14, 0, 0, "\x01\x02\x03", kT0_ns), -EINVAL);
	EXPECT_EQ(l.active().size(), 2u);
	EXPECT_EQ(l.counters().rejected, 4u);
	SafetyListParams bad;
	bad.expiry_s = 0;
	EXPECT_EQ(l.init(bad), -EINVAL);
}

} // namespace
} // namespace bb::nav
