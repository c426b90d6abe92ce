// SPDX-License-Identifier: MIT
// TDK ICM-42688-P over I2C: the bb_imu_chip ops. Start-up writes are listed
// in the order the datasheet asks for them; every write says why.
#include <bb/icm42688.h>
#include <bb/imu_chip.h>

#include "icm42688_regs.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>

static int wr(const struct bb_imu_dev *d, uint8_t reg, uint8_t val)
{
	return bb_i2c_write_reg(d->bus, d->addr, reg, val);
}

static int rd(const struct bb_imu_dev *d, uint8_t reg, uint8_t *buf, size_t len)
{
	return bb_i2c_read_regs(d->bus, d->addr, reg, buf, len);
}

/* Read-modify-write, so reserved bits keep their reset values. */
static int rmw(const struct bb_imu_dev *d, uint8_t reg, uint8_t clear, uint8_t set)
{
	uint8_t v;
	int ret = rd(d, reg, &v, 1);

	if (ret)
		return ret;
	return wr(d, reg, (uint8_t)((v & ~clear) | set));
}

static int bank(const struct bb_imu_dev *d, uint8_t b)
{
	return wr(d, BB_ICM42688_REG_BANK_SEL, b);
}

/*
 * Anti-alias filter settings, datasheet section 5.3: 3 dB bandwidth ->
 * (AAF_DELT, AAF_DELTSQR, AAF_BITSHIFT). The same table serves gyro and
 * accel. Only the bandwidths up to 997 Hz are useful at ODR <= 1 kHz.
 */
static const struct {
	int hz;
	uint8_t delt;
	uint16_t deltsqr;
	uint8_t bitshift;
} aaf_table[] = {
	{42, 1, 1, 15},    {84, 2, 4, 13},    {126, 3, 9, 12},   {170, 4, 16, 11},  {213, 5, 25, 10},
	{258, 6, 36, 10},  {303, 7, 49, 9},   {348, 8, 64, 9},   {394, 9, 81, 9},   {441, 10, 100, 8},
	{488, 11, 122, 8}, {536, 12, 144, 8}, {585, 13, 170, 8}, {634, 14, 196, 7}, {997, 21, 440, 6},
};

static int aaf_index(int hz)
{
	for (size_t i = 0; i < sizeof(aaf_table) / sizeof(aaf_table[0]); i++)
		if (aaf_table[i].hz == hz)
			return (int)i;
	return -1;
}

static int icm_check_config(const struct bb_imu_config *cfg)
{
	if (icm_odr_code(cfg->odr_hz) < 0 || icm_accel_fs_sel(cfg->accel_range_g) < 0 ||
	    icm_gyro_fs_sel(cfg->gyro_range_dps) < 0)
		return -EINVAL;
	if (cfg->aaf_hz && aaf_index(cfg->aaf_hz) < 0)
		return -EINVAL;
	/* The watermark register counts bytes, 12 bits; keep headroom below full. */
	if (cfg->watermark_samples < 0 || cfg->watermark_samples * BB_ICM42688_FIFO_PACKET3_BYTES > 1024)
		return -EINVAL;
	return 0;
}

static int icm_reset(const struct bb_imu_dev *d)
{
	int ret = bank(d, 0);

	if (ret)
		return ret;
	/* SOFT_RESET_CONFIG: all registers to reset values; 1 ms until usable. */
	return wr(d, BB_ICM42688_REG_DEVICE_CONFIG, ICM_DEVICE_CONFIG_SOFT_RESET);
}

