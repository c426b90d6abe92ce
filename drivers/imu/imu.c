// SPDX-License-Identifier: MIT
// The IMU driver state machine: start-up, FIFO bursts, overflow and bus
// error recovery. Clock-free: the caller passes t_now_ns to every poll and
// waits are "not before" times (docs/IMU.md has the state diagram).
#include <bb/err.h>
#include <bb/imu.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum phase {
	PH_PROBE,      /* read WHO_AM_I */
	PH_RESET_WAIT, /* soft reset issued; no bus access until not_before */
	PH_SELF_TEST,  /* self-test steps */
	PH_CONFIGURE,  /* program the chip */
	PH_SETTLE,     /* sensors starting; flush the FIFO when done */
	PH_RUN,        /* FIFO bursts */
};

struct bb_imu {
	const struct bb_i2c_bus *bus;
	const struct bb_imu_chip *chip;
	struct bb_imu_dev dev;
	struct bb_imu_params p;
	enum phase phase;
	enum bb_imu_state state;
	uint64_t not_before_ns;
	uint32_t consecutive;      /* failed transfers in a row */
	uint64_t t_first_fail_ns;  /* first of them */
	uint64_t t_last_data_ns;   /* last non-empty FIFO while running */
	uint64_t t_edge_ns;
	int self_test_done;
	struct bb_imu_self_test st;
	struct bb_imu_timestamper ts;
	struct bb_imu_counters cnt;
	char err[160];
	uint8_t buf[BB_IMU_MAX_BURST_BYTES];
};

void bb_imu_params_default(struct bb_imu_params *p)
{
	memset(p, 0, sizeof(*p));
	p->cfg.odr_hz = 200;
	p->cfg.accel_range_g = 4;
	p->cfg.gyro_range_dps = 500;
	p->max_read_bytes = BB_IMU_MAX_BURST_BYTES;
	p->backoff_min_ns = 1000000ull;
	p->backoff_max_ns = 100000000ull;
	p->reinit_after = 3;
	p->fail_timeout_ns = 2000000000ull;
	p->failed_retry_ns = 1000000000ull;
	p->no_data_timeout_ns = 500000000ull;
}

int bb_imu_open(struct bb_imu **out, const struct bb_i2c_bus *bus, uint8_t addr, const struct bb_imu_chip *chip,
		const struct bb_imu_params *p)
{
	struct bb_imu *imu;
	int ret;

	if (!out || !bus || !chip || !p || addr > 0x7f || !p->max_read_bytes ||
	    p->max_read_bytes > BB_IMU_MAX_BURST_BYTES || !p->reinit_after)
		return -EINVAL;
	imu = calloc(1, sizeof(*imu));
	if (!imu)
		return -ENOMEM;
	imu->bus = bus;
	imu->chip = chip;
	imu->dev.bus = bus;
	imu->dev.addr = addr;
	imu->p = *p;
	imu->phase = PH_PROBE;
	imu->state = BB_IMU_REINIT;
	ret = bb_imu_timestamper_init(&imu->ts, chip, &p->cfg, p->latency_ns, p->source);
	if (ret) {
		free(imu);
		return ret;
	}
	*out = imu;
	return 0;
}

void bb_imu_close(struct bb_imu *imu)
{
	free(imu);
}

static void set_err(struct bb_imu *imu, const char *what, int err)
{
	snprintf(imu->err, sizeof(imu->err), "%s addr 0x%02x: %s: %s", imu->bus->name, imu->dev.addr, what,
		 bb_strerror(err));
}

/*
 * A transfer failed. Retry the same step with exponential backoff; after
 * reinit_after failures in a row re-run start-up (a chip that browned out
 * has lost its configuration); failing for fail_timeout_ns is FAILED, which
 * keeps retrying start-up every failed_retry_ns so a bus that comes back
 * recovers without a restart of the service.
 */
static int on_error(struct bb_imu *imu, uint64_t t, const char *what, int err)
{
	uint64_t backoff = imu->p.backoff_min_ns;

	imu->cnt.xfer_errors++;
	if (err == -ENXIO || err == -EREMOTEIO)
		imu->cnt.nacks++;
	else if (err == -ETIMEDOUT)
		imu->cnt.timeouts++;
	else
		imu->cnt.io_errors++;
	set_err(imu, what, err);
	if (imu->consecutive++ == 0 && !imu->t_first_fail_ns)
		imu->t_first_fail_ns = t;
	for (uint32_t i = 1; i < imu->consecutive && backoff < imu->p.backoff_max_ns; i++)
		backoff *= 2;
	if (backoff > imu->p.backoff_max_ns)
		backoff = imu->p.backoff_max_ns;

	if (t - imu->t_first_fail_ns >= imu->p.fail_timeout_ns) {
		if (imu->state != BB_IMU_FAILED)
			imu->cnt.failures++;
		imu->state = BB_IMU_FAILED;
		imu->phase = PH_PROBE;
		backoff = imu->p.failed_retry_ns;
	} else if (imu->consecutive >= imu->p.reinit_after) {
		if (imu->phase != PH_PROBE || imu->state != BB_IMU_REINIT)
			imu->cnt.reinits++;
		if (imu->state != BB_IMU_FAILED)
			imu->state = BB_IMU_REINIT;
		imu->phase = PH_PROBE;
	} else if (imu->state == BB_IMU_OK) {
		imu->state = BB_IMU_RETRYING;
	}
	imu->cnt.retries++;
	imu->not_before_ns = t + backoff;
	return err;
}

