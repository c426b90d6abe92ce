// SPDX-License-Identifier: MIT
// How `record` and `run` drive the IMU driver: its parameters from the
// configuration, and the dithered poll schedule (10 ms + 0..5 ms: a read
// period in step with the samples would hide the chip clock's phase from
// the timestamper, docs/IMU.md).
#pragma once

#include <bb/config/config_types.h>
#include <bb/imu.h>

#include <cstdint>

namespace bb::live {

bb_imu_params imuParamsFromConfig(const ImuConfig &c);

class ImuPollSchedule
{
public:
	explicit ImuPollSchedule(uint64_t seed = 0x9e3779b97f4a7c15ULL) : state_(seed) {}
	// When to poll next after a poll at now_ns.
	uint64_t next(const bb_imu *imu, uint64_t now_ns);

private:
	uint64_t state_;
};

} // namespace bb::live