static int set_aaf(const struct bb_imu_dev *d, int hz)
{
	int i = aaf_index(hz), ret;
	uint8_t hi;

	if (i < 0)
		return -EINVAL;
	hi = (uint8_t)((aaf_table[i].bitshift << 4) | (aaf_table[i].deltsqr >> 8));
	ret = bank(d, 1);
	/* Gyro AAF on (the notch filter stays as reset: on). */
	ret = ret ? ret : rmw(d, ICM_REG_B1_GYRO_CONFIG_STATIC2, 0x02, 0);
	ret = ret ? ret : wr(d, ICM_REG_B1_GYRO_CONFIG_STATIC3, aaf_table[i].delt);
	ret = ret ? ret : wr(d, ICM_REG_B1_GYRO_CONFIG_STATIC4, (uint8_t)aaf_table[i].deltsqr);
	ret = ret ? ret : wr(d, ICM_REG_B1_GYRO_CONFIG_STATIC5, hi);
	ret = ret ? ret : bank(d, 2);
	/* Accel AAF on, DELT in bits 6:1. */
	ret = ret ? ret : wr(d, ICM_REG_B2_ACCEL_CONFIG_STATIC2, (uint8_t)(aaf_table[i].delt << 1));
	ret = ret ? ret : wr(d, ICM_REG_B2_ACCEL_CONFIG_STATIC3, (uint8_t)aaf_table[i].deltsqr);
	ret = ret ? ret : wr(d, ICM_REG_B2_ACCEL_CONFIG_STATIC4, hi);
	if (ret)
		return ret;
	return bank(d, 0);
}

static int icm_configure(const struct bb_imu_dev *d, const struct bb_imu_config *cfg, uint64_t *settle_ns)
{
	const int odr = icm_odr_code(cfg->odr_hz);
	const uint16_t wm = (uint16_t)(cfg->watermark_samples * BB_ICM42688_FIFO_PACKET3_BYTES);
	int ret = icm_check_config(cfg);

	if (ret)
		return ret;
	if (cfg->aaf_hz)
		ret = set_aaf(d, cfg->aaf_hz);
	ret = ret ? ret : bank(d, 0);
	/* Ranges and ODR; gyro and accel share the ODR so each record has both. */
	ret = ret ? ret : wr(d, BB_ICM42688_REG_GYRO_CONFIG0, (uint8_t)(icm_gyro_fs_sel(cfg->gyro_range_dps) << 5 | odr));
	ret = ret ? ret : wr(d, BB_ICM42688_REG_ACCEL_CONFIG0, (uint8_t)(icm_accel_fs_sel(cfg->accel_range_g) << 5 | odr));
	/* Big-endian data and count, count in bytes: what decode and fifo_status assume. */
	ret = ret ? ret : rmw(d, ICM_REG_INTF_CONFIG0, ICM_INTF_CONFIG0_COUNT_REC,
			      ICM_INTF_CONFIG0_COUNT_BE | ICM_INTF_CONFIG0_DATA_BE);
	/* ODR timestamps in the FIFO, 1 us resolution, absolute (not delta). */
	ret = ret ? ret : rmw(d, BB_ICM42688_REG_TMST_CONFIG, ICM_TMST_CONFIG_DELTA | ICM_TMST_CONFIG_RES_16US,
			      ICM_TMST_CONFIG_EN);
	/* Packet 3: accel + gyro + temperature + timestamp, 16 bytes. */
	ret = ret ? ret : wr(d, BB_ICM42688_REG_FIFO_CONFIG1,
			     ICM_FIFO_CONFIG1_ACCEL | ICM_FIFO_CONFIG1_GYRO | ICM_FIFO_CONFIG1_TEMP |
				     ICM_FIFO_CONFIG1_WM_GT_TH);
	ret = ret ? ret : wr(d, ICM_REG_FIFO_CONFIG2, (uint8_t)wm);
	ret = ret ? ret : wr(d, ICM_REG_FIFO_CONFIG3, (uint8_t)(wm >> 8));
	/* INT1 push-pull, active high, pulsed: a clean edge for a GPIO line. */
	ret = ret ? ret : wr(d, BB_ICM42688_REG_INT_CONFIG, ICM_INT_CONFIG_INT1_PUSH_PULL | ICM_INT_CONFIG_INT1_ACTIVE_HIGH);
	/* The datasheet requires INT_ASYNC_RESET = 0 for INT1 to work. */
	ret = ret ? ret : rmw(d, ICM_REG_INT_CONFIG1, ICM_INT_CONFIG1_ASYNC_RESET, 0);
	ret = ret ? ret : wr(d, BB_ICM42688_REG_INT_SOURCE0,
			     (cfg->watermark_samples ? ICM_INT_SOURCE0_FIFO_THS : ICM_INT_SOURCE0_DRDY) |
				     ICM_INT_SOURCE0_FIFO_FULL);
	/* Stream mode: the FIFO keeps filling; overflow is detected, not prevented. */
	ret = ret ? ret : wr(d, BB_ICM42688_REG_FIFO_CONFIG, ICM_FIFO_CONFIG_STREAM);
	/* Sensors on in low-noise mode, temperature on. */
	ret = ret ? ret : wr(d, BB_ICM42688_REG_PWR_MGMT0, ICM_PWR_MGMT0_GYRO_LN | ICM_PWR_MGMT0_ACCEL_LN);
	if (ret)
		return ret;
	/* Gyro start-up time is 30 ms typical; data before that is not trusted. */
	*settle_ns = 50000000ull;
	return 0;
}

