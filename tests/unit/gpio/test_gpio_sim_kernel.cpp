// SPDX-License-Identifier: MIT
// Optional: the libgpiod backend against Linux's gpio-sim, made through
// configfs. Needs root, configfs and the gpio-sim module (CONFIG_GPIO_SIM);
// skips with the reason otherwise (always on CI and under QEMU user mode).
#include <bb/gpio.h>
#include <bb/time.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <poll.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

const std::string kConfigfs = "/sys/kernel/config/gpio-sim";

bool writeFile(const std::string &path, const std::string &s)
{
	std::ofstream f(path);
	f << s;
	f.close();
	return !f.fail();
}

std::string readFile(const std::string &path)
{
	std::ifstream f(path);
	std::string s;
	std::getline(f, s);
	return s;
}

class GpioSimKernel : public ::testing::Test {
protected:
	std::string dev_, chip_name_, dev_name_;
	bool live_ = false;

	void SetUp() override
	{
		if (access(kConfigfs.c_str(), F_OK) != 0)
			GTEST_SKIP() << kConfigfs << " not present (needs configfs mounted and "
				     << "`modprobe gpio-sim`, CONFIG_GPIO_SIM)";
		if (geteuid() != 0)
			GTEST_SKIP() << "needs root to create a gpio-sim chip through configfs";
		dev_ = kConfigfs + "/bb-test-" + std::to_string(getpid());
		ASSERT_EQ(mkdir(dev_.c_str(), 0755), 0) << strerror(errno);
		ASSERT_EQ(mkdir((dev_ + "/bank0").c_str(), 0755), 0) << strerror(errno);
		ASSERT_TRUE(writeFile(dev_ + "/bank0/num_lines", "8"));
		ASSERT_TRUE(writeFile(dev_ + "/bank0/label", "bb-sim-test"));
		ASSERT_TRUE(writeFile(dev_ + "/live", "1"));
		live_ = true;
		chip_name_ = readFile(dev_ + "/bank0/chip_name");
		dev_name_ = readFile(dev_ + "/dev_name");
		ASSERT_FALSE(chip_name_.empty());
	}

	void TearDown() override
	{
		if (dev_.empty())
			return;
		if (live_)
			writeFile(dev_ + "/live", "0");
		rmdir((dev_ + "/bank0").c_str());
		rmdir(dev_.c_str());
	}

	std::string lineAttr(int offset, const char *attr) const
	{
		return "/sys/devices/platform/" + dev_name_ + "/" + chip_name_ + "/sim_gpio" +
		       std::to_string(offset) + "/" + attr;
	}
};

} // namespace

TEST_F(GpioSimKernel, OpenByNameAndLabel)
{
	bb_gpio_chip *chip = nullptr;
	ASSERT_EQ(bb_gpio_chip_open(&chip, chip_name_.c_str()), 0);
	bb_gpio_chip_info info;
	bb_gpio_chip_get_info(chip, &info);
	EXPECT_EQ(info.name, chip_name_);
	EXPECT_STREQ(info.label, "bb-sim-test");
	EXPECT_EQ(info.num_lines, 8u);
	EXPECT_STREQ(bb_gpio_chip_backend(chip), "gpiod-v1");
	bb_gpio_chip_close(chip);
	ASSERT_EQ(bb_gpio_chip_open(&chip, "bb-sim-test"), 0);
	bb_gpio_chip_close(chip);
	bb_gpio_chip_info all[64];
	const int n = bb_gpio_list_chips(all, 64);
	bool found = false;
	for (int i = 0; i < n && i < 64; i++)
		found |= chip_name_ == all[i].name;
	EXPECT_TRUE(found);
}

TEST_F(GpioSimKernel, EdgesCarryMonotonicKernelTimestamps)
{
	bb_gpio_chip *chip = nullptr;
	ASSERT_EQ(bb_gpio_chip_open(&chip, chip_name_.c_str()), 0);
	bb_gpio_edge_reader *r = nullptr;
	ASSERT_EQ(bb_gpio_edge_reader_open(&r, chip, 3, BB_GPIO_EDGE_BOTH, "bb-test"), 0);
	const uint64_t before = bb_time_monotonic_ns();
	ASSERT_TRUE(writeFile(lineAttr(3, "pull"), "pull-up"));
	ASSERT_TRUE(writeFile(lineAttr(3, "pull"), "pull-down"));
	bb_gpio_edge ev[4];
	int got = 0;
	for (int tries = 0; tries < 10 && got < 2; tries++) {
		pollfd p = { bb_gpio_edge_reader_fd(r), POLLIN, 0 };
		if (poll(&p, 1, 100) == 1) {
			int n = bb_gpio_edge_reader_read(r, ev + got, 4 - got);
			ASSERT_GE(n, 0);
			got += n;
		}
	}
	const uint64_t after = bb_time_monotonic_ns();
	ASSERT_EQ(got, 2);
	EXPECT_EQ(ev[0].rising, 1);
	EXPECT_EQ(ev[1].rising, 0);
	EXPECT_EQ(ev[0].seq, 1u);
	EXPECT_EQ(ev[1].seq, 2u);
	EXPECT_GE(ev[0].t_mono_ns, before);
	EXPECT_LE(ev[1].t_mono_ns, after);
	EXPECT_LE(ev[0].t_mono_ns, ev[1].t_mono_ns);
	bb_gpio_edge_reader_close(r);
	bb_gpio_chip_close(chip);
}

TEST_F(GpioSimKernel, OutputDrivesTheLine)
{
	bb_gpio_chip *chip = nullptr;
	ASSERT_EQ(bb_gpio_chip_open(&chip, chip_name_.c_str()), 0);
	bb_gpio_line *line = nullptr;
	ASSERT_EQ(bb_gpio_request_output(&line, chip, 5, 0, "bb-test"), 0);
	EXPECT_EQ(readFile(lineAttr(5, "value")), "0");
	ASSERT_EQ(bb_gpio_line_set_value(line, 1, bb_time_monotonic_ns()), 0);
	EXPECT_EQ(readFile(lineAttr(5, "value")), "1");
	bb_gpio_line *again = nullptr;
	EXPECT_EQ(bb_gpio_request_output(&again, chip, 5, 0, "bb-test"), -EBUSY);
	bb_gpio_line_release(line);
	bb_gpio_chip_close(chip);
}
