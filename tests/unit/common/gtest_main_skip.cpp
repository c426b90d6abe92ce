// SPDX-License-Identifier: MIT
// main() of every bb_add_gtest executable, instead of gtest_main: runs the
// tests the same way, but a run in which at least one test was skipped and
// none failed exits 77. bb_add_gtest sets SKIP_RETURN_CODE 77, so CTest then
// reports the executable as skipped; with gtest_main a GTEST_SKIP() exits 0
// and CTest counted a test that checked nothing as passed. The skipped tests
// and their reasons go to stderr (ctest -V, LastTest.log), since CTest shows
// no more than "Skipped".
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int kExitSkipped = 77; // SKIP_RETURN_CODE in tests/CMakeLists.txt

struct Skip {
	std::string test;
	std::string reason;
};

// The message of the first GTEST_SKIP() recorded in @r, "" when none is.
std::string skipMessage(const testing::TestResult &r)
{
	for (int i = 0; i < r.total_part_count(); ++i) {
		const testing::TestPartResult &p = r.GetTestPartResult(i);
		if (p.skipped())
			return p.message();
	}
	return "";
}

// Every test skipped. A GTEST_SKIP() in a global Environment's SetUp()
// stops the run before any test: none has a result that says so, the
// skip is on the unit's own result. One in SetUpTestSuite() is on the
// suite's result, and marks its tests skipped in gtest releases after 1.12
// (1.12 runs them): the suite's reason stands for theirs.
std::vector<Skip> skippedTests(const testing::UnitTest &unit)
{
	std::vector<Skip> skips;
	const std::string global = skipMessage(unit.ad_hoc_test_result());
	if (unit.ad_hoc_test_result().Skipped())
		skips.push_back(Skip{"every test", global.empty() ? "(no reason given)" : global});
	for (int i = 0; i < unit.total_test_suite_count(); ++i) {
		const testing::TestSuite &suite = *unit.GetTestSuite(i);
		const std::string in_suite = skipMessage(suite.ad_hoc_test_result());
		for (int j = 0; j < suite.total_test_count(); ++j) {
			const testing::TestInfo &info = *suite.GetTestInfo(j);
			if (!info.should_run() || !info.result()->Skipped())
				continue;
			std::string reason = skipMessage(*info.result());
			if (reason.empty())
				reason = in_suite;
			skips.push_back(Skip{std::string(suite.name()) + "." + info.name(),
					     reason.empty() ? "(no reason given)" : reason});
		}
	}
	return skips;
}

} // namespace

int main(int argc, char **argv)
{
	testing::InitGoogleTest(&argc, argv);
	const int ret = RUN_ALL_TESTS();
	if (ret != 0)
		return ret; // a failure is reported as one, skips or not
	const testing::UnitTest &unit = *testing::UnitTest::GetInstance();
	const std::vector<Skip> skips = skippedTests(unit);
	if (skips.empty())
		return 0;
	// After a global skip gtest counts the tests that never ran as passed.
	if (unit.ad_hoc_test_result().Skipped())
		std::fprintf(stderr, "all %d tests skipped: exit %d, reported as skipped\n", unit.test_to_run_count(),
			     kExitSkipped);
	else
		std::fprintf(stderr, "%zu of %d tests skipped, %d passed: exit %d, reported as skipped\n", skips.size(),
			     unit.test_to_run_count(), unit.successful_test_count(), kExitSkipped);
	for (const Skip &s : skips)
		std::fprintf(stderr, "  SKIPPED %s: %s\n", s.test.c_str(), s.reason.c_str());
	return kExitSkipped;
}
