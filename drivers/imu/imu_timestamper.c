// SPDX-License-Identifier: MIT
// Raw FIFO burst -> timestamped SI samples: the chip's decode(), the chip
// clock mapping (imu_clock.c) and the scale factors. Pure, so the live
// driver and replay produce identical samples from identical bytes.
#include <bb/imu_timestamper.h>

#include <errno.h>
#include <math.h>
#include <string.h>

int bb_imu_timestamper_init(struct bb_imu_timestamper *ts, const struct bb_imu_chip *chip,
			    const struct bb_imu_config *cfg, int64_t latency_ns, uint16_t source)
{
	struct bb_imu_clock_params cp;
	double period_ticks;

	if (!ts || !chip || !cfg || cfg->odr_hz <= 0 || chip->check_config(cfg))
		return -EINVAL;
	memset(ts, 0, sizeof(*ts));
	ts->chip = chip;
	ts->cfg = *cfg;
	ts->accel_lsb_m_s2 = chip->accel_lsb_m_s2(cfg->accel_range_g);
	ts->gyro_lsb_rad_s = chip->gyro_lsb_rad_s(cfg->gyro_range_dps);
	ts->latency_ns = latency_ns;
	ts->source = source;
	period_ticks = 1e9 / cfg->odr_hz / chip->tick_ns;
	bb_imu_clock_params_default(&cp, chip->tick_ns, chip->tick_bits, (uint32_t)lround(period_ticks));
	bb_imu_clock_init(&ts->clock, &cp);
	return 0;
}

static int clipped(int16_t v)
{
	return v >= 32767 || v <= -32767;
}

int bb_imu_timestamper_feed(struct bb_imu_timestamper *ts, const uint8_t *bytes, size_t len, uint64_t t_read_ns,
			    uint64_t t_edge_ns, struct bb_imu_sample *out, size_t max)
{
	struct bb_imu_raw raw[BB_IMU_MAX_BURST_SAMPLES];
	uint32_t ticks[BB_IMU_MAX_BURST_SAMPLES], lost[BB_IMU_MAX_BURST_SAMPLES];
	uint64_t t[BB_IMU_MAX_BURST_SAMPLES];
	int desync = 0, n, good, emitted = 0, settled;
	const int64_t t_obs = t_edge_ns ? (int64_t)t_edge_ns : (int64_t)t_read_ns - ts->latency_ns;

	n = ts->chip->decode(bytes, len, raw, BB_IMU_MAX_BURST_SAMPLES, &desync);
	if (n < 0)
		return n;
	if ((size_t)n > max)
		return -ENOSPC;
	ts->stats.bursts++;
	ts->last_desync = desync;
	ts->stats.desyncs += (uint64_t)desync;
	if (n == 0)
		return 0;
	for (int i = 0; i < n; i++)
		ticks[i] = raw[i].tick;
	good = bb_imu_clock_burst(&ts->clock, ticks, (size_t)n, t_obs, t, lost);
	if (good < 0)
		return good;
	settled = bb_imu_clock_settled(&ts->clock);
	if (good < n) {
		/* Timestamps went backwards: the rest of the burst is not trusted. */
		ts->last_desync = 1;
		if (!desync)
			ts->stats.desyncs++;
		ts->stats.samples_dropped += (uint64_t)(n - good);
	}
	for (int i = 0; i < good; i++) {
		struct bb_imu_sample *s = &out[emitted];
		uint16_t flags = BB_SAMPLE_VALID | (settled ? 0 : BB_SAMPLE_TIME_EST);

		ts->seq += lost[i];
		ts->stats.samples_lost += lost[i];
		if (!raw[i].valid) {
			ts->seq++;
			ts->stats.samples_invalid++;
			continue;
		}
		memset(s, 0, sizeof(*s));
		s->hdr.t_meas_ns = t[i];
		s->hdr.t_rx_ns = t_read_ns;
		s->hdr.seq = ts->seq++;
		s->hdr.source = ts->source;
		for (int a = 0; a < 3; a++) {
			s->accel_m_s2[a] = (float)(raw[i].accel[a] * ts->accel_lsb_m_s2);
			s->gyro_rad_s[a] = (float)(raw[i].gyro[a] * ts->gyro_lsb_rad_s);
			if (clipped(raw[i].accel[a]) || clipped(raw[i].gyro[a]))
				flags |= BB_SAMPLE_CLIPPED;
		}
		s->temp_c = raw[i].temp_c;
		if (ts->replay)
			flags |= BB_SAMPLE_REPLAY;
		s->hdr.flags = flags;
		emitted++;
	}
	ts->stats.samples += (uint64_t)emitted;
	return emitted;
}
