// SPDX-License-Identifier: MIT
// The libgpiod backend without hardware: errors for missing or wrong
// devices, and chip enumeration (none on CI machines).
#include <bb/gpio.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <glob.h>
#include <string>
#include <unistd.h>

namespace {

bool devHasGpioChips()
{
	glob_t g;
	const bool any = glob("/dev/gpiochip*", 0, nullptr, &g) == 0 && g.gl_pathc > 0;
	globfree(&g);
	return any;
}

struct TempDir {
	std::string path;
	TempDir()
	{
		char tmpl[] = "/tmp/bb-gpio-XXXXXX";
		path = mkdtemp(tmpl);
	}
	~TempDir()
	{
		std::string cmd = "rm -rf '" + path + "'";
		(void)!system(cmd.c_str());
	}
};

} // namespace

TEST(GpiodBackend, MissingChipIsEnoentWithAClearMessage)
{
	bb_gpio_chip *chip = nullptr;
	char msg[512];
	// GIVEN names of a chip that is not there, in each accepted form
	for (const char *name : { "gpiochip77", "77", "/dev/gpiochip77", "/nonexistent/gpiochip0", "no-such-label" }) {
		// THEN open fails with -ENOENT and no chip
		EXPECT_EQ(bb_gpio_chip_open(&chip, name), -ENOENT) << name;
		EXPECT_EQ(chip, nullptr) << name;
	}
	// AND the message names the chip, the node and what to check
	bb_gpio_open_error_string(-ENOENT, "gpiochip77", msg, sizeof(msg));
	printf("[ message  ] %s\n", msg);
	const std::string m = msg;
	EXPECT_NE(m.find("'gpiochip77'"), std::string::npos) << m;
	EXPECT_NE(m.find("/dev/gpiochip77"), std::string::npos) << m;
	EXPECT_NE(m.find("not found"), std::string::npos) << m;
	EXPECT_NE(m.find("bridgebox probe"), std::string::npos) << m;
	bb_gpio_open_error_string(-ENOENT, "3", msg, sizeof(msg));
	EXPECT_NE(std::string(msg).find("/dev/gpiochip3"), std::string::npos) << msg;
	bb_gpio_open_error_string(-EACCES, "gpiochip0", msg, sizeof(msg));
	EXPECT_NE(std::string(msg).find("permission"), std::string::npos) << msg;
}

TEST(GpiodBackend, NotAGpioChip)
{
	bb_gpio_chip *chip = nullptr;
	// /dev/null is a character device but not a GPIO chip; libgpiod 1.6 says ENOTTY
	EXPECT_EQ(bb_gpio_chip_open(&chip, "/dev/null"), -ENOTTY);
	TempDir d;
	const std::string f = d.path + "/gpiochip5";
	FILE *fp = fopen(f.c_str(), "w");
	ASSERT_NE(fp, nullptr);
	fclose(fp);
	EXPECT_EQ(bb_gpio_chip_open(&chip, f.c_str()), -ENOTTY);
	EXPECT_EQ(bb_gpio_chip_open(&chip, ""), -EINVAL);
	EXPECT_EQ(bb_gpio_chip_open(&chip, nullptr), -EINVAL);
}

TEST(GpiodBackend, ListChipsSkipsWhatIsNotAChip)
{
	// GIVEN a directory with a file named like a chip THEN no chip is listed
	TempDir d;
	FILE *fp = fopen((d.path + "/gpiochip0").c_str(), "w");
	ASSERT_NE(fp, nullptr);
	fclose(fp);
	bb_gpio_chip_info info[4];
	EXPECT_EQ(bb_gpio_list_chips_in(d.path.c_str(), info, 4), 0);
	EXPECT_EQ(bb_gpio_list_chips_in("/nonexistent-dir", info, 4), -ENOENT);
}

TEST(GpiodBackend, ListChipsOfThisMachine)
{
	bb_gpio_chip_info info[16];
	const int n = bb_gpio_list_chips(info, 16);
	ASSERT_GE(n, 0);
	if (!devHasGpioChips()) {
		EXPECT_EQ(n, 0); // CI, containers, QEMU user mode
		return;
	}
	for (int i = 0; i < n && i < 16; i++) {
		printf("[ chip     ] %s [%s] %u lines\n", info[i].name, info[i].label, info[i].num_lines);
		EXPECT_GT(info[i].num_lines, 0u);
	}
}
