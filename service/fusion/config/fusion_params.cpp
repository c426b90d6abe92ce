// SPDX-License-Identifier: MIT
// The mapping of bridgebox.yaml's installation and fusion sections onto the
// filter's parameters (bb_fusion_config).
#include <bb/fusion/fusion_params.h>

#include <bb/config/config_types.h>
#include <bb/core/frames.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::fusion {

namespace {

Eigen::Matrix3d rows(const Matrix3Rows &m)
{
	return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
}

Eigen::Vector3d vec3(const std::array<double, 3> &a) { return Eigen::Vector3d(a[0], a[1], a[2]); }

} // namespace

FusionParams fusionParamsFromConfig(const Config &c)
{
	FusionParams p;
	p.R_s_imu = rows(c.installation.imu.R_s_imu);
	p.p_s_si_m = vec3(c.installation.imu.p_s_si_m);
	p.p_s_sa_m = vec3(c.installation.gnss_antenna.p_s_sa_m);
	p.p_s_sl_m = vec3(c.installation.speed_log.p_s_sl_m);
	p.p_s_sR_m = Eigen::Vector3d(c.installation.ship.length_m / 2, 0, c.installation.ship.draft_m);
	p.R_s_c = rows(c.installation.camera.R_s_c);
	p.p_s_sc_m = vec3(c.installation.camera.p_s_sc_m);

	const FusionConfig &f = c.fusion;
	p.imu_enabled = c.sensors.imu.enabled;
	p.noise.accel_white_m_s2_rthz = f.imu.accel_white_m_s2_rthz;
	p.noise.gyro_white_rad_s_rthz = f.imu.gyro_white_rad_s_rthz;
	p.noise.accel_bias_rw_m_s2_rts = f.imu.accel_bias_rw_m_s2_rts;
	p.noise.gyro_bias_rw_rad_s_rts = f.imu.gyro_bias_rw_rad_s_rts;
	p.noise.gnss_error_sigma_m = f.gnss.error_sigma_m;
	p.noise.gnss_error_vertical_sigma_m = f.gnss.error_vertical_sigma_m;
	p.noise.gnss_error_correlation_s = f.gnss.error_correlation_s;
	p.accel_bias_sigma_m_s2 = f.imu.accel_bias_sigma_m_s2;
	p.gyro_bias_sigma_rad_s = f.imu.gyro_bias_sigma_rad_s;
	p.imu_timeout_s = f.imu.timeout_ms / 1000.0;

	p.gnss_uere_m = f.gnss.uere_m;
	p.gnss_velocity_sigma_m_s = f.gnss.velocity_sigma_m_s;
	p.gnss_gate_sigma = f.gnss.gate_sigma;
	p.gnss_timeout_s = f.gnss.timeout_s;
	p.gnss_reset_after_s = f.gnss.reset_after_s;
	p.gnss_freeze_s = f.gnss.freeze_s;
	p.gnss_accept_dead_reckoning = f.gnss.accept_dead_reckoning;
	p.gnss_consistency_window_s = f.gnss.consistency_window_s;
	p.gnss_consistency_threshold = f.gnss.consistency_threshold;
	p.gnss_consistency_recover_s = f.gnss.consistency_recover_s;
	p.gnss_consistency_hold_max_s = f.gnss.consistency_hold_max_s;

	p.heading_sigma_rad = deg2rad(f.heading.sigma_deg);
	for (size_t i = 0; i < c.sensors.serial.size(); i++) {
		if (c.sensors.serial[i].heading_sigma_deg > 0)
			p.heading_sigma_by_source[(uint16_t)i] = deg2rad(c.sensors.serial[i].heading_sigma_deg);
	}
	p.attitude_sigma_rad = deg2rad(f.attitude.sigma_deg);
	for (size_t i = 0; i < c.sensors.serial.size(); i++) {
		if (c.sensors.serial[i].attitude_sigma_deg > 0)
			p.attitude_sigma_by_source[(uint16_t)i] = deg2rad(c.sensors.serial[i].attitude_sigma_deg);
	}
	p.attitude_gate_sigma = f.attitude.gate_sigma;
	p.attitude_interval_s = f.attitude.interval_s;
	p.attitude_correlation_s = f.attitude.correlation_s;
	p.attitude_timeout_s = f.attitude.timeout_s;
	p.camera.enabled = f.camera.enabled;
	p.camera.mount_sigma_rad = deg2rad(f.camera.mount_sigma_deg);
	p.camera.mount_rw_rad_rts = deg2rad(f.camera.mount_rw_deg_rth) / 60.0; // per root hour -> per root second
	p.camera.gate_sigma = f.camera.gate_sigma;
	p.camera.mark_interval_s = f.camera.mark_interval_s;
	p.camera.horizon_interval_s = f.camera.horizon_interval_s;
	p.heading_gate_sigma = f.heading.gate_sigma;
	p.heading_timeout_s = f.heading.timeout_s;
	p.heading_freeze_s = f.heading.freeze_s;
	p.magnetic_variation_rad = deg2rad(f.heading.magnetic_variation_deg);
	for (const DeviationEntry &d : f.heading.deviation_table)
		p.deviation_table_rad.emplace_back(deg2rad(d.heading_deg), deg2rad(d.deviation_deg));
	std::sort(p.deviation_table_rad.begin(), p.deviation_table_rad.end());
	p.rot_sigma_rad_s = deg2rad(f.heading.rot_sigma_deg_s);

	p.water_speed_sigma_m_s = f.water.speed_sigma_m_s;
	p.water_lateral_sigma_m_s = f.water.lateral_sigma_m_s;
	p.water_gate_sigma = f.water.gate_sigma;
	p.current_sigma_m_s = f.water.current_sigma_m_s;
	p.noise.current_rw_m_s_rts = f.water.current_rw_m_s_rts;

	p.delay_horizon_s = f.delay_horizon_ms / 1000.0;
	p.delay_horizon_max_s = f.delay_horizon_max_ms / 1000.0;
	p.imu_less_tilt_sigma_rad = deg2rad(f.imu_less_tilt_sigma_deg);
	return p;
}

} // namespace bb::fusion