static int icm_fifo_status(const struct bb_imu_dev *d, size_t *count, int *overflow)
{
	uint8_t b[3];
	/* INT_STATUS, FIFO_COUNTH, FIFO_COUNTL in one read; reading clears INT_STATUS. */
	int ret = rd(d, BB_ICM42688_REG_INT_STATUS, b, sizeof(b));

	if (ret)
		return ret;
	*count = (size_t)b[1] << 8 | b[2];
	*overflow = (b[0] & ICM_INT_STATUS_FIFO_FULL) || *count >= BB_ICM42688_FIFO_BYTES;
	return 0;
}

static int icm_fifo_read(const struct bb_imu_dev *d, uint8_t *buf, size_t len)
{
	/* FIFO_DATA does not auto-increment: one read pops len bytes. */
	return rd(d, BB_ICM42688_REG_FIFO_DATA, buf, len);
}

static int icm_fifo_flush(const struct bb_imu_dev *d)
{
	return wr(d, BB_ICM42688_REG_SIGNAL_PATH_RESET, ICM_SIGNAL_PATH_RESET_FIFO_FLUSH);
}

static int icm_decode(const uint8_t *buf, size_t len, struct bb_imu_raw *out, size_t max, int *desync)
{
	size_t n = 0, off;

	*desync = 0;
	for (off = 0; off + BB_ICM42688_FIFO_PACKET3_BYTES <= len && n < max; off += BB_ICM42688_FIFO_PACKET3_BYTES) {
		struct bb_icm42688_packet p;
		int ret = bb_icm42688_parse_packet(buf + off, &p);

		/* -ERANGE: a sensor was off; the timestamp still counts. */
		if (ret && ret != -ERANGE) {
			*desync = 1;
			return (int)n;
		}
		for (int i = 0; i < 3; i++) {
			out[n].accel[i] = p.accel[i];
			out[n].gyro[i] = p.gyro[i];
		}
		out[n].temp_c = (float)bb_icm42688_temp_c(p.temp);
		out[n].tick = p.timestamp_us;
		out[n].valid = ret == 0;
		n++;
	}
	if (off < len && n < max)
		*desync = 1; /* a partial record: the count was not whole packets */
	return (int)n;
}

/* Self-test, after TDK's reference procedure (see docs/IMU.md). */
#define ST_SAMPLES 32
#define ST_SETTLE_NS 60000000ull
#define ST_SAMPLE_NS 1100000ull /* a little over one 1 kHz period: a fresh sample each read */

static double st_otp(int fs_sel, uint8_t code)
{
	/* Factory ST response in LSB at the test range (TDK's ST_OTP equation). */
	return 2620.0 / (double)(1 << (3 - fs_sel)) * pow(1.01, code - 1);
}

static int st_accumulate(const struct bb_imu_dev *d, int32_t *sum)
{
	uint8_t b[12];
	int ret = rd(d, ICM_REG_ACCEL_DATA_X1, b, sizeof(b));

	if (ret)
		return ret;
	for (int i = 0; i < 6; i++)
		sum[i] += (int16_t)((uint16_t)b[2 * i] << 8 | b[2 * i + 1]);
	return 0;
}