static void on_success(struct bb_imu *imu)
{
	imu->consecutive = 0;
	imu->t_first_fail_ns = 0;
}

/* Soft reset, then wait for the chip to come back before the next step. */
static int start_reset(struct bb_imu *imu, uint64_t t)
{
	int ret = imu->chip->reset(&imu->dev);

	if (ret)
		return on_error(imu, t, "soft reset", ret);
	imu->phase = PH_RESET_WAIT;
	imu->not_before_ns = t + imu->chip->reset_settle_ns;
	return 0;
}

static int step_probe(struct bb_imu *imu, uint64_t t)
{
	uint8_t id;
	int ret = bb_i2c_read_regs(imu->bus, imu->dev.addr, imu->chip->who_am_i_reg, &id, 1);

	if (ret)
		return on_error(imu, t, "WHO_AM_I", ret);
	on_success(imu);
	if (id != imu->chip->who_am_i) {
		/* Not a bus glitch: the wrong part or a wrong address. Slow retries only. */
		snprintf(imu->err, sizeof(imu->err), "%s addr 0x%02x: WHO_AM_I 0x%02x, expected 0x%02x (%s)",
			 imu->bus->name, imu->dev.addr, id, imu->chip->who_am_i, imu->chip->part);
		if (imu->state != BB_IMU_FAILED)
			imu->cnt.failures++;
		imu->state = BB_IMU_FAILED;
		imu->not_before_ns = t + imu->p.failed_retry_ns;
		return -ENODEV;
	}
	return start_reset(imu, t);
}

static int step_self_test(struct bb_imu *imu, uint64_t t)
{
	uint64_t wait = 0;
	int ret = imu->chip->self_test_step(&imu->dev, &imu->st, &wait);

	if (ret < 0)
		return on_error(imu, t, "self-test", ret);
	on_success(imu);
	if (ret > 0) {
		imu->not_before_ns = t + wait;
		return 0;
	}
	imu->self_test_done = 1;
	if (!imu->st.passed)
		snprintf(imu->err, sizeof(imu->err), "%s addr 0x%02x: %s self-test failed (axes 0x%02x of 0x3f passed)",
			 imu->bus->name, imu->dev.addr, imu->chip->part, imu->st.axis_pass);
	/* Reset again: the self-test left its own ranges and ODR behind. */
	return start_reset(imu, t);
}

static int step_configure(struct bb_imu *imu, uint64_t t)
{
	uint64_t settle = 0;
	int ret = imu->chip->configure(&imu->dev, &imu->p.cfg, &settle);

	if (ret)
		return on_error(imu, t, "configure", ret);
	on_success(imu);
	imu->phase = PH_SETTLE;
	imu->not_before_ns = t + settle;
	return 0;
}

static int flush(struct bb_imu *imu, uint64_t t)
{
	int ret = imu->chip->fifo_flush(&imu->dev);

	if (ret)
		return on_error(imu, t, "FIFO flush", ret);
	imu->cnt.flushes++;
	return 0;
}

static int step_settle(struct bb_imu *imu, uint64_t t)
{
	/* Drop what the sensors produced while starting up. */
	int ret = flush(imu, t);

	if (ret)
		return ret;
	on_success(imu);
	imu->phase = PH_RUN;
	imu->state = BB_IMU_OK;
	imu->t_last_data_ns = t;
	return 0;
}

static void add_ts_stats(struct bb_imu *imu, const struct bb_imu_ts_stats *before)
{
	const struct bb_imu_ts_stats *s = &imu->ts.stats;

	imu->cnt.samples_lost += s->samples_lost - before->samples_lost;
	imu->cnt.samples_invalid += s->samples_invalid - before->samples_invalid;
	imu->cnt.samples_dropped += s->samples_dropped - before->samples_dropped;
	imu->cnt.desyncs += s->desyncs - before->desyncs;
	imu->cnt.time_steps = imu->ts.clock.steps;
}

