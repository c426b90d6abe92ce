// SPDX-License-Identifier: MIT
// Start-up sequence, wrong chip, config validation, probe, self-test (the
// probe on real hardware is test_imu_probe_hw.cpp).
#include "imu_harness.h"

#include "icm42688_regs.h"

#include <bb/icm42688.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <string>

using bb::test::Harness;

TEST(ImuStartup, ProgramsTheChipAndStreams)
{
	// GIVEN a chip on the bus, 200 Hz, +-4 g, +-500 dps, 258 Hz AAF, watermark 4
	Harness h;
	h.params.cfg.aaf_hz = 258;
	h.params.cfg.watermark_samples = 4;
	// WHEN the driver starts
	ASSERT_TRUE(h.start());
	// THEN it reset the chip once, waited for the reset (no NACKs) and
	// programmed packet 3 stream mode with timestamps
	EXPECT_EQ(h.model.resets, 1u);
	EXPECT_EQ(h.model.reset_nacks, 0u);
	const icm_model &m = h.model;
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_GYRO_CONFIG0), 2 << 5 | ICM_ODR_200);
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_ACCEL_CONFIG0), 2 << 5 | ICM_ODR_200);
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_FIFO_CONFIG), ICM_FIFO_CONFIG_STREAM);
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_FIFO_CONFIG1) & 0x07, 0x07);
	const uint8_t tmst = icm_model_reg(&m, 0, BB_ICM42688_REG_TMST_CONFIG);
	EXPECT_TRUE(tmst & ICM_TMST_CONFIG_EN);
	EXPECT_FALSE(tmst & (ICM_TMST_CONFIG_DELTA | ICM_TMST_CONFIG_RES_16US));
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_INT_SOURCE0), ICM_INT_SOURCE0_FIFO_THS | ICM_INT_SOURCE0_FIFO_FULL);
	EXPECT_EQ(icm_model_reg(&m, 0, ICM_REG_FIFO_CONFIG2), 64);
	EXPECT_EQ(icm_model_reg(&m, 0, ICM_REG_INT_CONFIG1) & ICM_INT_CONFIG1_ASYNC_RESET, 0);
	EXPECT_EQ(icm_model_reg(&m, 1, ICM_REG_B1_GYRO_CONFIG_STATIC3), 6);
	EXPECT_EQ(icm_model_reg(&m, 1, ICM_REG_B1_GYRO_CONFIG_STATIC4), 36);
	EXPECT_EQ(icm_model_reg(&m, 1, ICM_REG_B1_GYRO_CONFIG_STATIC5), 10 << 4);
	EXPECT_EQ(icm_model_reg(&m, 2, ICM_REG_B2_ACCEL_CONFIG_STATIC2), 6 << 1);
	EXPECT_EQ(icm_model_reg(&m, 0, BB_ICM42688_REG_BANK_SEL), 0);
	// AND samples arrive at 200 Hz
	h.runUntil(h.t_ns + 1000000000ull, 20000000ull);
	EXPECT_NEAR((double)h.samples.size(), 200, 6);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	EXPECT_STREQ(bb_imu_state_name(bb_imu_get_state(h.imu)), "OK");
}

TEST(ImuStartup, NoBusAccessDuringWaits)
{
	// GIVEN a started driver
	Harness h;
	ASSERT_TRUE(h.open() == 0);
	h.pollAt(1000000000ull); // WHO_AM_I + reset
	const uint64_t xfers = h.model.xfers;
	// WHEN polled again before the reset has settled
	h.pollAt(1000000000ull + 500000ull);
	// THEN it does not touch the bus
	EXPECT_EQ(h.model.xfers, xfers);
	EXPECT_EQ(bb_imu_next_poll_ns(h.imu), 1000000000ull + 1000000ull);
}

TEST(ImuStartup, WrongChipNamesBusAddressAndValue)
{
	// GIVEN a chip that answers 0x12
	Harness h;
	h.model.who_am_i = 0x12;
	ASSERT_EQ(h.open(), 0);
	// WHEN the driver starts
	int ret = h.pollAt(1000000000ull);
	// THEN -ENODEV, FAILED, and the message says where and what
	EXPECT_EQ(ret, -ENODEV);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_FAILED);
	EXPECT_STREQ(bb_imu_get_last_error(h.imu), "model-i2c addr 0x68: WHO_AM_I 0x12, expected 0x47 (ICM-42688-P)");
	EXPECT_EQ(h.model.resets, 0u); // never touched the unknown chip
	// AND when the right chip appears it recovers
	h.model.who_am_i = -1;
	h.runUntil(h.t_ns + 2000000000ull, 20000000ull);
	EXPECT_EQ(bb_imu_get_state(h.imu), BB_IMU_OK);
	EXPECT_GT(h.samples.size(), 100u);
}

