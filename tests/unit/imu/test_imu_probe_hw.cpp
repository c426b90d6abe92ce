// SPDX-License-Identifier: MIT
// The probe on the box's real I2C bus (label hil). On its own executable:
// it skips wherever there is no /dev/i2c-1, and a skip makes CTest report
// the whole executable as skipped (bb_gtest_main), which would hide the
// model-based start-up tests that ran and passed.
#include <bb/imu.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <unistd.h>

TEST(ImuProbe, RealBusIfPresent)
{
	// Hardware: only meaningful on the box; elsewhere there is no /dev/i2c-1.
	if (access("/dev/i2c-1", R_OK | W_OK) != 0)
		GTEST_SKIP() << "no accessible /dev/i2c-1 (no I2C hardware here)";
	bb_imu_probe_result r;
	int ret = bb_imu_probe("/dev/i2c-1", 0x68, &r);
	std::printf("%s\n", r.msg);
	EXPECT_TRUE(ret == 0 || ret == -ENXIO || ret == -EREMOTEIO || ret == -ENODEV) << ret;
}
