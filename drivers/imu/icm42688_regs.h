/* SPDX-License-Identifier: MIT */
/*
 * ICM-42688-P register bits the driver programs (DS-000347 rev 1.6,
 * sections 14-17). Addresses shared with the simulator are in
 * bb/icm42688.h; these are private to the driver and the test model.
 */
#ifndef BB_ICM42688_REGS_H
#define BB_ICM42688_REGS_H

/* Bank 0 */
#define ICM_DEVICE_CONFIG_SOFT_RESET 0x01
#define ICM_REG_INT_CONFIG1 0x64
#define ICM_INT_CONFIG1_ASYNC_RESET 0x10 /* must be 0 for INT1 to work */
#define ICM_REG_INTF_CONFIG0 0x4c
#define ICM_INTF_CONFIG0_COUNT_BE 0x40   /* FIFO_COUNT big-endian (reset value) */
#define ICM_INTF_CONFIG0_DATA_BE 0x20    /* sensor data big-endian (reset value) */
#define ICM_INTF_CONFIG0_COUNT_REC 0x10  /* FIFO_COUNT in records; we want bytes */
#define ICM_REG_ACCEL_DATA_X1 0x1f       /* accel XYZ then gyro XYZ, 12 bytes BE */
#define ICM_REG_FIFO_CONFIG2 0x60        /* watermark [7:0] */
#define ICM_REG_FIFO_CONFIG3 0x61        /* watermark [11:8] */
#define ICM_REG_SELF_TEST_CONFIG 0x70

#define ICM_INT_STATUS_FIFO_FULL 0x02
#define ICM_INT_STATUS_FIFO_THS 0x04
#define ICM_INT_STATUS_DATA_RDY 0x08
#define ICM_INT_STATUS_RESET_DONE 0x10

#define ICM_SIGNAL_PATH_RESET_FIFO_FLUSH 0x02

#define ICM_PWR_MGMT0_GYRO_LN 0x0c
#define ICM_PWR_MGMT0_ACCEL_LN 0x03

#define ICM_FIFO_CONFIG_STREAM 0x40      /* FIFO_MODE = stream-to-FIFO */

#define ICM_FIFO_CONFIG1_ACCEL 0x01
#define ICM_FIFO_CONFIG1_GYRO 0x02
#define ICM_FIFO_CONFIG1_TEMP 0x04
#define ICM_FIFO_CONFIG1_WM_GT_TH 0x20

#define ICM_TMST_CONFIG_EN 0x01
#define ICM_TMST_CONFIG_DELTA 0x04
#define ICM_TMST_CONFIG_RES_16US 0x08

#define ICM_INT_CONFIG_INT1_PUSH_PULL 0x02
#define ICM_INT_CONFIG_INT1_ACTIVE_HIGH 0x01

#define ICM_INT_SOURCE0_FIFO_FULL 0x02
#define ICM_INT_SOURCE0_FIFO_THS 0x04
#define ICM_INT_SOURCE0_DRDY 0x08

#define ICM_SELF_TEST_ACCEL_POWER 0x40
#define ICM_SELF_TEST_ACCEL_XYZ 0x38
#define ICM_SELF_TEST_GYRO_XYZ 0x07

/* ODR codes of GYRO_CONFIG0/ACCEL_CONFIG0 [3:0] */
#define ICM_ODR_1000 0x06
#define ICM_ODR_200 0x07
#define ICM_ODR_100 0x08
#define ICM_ODR_500 0x0f

/* Bank 1: gyro anti-alias filter, gyro self-test factory data */
#define ICM_REG_B1_GYRO_CONFIG_STATIC2 0x0b /* bit 1 AAF_DIS, bit 0 NF_DIS */
#define ICM_REG_B1_GYRO_CONFIG_STATIC3 0x0c /* [5:0] AAF_DELT */
#define ICM_REG_B1_GYRO_CONFIG_STATIC4 0x0d /* AAF_DELTSQR[7:0] */
#define ICM_REG_B1_GYRO_CONFIG_STATIC5 0x0e /* [7:4] AAF_BITSHIFT, [3:0] AAF_DELTSQR[11:8] */
#define ICM_REG_B1_XG_ST_DATA 0x5f          /* X, Y, Z */

/* Bank 2: accel anti-alias filter, accel self-test factory data */
#define ICM_REG_B2_ACCEL_CONFIG_STATIC2 0x03 /* [6:1] AAF_DELT, bit 0 AAF_DIS */
#define ICM_REG_B2_ACCEL_CONFIG_STATIC3 0x04 /* AAF_DELTSQR[7:0] */
#define ICM_REG_B2_ACCEL_CONFIG_STATIC4 0x05 /* [7:4] AAF_BITSHIFT, [3:0] AAF_DELTSQR[11:8] */
#define ICM_REG_B2_XA_ST_DATA 0x3b           /* X, Y, Z */

/* Gyro FS_SEL code for a range (2000 dps = 0 ... 125 dps = 4); -1 if none. */
static inline int icm_gyro_fs_sel(int dps)
{
	switch (dps) {
	case 2000: return 0;
	case 1000: return 1;
	case 500: return 2;
	case 250: return 3;
	case 125: return 4;
	default: return -1;
	}
}

/* Accel FS_SEL code for a range (16 g = 0 ... 2 g = 3); -1 if none. */
static inline int icm_accel_fs_sel(int g)
{
	switch (g) {
	case 16: return 0;
	case 8: return 1;
	case 4: return 2;
	case 2: return 3;
	default: return -1;
	}
}

static inline int icm_odr_code(int hz)
{
	switch (hz) {
	case 1000: return ICM_ODR_1000;
	case 500: return ICM_ODR_500;
	case 200: return ICM_ODR_200;
	case 100: return ICM_ODR_100;
	default: return -1;
	}
}

#endif /* BB_ICM42688_REGS_H */
