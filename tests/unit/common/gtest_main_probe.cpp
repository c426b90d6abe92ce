// SPDX-License-Identifier: MIT
// Tests that pass, skip and fail on purpose, for check_gtest_main.cmake to
// run through bb_gtest_main with filters and check the exit codes and the
// skip list. Not a test on its own (no add_test of this executable).
#include <gtest/gtest.h>

#include <cstdlib>

TEST(Probe, Passes)
{
	EXPECT_TRUE(true);
}

TEST(Probe, Skips)
{
	GTEST_SKIP() << "the probe's reason";
}

TEST(Probe, Fails)
{
	ADD_FAILURE() << "the probe's failure";
}

// With BB_PROBE_SKIP_ALL set, a global environment skips every test: they
// then never run, and nothing in their results says so.
class SkipAll : public testing::Environment {
public:
	void SetUp() override
	{
		if (std::getenv("BB_PROBE_SKIP_ALL"))
			GTEST_SKIP() << "the environment's reason";
	}
};

const testing::Environment *const kSkipAll = testing::AddGlobalTestEnvironment(new SkipAll);