TEST(ImuStartup, RejectsConfigsTheChipCannotDo)
{
	Harness h;
	bb_imu *imu = nullptr;
	const int bad[][3] = {{300, 4, 500}, {200, 3, 500}, {200, 4, 300}, {200, 32, 2000}};
	for (const auto &b : bad) {
		bb_imu_params p;
		bb_imu_params_default(&p);
		p.cfg.odr_hz = b[0];
		p.cfg.accel_range_g = b[1];
		p.cfg.gyro_range_dps = b[2];
		EXPECT_EQ(bb_imu_open(&imu, &h.bus, 0x68, &bb_imu_chip_icm42688, &p), -EINVAL) << b[0] << " " << b[1];
	}
	const int good[][3] = {{100, 2, 125}, {500, 8, 1000}, {1000, 16, 2000}, {200, 4, 250}};
	for (const auto &g : good) {
		bb_imu_params p;
		bb_imu_params_default(&p);
		p.cfg.odr_hz = g[0];
		p.cfg.accel_range_g = g[1];
		p.cfg.gyro_range_dps = g[2];
		ASSERT_EQ(bb_imu_open(&imu, &h.bus, 0x68, &bb_imu_chip_icm42688, &p), 0);
		bb_imu_close(imu);
	}
}

TEST(ImuProbe, FindsTheChipOnABus)
{
	Harness h;
	bb_imu_probe_result r;
	EXPECT_EQ(bb_imu_probe_bus(&h.bus, 0x68, &r), 0);
	ASSERT_NE(r.chip, nullptr);
	EXPECT_STREQ(r.chip->name, "icm42688p");
	EXPECT_EQ(r.who_am_i, 0x47);
	// Nothing at 0x69: the model NACKs
	EXPECT_EQ(bb_imu_probe_bus(&h.bus, 0x69, &r), -ENXIO);
	EXPECT_EQ(r.chip, nullptr);
	// Something else at 0x68
	h.model.who_am_i = 0x6c;
	EXPECT_EQ(bb_imu_probe_bus(&h.bus, 0x68, &r), -ENODEV);
	EXPECT_EQ(r.who_am_i, 0x6c);
	EXPECT_NE(std::string(r.msg).find("WHO_AM_I 0x6c"), std::string::npos) << r.msg;
}

TEST(ImuProbe, MissingBusDeviceIsEnoent)
{
	bb_imu_probe_result r;
	EXPECT_EQ(bb_imu_probe("/dev/i2c-does-not-exist", 0x68, &r), -ENOENT);
	EXPECT_EQ(r.err, -ENOENT);
}

TEST(ImuSelfTest, PassesOnAHealthyChip)
{
	// GIVEN a chip whose self-test response equals the factory value
	Harness h;
	h.params.cfg.self_test = 1;
	// WHEN it starts with the self-test requested
	ASSERT_TRUE(h.start());
	const bb_imu_self_test *st = bb_imu_get_self_test(h.imu);
	// THEN the test ran, every axis passed with a ratio of about 1
	ASSERT_TRUE(st->done);
	EXPECT_TRUE(st->passed);
	EXPECT_EQ(st->axis_pass, 0x3f);
	for (int i = 0; i < 6; i++)
		EXPECT_NEAR(st->ratio[i], 1.0, 0.02) << i;
	// AND the chip was reset again and configured as asked (not the ST ranges)
	EXPECT_EQ(h.model.resets, 2u);
	EXPECT_EQ(icm_model_reg(&h.model, 0, BB_ICM42688_REG_GYRO_CONFIG0), 2 << 5 | ICM_ODR_200);
	EXPECT_EQ(icm_model_reg(&h.model, 0, ICM_REG_SELF_TEST_CONFIG), 0);
}

TEST(ImuSelfTest, FailsOnAWeakChip)
{
	// GIVEN a chip whose self-test response is 30 % of the factory value
	Harness h;
	h.model.st_scale = 0.3;
	h.params.cfg.self_test = 1;
	ASSERT_TRUE(h.start()); // still runs: the service decides what a failed self-test means
	const bb_imu_self_test *st = bb_imu_get_self_test(h.imu);
	ASSERT_TRUE(st->done);
	EXPECT_FALSE(st->passed);
	EXPECT_EQ(st->axis_pass, 0);
	EXPECT_NE(std::string(bb_imu_get_last_error(h.imu)).find("self-test failed"), std::string::npos);
}