static int st_finish(const struct bb_imu_dev *d, struct bb_imu_self_test *st)
{
	uint8_t g[3], a[3];
	int ret = wr(d, ICM_REG_SELF_TEST_CONFIG, 0);

	ret = ret ? ret : bank(d, 1);
	ret = ret ? ret : rd(d, ICM_REG_B1_XG_ST_DATA, g, 3);
	ret = ret ? ret : bank(d, 2);
	ret = ret ? ret : rd(d, ICM_REG_B2_XA_ST_DATA, a, 3);
	ret = ret ? ret : bank(d, 0);
	if (ret)
		return ret;
	st->axis_pass = 0;
	for (int i = 0; i < 6; i++) {
		const int accel = i < 3;
		const uint8_t code = accel ? a[i] : g[i - 3];
		const double counts = fabs((st->sum[1][i] - st->sum[0][i]) / (double)ST_SAMPLES);
		const double lsb_per_unit = accel ? 8192.0 : 131.072; /* +-4 g, +-250 dps */
		const double otp = code ? st_otp(accel ? 2 : 3, code) : 0;
		int pass;

		st->response[i] = (float)(counts / lsb_per_unit);
		st->ratio[i] = otp > 0 ? (float)(counts / otp) : 0.0f;
		if (otp > 0)
			pass = accel ? st->ratio[i] > 0.5f && st->ratio[i] < 1.5f : st->ratio[i] > 0.5f;
		else /* no factory value: TDK's absolute limits */
			pass = accel ? st->response[i] > 0.05f && st->response[i] < 1.2f : st->response[i] > 60.0f;
		if (pass)
			st->axis_pass |= (uint8_t)(1u << i);
	}
	st->passed = st->axis_pass == 0x3f;
	st->done = 1;
	return 0;
}

static int icm_self_test_step(const struct bb_imu_dev *d, struct bb_imu_self_test *st, uint64_t *wait_ns)
{
	int ret;

	switch (st->step) {
	case 0:
		/* The factory values are for +-250 dps and +-4 g at 1 kHz. */
		ret = bank(d, 0);
		ret = ret ? ret : wr(d, BB_ICM42688_REG_GYRO_CONFIG0, (uint8_t)(3 << 5 | ICM_ODR_1000));
		ret = ret ? ret : wr(d, BB_ICM42688_REG_ACCEL_CONFIG0, (uint8_t)(2 << 5 | ICM_ODR_1000));
		ret = ret ? ret : wr(d, ICM_REG_SELF_TEST_CONFIG, 0);
		ret = ret ? ret : wr(d, BB_ICM42688_REG_PWR_MGMT0, ICM_PWR_MGMT0_GYRO_LN | ICM_PWR_MGMT0_ACCEL_LN);
		if (ret)
			return ret;
		for (int i = 0; i < 6; i++)
			st->sum[0][i] = st->sum[1][i] = 0;
		st->n = 0;
		st->step = 1;
		*wait_ns = ST_SETTLE_NS;
		return 1;
	case 1:
	case 2:
		ret = st_accumulate(d, st->sum[st->step - 1]);
		if (ret)
			return ret;
		if (++st->n < ST_SAMPLES) {
			*wait_ns = ST_SAMPLE_NS;
			return 1;
		}
		st->n = 0;
		if (st->step == 2)
			return st_finish(d, st);
		/* Excite every axis: the electrostatic test force / Coriolis drive. */
		ret = wr(d, ICM_REG_SELF_TEST_CONFIG,
			 ICM_SELF_TEST_ACCEL_POWER | ICM_SELF_TEST_ACCEL_XYZ | ICM_SELF_TEST_GYRO_XYZ);
		if (ret)
			return ret;
		st->step = 2;
		*wait_ns = ST_SETTLE_NS;
		return 1;
	default:
		return -EINVAL;
	}
}

const struct bb_imu_chip bb_imu_chip_icm42688 = {
	.name = "icm42688p",
	.part = "ICM-42688-P",
	.encoding = "bb.icm42688-fifo",
	.who_am_i_reg = BB_ICM42688_REG_WHO_AM_I,
	.who_am_i = BB_ICM42688_WHO_AM_I_VALUE,
	.tick_bits = 16,
	.tick_ns = 1000,
	.fifo_bytes = BB_ICM42688_FIFO_BYTES,
	.record_bytes = BB_ICM42688_FIFO_PACKET3_BYTES,
	.reset_settle_ns = 1000000ull,
	.check_config = icm_check_config,
	.reset = icm_reset,
	.configure = icm_configure,
	.fifo_status = icm_fifo_status,
	.fifo_read = icm_fifo_read,
	.fifo_flush = icm_fifo_flush,
	.self_test_step = icm_self_test_step,
	.decode = icm_decode,
	.accel_lsb_m_s2 = bb_icm42688_accel_lsb_m_s2,
	.gyro_lsb_rad_s = bb_icm42688_gyro_lsb_rad_s,
};
