// SPDX-License-Identifier: MIT
// ICM-42688-P register-level model (see icm42688_model.h).
#include "icm42688_model.h"

#include <bb/icm42688.h>

#include "icm42688_regs.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MODEL_ADDR 0x68
#define PI 3.14159265358979323846
#define G 9.80665

static void defaults(struct icm_model *m)
{
	memset(m->regs, 0, sizeof(m->regs));
	m->regs[0][BB_ICM42688_REG_INT_STATUS] = ICM_INT_STATUS_RESET_DONE;
	m->regs[0][ICM_REG_INTF_CONFIG0] = 0x30;
	m->regs[0][BB_ICM42688_REG_GYRO_CONFIG0] = 0x06;
	m->regs[0][BB_ICM42688_REG_ACCEL_CONFIG0] = 0x06;
	m->regs[0][BB_ICM42688_REG_TMST_CONFIG] = 0x23;
	m->regs[0][ICM_REG_INT_CONFIG1] = 0x10;
	m->regs[0][BB_ICM42688_REG_INT_SOURCE0] = 0x10;
	m->regs[0][BB_ICM42688_REG_WHO_AM_I] = BB_ICM42688_WHO_AM_I_VALUE;
	m->regs[1][ICM_REG_B1_GYRO_CONFIG_STATIC2] = 0xa0;
	m->regs[1][ICM_REG_B1_GYRO_CONFIG_STATIC3] = 0x0d;
	m->regs[1][ICM_REG_B1_GYRO_CONFIG_STATIC4] = 0xaa;
	m->regs[1][ICM_REG_B1_GYRO_CONFIG_STATIC5] = 0x80;
	/* Factory self-test codes (OTP; survive reset). */
	m->regs[1][ICM_REG_B1_XG_ST_DATA + 0] = 100;
	m->regs[1][ICM_REG_B1_XG_ST_DATA + 1] = 101;
	m->regs[1][ICM_REG_B1_XG_ST_DATA + 2] = 99;
	m->regs[2][ICM_REG_B2_ACCEL_CONFIG_STATIC2] = 0x30;
	m->regs[2][ICM_REG_B2_ACCEL_CONFIG_STATIC3] = 0x40;
	m->regs[2][ICM_REG_B2_ACCEL_CONFIG_STATIC4] = 0x62;
	m->regs[2][ICM_REG_B2_XA_ST_DATA + 0] = 90;
	m->regs[2][ICM_REG_B2_XA_ST_DATA + 1] = 91;
	m->regs[2][ICM_REG_B2_XA_ST_DATA + 2] = 92;
	m->fifo_head = m->fifo_len = 0;
	m->sampling = 0;
}

void icm_model_init(struct icm_model *m, double ppm, icm_model_motion_fn motion, void *ctx)
{
	memset(m, 0, sizeof(*m));
	m->ppm = ppm;
	m->chip_offset_ns = 123456789ull; /* the chip counter is not the monotonic clock */
	m->motion = motion;
	m->motion_ctx = ctx;
	m->temp_c = 31.0;
	m->st_scale = 1.0;
	m->nack_err = -ENXIO;
	m->who_am_i = -1;
	defaults(m);
}

void icm_model_free(struct icm_model *m)
{
	free(m->truth);
	m->truth = NULL;
	m->ntruth = m->cap = 0;
}

uint8_t icm_model_reg(const struct icm_model *m, int b, uint8_t reg)
{
	return m->regs[b][reg];
}

static double chip_ns(const struct icm_model *m, uint64_t t_ns)
{
	return (double)m->chip_offset_ns + (double)t_ns * (1.0 + m->ppm * 1e-6);
}

static uint64_t period_chip_ns(const struct icm_model *m)
{
	switch (m->regs[0][BB_ICM42688_REG_GYRO_CONFIG0] & 0x0f) {
	case ICM_ODR_1000: return 1000000;
	case ICM_ODR_500: return 2000000;
	case ICM_ODR_200: return 5000000;
	case ICM_ODR_100: return 10000000;
	default: return 1000000; /* other codes: not used by the tests, run at 1 kHz */
	}
}