static int step_run(struct bb_imu *imu, uint64_t t, struct bb_imu_sample *out, size_t max,
		    struct bb_imu_burst *raw_out)
{
	const size_t rec = imu->chip->record_bytes;
	struct bb_imu_ts_stats before = imu->ts.stats;
	size_t count = 0, len;
	int overflow = 0, ret, n;
	uint64_t edge = imu->t_edge_ns;

	imu->t_edge_ns = 0;
	ret = imu->chip->fifo_status(&imu->dev, &count, &overflow);
	if (ret)
		return on_error(imu, t, "FIFO status", ret);
	on_success(imu);
	if (imu->state == BB_IMU_RETRYING)
		imu->state = BB_IMU_OK;
	if (overflow) {
		/*
		 * Stream mode overwrote old records while we were not reading:
		 * the record boundaries are no longer trusted. Flush; the
		 * timestamp gap on the next burst counts the samples lost.
		 */
		imu->cnt.overflows++;
		return flush(imu, t);
	}
	if (count % rec) {
		imu->cnt.desyncs++;
		return flush(imu, t);
	}
	if (count == 0) {
		if (t - imu->t_last_data_ns > imu->p.no_data_timeout_ns) {
			/* A chip that reset itself (brown-out) answers but streams nothing. */
			imu->cnt.no_data++;
			imu->consecutive = imu->p.reinit_after - 1;
			imu->t_first_fail_ns = t;
			return on_error(imu, t, "no FIFO data", -ETIMEDOUT);
		}
		return 0;
	}
	imu->t_last_data_ns = t;
	len = count;
	if (len > imu->p.max_read_bytes)
		len = imu->p.max_read_bytes;
	if (len > max * rec)
		len = max * rec;
	len -= len % rec;
	if (len == 0)
		return -EINVAL;
	ret = imu->chip->fifo_read(&imu->dev, imu->buf, len);
	if (ret)
		return on_error(imu, t, "FIFO read", ret);
	imu->cnt.bursts++;
	if (raw_out) {
		raw_out->t_read_ns = t;
		raw_out->len = len;
		memcpy(raw_out->bytes, imu->buf, len);
	}
	n = bb_imu_timestamper_feed(&imu->ts, imu->buf, len, t, edge, out, max);
	if (n < 0)
		return n;
	add_ts_stats(imu, &before);
	imu->cnt.samples += (uint64_t)n;
	if (imu->ts.last_desync) {
		ret = flush(imu, t);
		if (ret)
			return ret;
	}
	return n;
}

int bb_imu_poll(struct bb_imu *imu, uint64_t t_now_ns, struct bb_imu_sample *out, size_t max,
		struct bb_imu_burst *raw_out)
{
	if (!imu || (!out && max))
		return -EINVAL;
	if (raw_out)
		raw_out->len = 0;
	if (t_now_ns < imu->not_before_ns)
		return 0;
	switch (imu->phase) {
	case PH_PROBE:
		return step_probe(imu, t_now_ns);
	case PH_RESET_WAIT:
		if (imu->p.cfg.self_test && !imu->self_test_done && imu->chip->self_test_step) {
			memset(&imu->st, 0, sizeof(imu->st));
			imu->phase = PH_SELF_TEST;
			return step_self_test(imu, t_now_ns);
		}
		imu->phase = PH_CONFIGURE;
		return step_configure(imu, t_now_ns);
	case PH_SELF_TEST:
		return step_self_test(imu, t_now_ns);
	case PH_CONFIGURE:
		return step_configure(imu, t_now_ns);
	case PH_SETTLE:
		return step_settle(imu, t_now_ns);
	case PH_RUN:
		return step_run(imu, t_now_ns, out, max, raw_out);
	}
	return -EINVAL;
}

void bb_imu_set_edge(struct bb_imu *imu, uint64_t t_edge_ns)
{
	imu->t_edge_ns = t_edge_ns;
}

uint64_t bb_imu_next_poll_ns(const struct bb_imu *imu)
{
	return imu->not_before_ns;
}

enum bb_imu_state bb_imu_get_state(const struct bb_imu *imu)
{
	return imu->state;
}

const char *bb_imu_state_name(enum bb_imu_state s)
{
	switch (s) {
	case BB_IMU_OK:
		return "OK";
	case BB_IMU_RETRYING:
		return "RETRYING";
	case BB_IMU_REINIT:
		return "REINIT";
	case BB_IMU_FAILED:
		return "FAILED";
	}
	return "?";
}

const struct bb_imu_counters *bb_imu_get_counters(const struct bb_imu *imu)
{
	return &imu->cnt;
}

const char *bb_imu_get_last_error(const struct bb_imu *imu)
{
	return imu->err;
}

const struct bb_imu_self_test *bb_imu_get_self_test(const struct bb_imu *imu)
{
	return &imu->st;
}

const struct bb_imu_timestamper *bb_imu_get_timestamper(const struct bb_imu *imu)
{
	return &imu->ts;
}
