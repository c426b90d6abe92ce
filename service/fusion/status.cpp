// SPDX-License-Identifier: MIT
// Status and integrity: the mode and the reasons the banner shows, from the
// time stamps and flags the inputs and updates keep (docs/FUSION.md, 4-5).
#include <bb/fusion/fusion.h>

#include "fusion_util.h"

#include <algorithm>
#include <utility>

namespace bb::fusion {

double Fusion::headingTimeout() const
{
	// The sensor's own rate: a 1 Hz compass is not "lost" after 1 s.
	return std::max(p_.heading_timeout_s, 2.5 * heading_interval_s_);
}

void Fusion::updateStatus(uint64_t t)
{
	uint32_t r = 0;
	if (imu_less_)
		r |= kReasonNoImu;
	else if (!aligned_)
		r |= kReasonAligning;
	if (last_imu_gap_ns_ && sec(t, last_imu_gap_ns_) < 1.0)
		r |= kReasonImuGap;
	const bool gnss_old = last_gnss_fused_ns_ == 0 || sec(t, last_gnss_fused_ns_) > p_.gnss_timeout_s;
	const double heading_timeout_s = headingTimeout();
	const bool heading_old = last_heading_fused_ns_ == 0 || sec(t, last_heading_fused_ns_) > heading_timeout_s;
	if (gnss_suspect_since_ns_)
		r |= kReasonGnssSuspect;
	else if (gnss_frozen_)
		r |= kReasonGnssFrozen;
	else if (gnss_rejected_since_ns_ && sec(t, gnss_rejected_since_ns_) > 1.0)
		r |= kReasonGnssRejected;
	else if (gnss_old)
		r |= kReasonNoGnss;
	if (gnss_old && last_gnss_late_ns_ && sec(t, last_gnss_late_ns_) <= p_.gnss_timeout_s)
		r |= kReasonGnssLate; // fixes come, but too late to fuse: not a fix
	if (heading_frozen_)
		r |= kReasonHeadingFrozen;
	else if (heading_rejected_since_ns_ && sec(t, heading_rejected_since_ns_) > 1.0)
		r |= kReasonHeadingRejected;
	else if (heading_old)
		r |= kReasonNoHeading;
	status_.reasons = r;

	if (imu_less_) {
		const bool pos_ok = il_have_pos_ && sec(t, il_pos_t_ns_) <= p_.gnss_timeout_s;
		const bool hdg_ok = il_have_heading_ && sec(t, il_heading_t_ns_) <= heading_timeout_s;
		status_.mode = pos_ok && hdg_ok ? FusionMode::kDegraded
			       : (il_have_pos_ || il_have_heading_) ? FusionMode::kFailed : FusionMode::kInitialising;
	} else if (!aligned_) {
		status_.mode = FusionMode::kInitialising;
	} else {
		status_.mode = r == 0 ? FusionMode::kAligned : FusionMode::kDegraded;
	}
}

} // namespace bb::fusion