static int16_t quantise(double v, double lsb)
{
	double c = nearbyint(v / lsb);

	if (c > 32767)
		c = 32767;
	if (c < -32767)
		c = -32767;
	return (int16_t)c;
}

static void put_be16(uint8_t *p, int16_t v)
{
	p[0] = (uint8_t)((uint16_t)v >> 8);
	p[1] = (uint8_t)v;
}

static void fifo_push(struct icm_model *m, const uint8_t *pkt, size_t truth_idx)
{
	if (m->fifo_len + BB_ICM42688_FIFO_PACKET3_BYTES > sizeof(m->fifo)) {
		/* Stream mode: the oldest record is overwritten. */
		m->truth[m->fifo_idx[(m->fifo_head / 16) % 128]].in_fifo = 0;
		m->fifo_head = (m->fifo_head + 16) % sizeof(m->fifo);
		m->fifo_len -= 16;
		m->overflow_drops++;
		m->regs[0][BB_ICM42688_REG_INT_STATUS] |= ICM_INT_STATUS_FIFO_FULL;
	}
	for (size_t i = 0; i < BB_ICM42688_FIFO_PACKET3_BYTES; i++)
		m->fifo[(m->fifo_head + m->fifo_len + i) % sizeof(m->fifo)] = pkt[i];
	m->fifo_idx[((m->fifo_head + m->fifo_len) / 16) % 128] = truth_idx;
	m->fifo_len += 16;
	m->truth[truth_idx].in_fifo = 1;
}

static void make_sample(struct icm_model *m, uint64_t t_ns, double chip_t_ns)
{
	const uint8_t *r = m->regs[0];
	const double gyro_fs_dps = 2000.0 / (1 << (r[BB_ICM42688_REG_GYRO_CONFIG0] >> 5));
	const double accel_fs_g = 16.0 / (1 << (r[BB_ICM42688_REG_ACCEL_CONFIG0] >> 5 & 3));
	const double lsb_g = gyro_fs_dps / 32768.0 * PI / 180.0, lsb_a = accel_fs_g / 32768.0 * G;
	const uint8_t stc = r[ICM_REG_SELF_TEST_CONFIG];
	double a[3] = {0, 0, 0}, w[3] = {0, 0, 0};
	struct icm_model_truth *tr;
	int16_t ca[3], cg[3];
	uint8_t pkt[16];

	if (m->motion)
		m->motion(m->motion_ctx, t_ns, a, w);
	if (m->ntruth == m->cap) {
		m->cap = m->cap ? 2 * m->cap : 4096;
		m->truth = realloc(m->truth, m->cap * sizeof(*m->truth));
	}
	tr = &m->truth[m->ntruth];
	memset(tr, 0, sizeof(*tr));
	tr->t_ns = t_ns;
	tr->tick = (uint16_t)((uint64_t)(chip_t_ns / 1000.0) & 0xffff);
	for (int i = 0; i < 3; i++) {
		double av = a[i], wv = w[i];

		tr->accel_m_s2[i] = a[i];
		tr->gyro_rad_s[i] = w[i];
		/* Self-test: the factory response (2620 LSB at 250 dps x 1.01^(code-1)). */
		if (stc & (ICM_SELF_TEST_ACCEL_POWER) && stc & (0x08 << i))
			av += m->st_scale * 1310.0 * pow(1.01, m->regs[2][ICM_REG_B2_XA_ST_DATA + i] - 1) / 8192.0 * G;
		if (stc & (0x01 << i))
			wv += m->st_scale * 2620.0 * pow(1.01, m->regs[1][ICM_REG_B1_XG_ST_DATA + i] - 1) / 131.072 * PI / 180.0;
		ca[i] = quantise(av, lsb_a);
		cg[i] = quantise(wv, lsb_g);
		put_be16(&m->regs[0][ICM_REG_ACCEL_DATA_X1 + 2 * i], ca[i]);
		put_be16(&m->regs[0][ICM_REG_ACCEL_DATA_X1 + 6 + 2 * i], cg[i]);
	}
	m->regs[0][BB_ICM42688_REG_INT_STATUS] |= ICM_INT_STATUS_DATA_RDY;
	m->ntruth++;
	if ((r[BB_ICM42688_REG_FIFO_CONFIG] & 0xc0) != ICM_FIFO_CONFIG_STREAM ||
	    (r[BB_ICM42688_REG_FIFO_CONFIG1] & 0x03) != 0x03)
		return;
	pkt[0] = BB_ICM42688_FIFO_HEADER_PACKET3;
	for (int i = 0; i < 3; i++) {
		put_be16(pkt + 1 + 2 * i, ca[i]);
		put_be16(pkt + 7 + 2 * i, cg[i]);
	}
	pkt[13] = (uint8_t)(int8_t)lround((m->temp_c - 25.0) * 2.07);
	put_be16(pkt + 14, (int16_t)((r[BB_ICM42688_REG_TMST_CONFIG] & ICM_TMST_CONFIG_EN) ? tr->tick : 0));
	fifo_push(m, pkt, m->ntruth - 1);
	if (m->fifo_len >= ((size_t)(r[ICM_REG_FIFO_CONFIG3] & 0x0f) << 8 | r[ICM_REG_FIFO_CONFIG2]))
		m->regs[0][BB_ICM42688_REG_INT_STATUS] |= ICM_INT_STATUS_FIFO_THS;
}

