// SPDX-License-Identifier: MIT
#include <bb/live/imu_polling.h>

#include <bb/time.h>

#include <algorithm>

namespace bb::live {

bb_imu_params imuParamsFromConfig(const ImuConfig &c)
{
	bb_imu_params p;
	bb_imu_params_default(&p);
	p.cfg.odr_hz = c.odr_hz;
	p.cfg.accel_range_g = c.accel_range_g;
	p.cfg.gyro_range_dps = c.gyro_range_dps;
	p.fail_timeout_ns = (uint64_t)c.failed_after_ms * BB_NS_PER_MS;
	return p;
}

uint64_t ImuPollSchedule::next(const bb_imu *imu, uint64_t now_ns)
{
	state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL; // LCG: any spread will do
	const uint64_t late = (state_ >> 33) % (5 * BB_NS_PER_MS);
	return std::max<uint64_t>(bb_imu_next_poll_ns(imu), now_ns + 10 * BB_NS_PER_MS + late);
}

} // namespace bb::live