void icm_model_advance(struct icm_model *m, uint64_t t_ns)
{
	const double now = chip_ns(m, t_ns);

	if (t_ns < m->t_ns)
		return;
	while (m->sampling && (double)m->next_sample_chip_ns <= now) {
		const double c = (double)m->next_sample_chip_ns;
		const uint64_t ts = (uint64_t)llround((c - (double)m->chip_offset_ns) / (1.0 + m->ppm * 1e-6));

		make_sample(m, ts, c);
		m->next_sample_chip_ns += period_chip_ns(m);
	}
	m->t_ns = t_ns;
}

static void write_reg(struct icm_model *m, int bank, uint8_t reg, uint8_t v)
{
	if (reg == BB_ICM42688_REG_BANK_SEL) {
		m->regs[0][reg] = v & 7;
		return;
	}
	if (bank != 0) {
		/* The ST data registers are OTP: writes are ignored. */
		if ((bank == 1 && reg >= ICM_REG_B1_XG_ST_DATA && reg < ICM_REG_B1_XG_ST_DATA + 3) ||
		    (bank == 2 && reg >= ICM_REG_B2_XA_ST_DATA && reg < ICM_REG_B2_XA_ST_DATA + 3))
			return;
		if (bank < 5)
			m->regs[bank][reg] = v;
		return;
	}
	switch (reg) {
	case BB_ICM42688_REG_DEVICE_CONFIG:
		if (v & ICM_DEVICE_CONFIG_SOFT_RESET) {
			uint8_t g[3], a[3];

			memcpy(g, &m->regs[1][ICM_REG_B1_XG_ST_DATA], 3);
			memcpy(a, &m->regs[2][ICM_REG_B2_XA_ST_DATA], 3);
			defaults(m);
			memcpy(&m->regs[1][ICM_REG_B1_XG_ST_DATA], g, 3);
			memcpy(&m->regs[2][ICM_REG_B2_XA_ST_DATA], a, 3);
			m->reset_until_ns = m->t_ns + 1000000;
			m->resets++;
		}
		return;
	case BB_ICM42688_REG_SIGNAL_PATH_RESET:
		if (v & ICM_SIGNAL_PATH_RESET_FIFO_FLUSH) {
			m->fifo_head = m->fifo_len = 0;
			m->flushes++;
			m->ntruth_at_flush = m->ntruth;
		}
		return;
	case BB_ICM42688_REG_PWR_MGMT0: {
		const int on = (v & 0x0f) == (ICM_PWR_MGMT0_GYRO_LN | ICM_PWR_MGMT0_ACCEL_LN);

		if (on && !m->sampling)
			m->next_sample_chip_ns = (uint64_t)chip_ns(m, m->t_ns) + period_chip_ns(m);
		m->sampling = on;
		m->regs[0][reg] = v;
		return;
	}
	case BB_ICM42688_REG_WHO_AM_I:
	case BB_ICM42688_REG_INT_STATUS:
	case BB_ICM42688_REG_FIFO_COUNTH:
	case BB_ICM42688_REG_FIFO_COUNTH + 1:
	case BB_ICM42688_REG_FIFO_DATA:
		return; /* read-only */
	default:
		m->regs[0][reg] = v;
	}
}

static uint8_t read_reg(struct icm_model *m, int bank, uint8_t reg)
{
	const uint8_t *r = m->regs[0];

	if (reg == BB_ICM42688_REG_BANK_SEL)
		return r[reg];
	if (bank != 0)
		return m->regs[bank][reg];
	switch (reg) {
	case BB_ICM42688_REG_WHO_AM_I:
		return m->who_am_i >= 0 ? (uint8_t)m->who_am_i : BB_ICM42688_WHO_AM_I_VALUE;
	case BB_ICM42688_REG_INT_STATUS: {
		const uint8_t v = r[reg];

		m->regs[0][reg] = 0; /* clear on read */
		return v;
	}
	case BB_ICM42688_REG_FIFO_COUNTH:
	case BB_ICM42688_REG_FIFO_COUNTH + 1: {
		size_t n = m->fifo_len;
		const int be = r[ICM_REG_INTF_CONFIG0] & ICM_INTF_CONFIG0_COUNT_BE;

		if (r[ICM_REG_INTF_CONFIG0] & ICM_INTF_CONFIG0_COUNT_REC)
			n /= 16;
		if ((reg == BB_ICM42688_REG_FIFO_COUNTH) == !!be)
			return (uint8_t)(n >> 8);
		return (uint8_t)n;
	}
	case BB_ICM42688_REG_FIFO_DATA: {
		uint8_t v;

		if (!m->fifo_len)
			return 0xff; /* empty marker */
		v = m->fifo[m->fifo_head];
		m->fifo_head = (m->fifo_head + 1) % sizeof(m->fifo);
		m->fifo_len--;
		return v;
	}
	default:
		return r[reg];
	}
}

static int model_xfer(void *ctx, uint8_t addr, const uint8_t *wr, size_t wr_len, uint8_t *rd, size_t rd_len)
{
	struct icm_model *m = ctx;
	uint8_t reg;

	m->xfers++;
	if (m->stuck)
		return -ETIMEDOUT;
	if (addr != MODEL_ADDR)
		return -ENXIO;
	if (m->nack_next > 0) {
		m->nack_next--;
		m->nacks_injected++;
		return m->nack_err;
	}
	if (m->t_ns < m->reset_until_ns) {
		m->reset_nacks++; /* the driver did not wait for the reset */
		return -ENXIO;
	}
	if (wr_len < 1)
		return -EINVAL; /* the driver always sends a register address */
	reg = wr[0];
	for (size_t i = 1; i < wr_len; i++)
		write_reg(m, m->regs[0][BB_ICM42688_REG_BANK_SEL], (uint8_t)(reg + i - 1), wr[i]);
	for (size_t i = 0; i < rd_len; i++) {
		const int bank = m->regs[0][BB_ICM42688_REG_BANK_SEL];

		rd[i] = read_reg(m, bank, reg);
		if (!(bank == 0 && reg == BB_ICM42688_REG_FIFO_DATA))
			reg++; /* auto-increment, except FIFO_DATA */
	}
	return 0;
}

static const struct bb_i2c_bus_ops model_ops = {
	.xfer = model_xfer,
	.close = NULL,
};

void icm_model_bus(struct icm_model *m, struct bb_i2c_bus *bus)
{
	memset(bus, 0, sizeof(*bus));
	bus->ops = &model_ops;
	bus->ctx = m;
	strcpy(bus->name, "model-i2c");
}
