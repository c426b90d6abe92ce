// SPDX-License-Identifier: MIT
// Everything the filter needs to know about the installation and its sensors,
// as plain values. bb_fusion never reads the configuration:
// fusionParamsFromConfig() (bb_fusion_config, <bb/fusion/fusion_params.h>)
// fills this from bridgebox.yaml; tests and benchmarks build it directly.
#pragma once

#include <bb/fusion/error_state.h>

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace bb::fusion {

// Camera aiding (camera_update.cpp, docs/FUSION.md "The camera as a
// sensor"): the horizon's roll and pitch and the bearings of charted marks
// the vision module associated, as measurements with gates, and the
// camera's mounting as three more states.
struct CameraAidingParams {
	bool enabled = false;
	double mount_sigma_rad = 0.035;     // the installer's calibration, 1-sigma per axis (2 degrees)
	double mount_rw_rad_rts = 1e-6;     // how the bracket settles (random walk)
	double gate_sigma = 4.0;
	double mark_interval_s = 0.5;       // at most one frame's marks per interval: a detector's errors last frames
	double horizon_interval_s = 0.5;    // the same for the horizon (waves)
	double horizon_sigma_floor_rad = 0.0005;
	double mark_sigma_floor_rad = 0.0003;
};

struct FusionParams {
	// Installation (frame s: forward-left-up, from the aft perpendicular at the keel).
	Eigen::Matrix3d R_s_imu = Eigen::Matrix3d::Identity();
	Eigen::Vector3d p_s_si_m = Eigen::Vector3d::Zero();   // IMU
	Eigen::Vector3d p_s_sa_m = Eigen::Vector3d::Zero();   // GNSS antenna
	Eigen::Matrix3d R_s_c = Eigen::Matrix3d::Identity();  // camera axes into s
	Eigen::Vector3d p_s_sc_m = Eigen::Vector3d::Zero();   // camera optical centre

	// IMU error model; the initial bias uncertainty (1-sigma).
	bool imu_enabled = true;
	ProcessNoise noise;
	double accel_bias_sigma_m_s2 = 0.05;
	double gyro_bias_sigma_rad_s = 0.005;
	double imu_timeout_s = 0.5;        // no sample for this long: IMU lost
	double imu_gap_s = 0.05;           // a longer interval is counted as a gap
	double imu_bridge_s = 5.0;         // gaps up to this long are integrated across, longer ones re-align
	double align_s = 1.0;              // accelerometer levelling window

	// GNSS.
	double gnss_uere_m = 3.0;          // sigma = HDOP * UERE when there is no GST
	double gnss_velocity_sigma_m_s = 0.1;
	double gnss_gate_sigma = 5.0;
	double gnss_timeout_s = 3.0;
	double gnss_reset_after_s = 10.0;  // rejected this long: reset position to GNSS
	double gnss_freeze_s = 3.0;        // identical fixes this long while moving: frozen
	double gnss_consistency_window_s = 30.0;   // the coasts' longest age; 0: no check
	double gnss_consistency_threshold = 30.0;  // NIS (4 dof) of a fix against a coast that makes GNSS suspect
	double gnss_consistency_recover_s = 10.0;  // suspect until the fixes agree this long
	double gnss_consistency_hold_max_s = 300.0; // or this long, then reset to them, as uncertain as they disagree
	bool gnss_accept_dead_reckoning = false;

	// Heading.
	double heading_sigma_rad = 0.0087; // default per source; see heading_sigma_by_source
	std::map<uint16_t, double> heading_sigma_by_source;
	double heading_gate_sigma = 3.0;
	double heading_timeout_s = 1.0;    // or 2.5 intervals of a slower sensor
	double heading_freeze_s = 2.0;     // identical readings this long while turning: frozen
	double magnetic_variation_rad = 0; // used when the sentence carries none
	std::vector<std::pair<double, double>> deviation_table_rad; // (magnetic heading, deviation)
	double rot_sigma_rad_s = 0.0035;   // of a ROT reading (0.2 deg/s), gated with heading_gate_sigma

	// Speed log (VHW) and the water current (water_update.cpp).
	Eigen::Vector3d p_s_sl_m = Eigen::Vector3d::Zero();   // speed log transducer
	Eigen::Vector3d p_s_sR_m = Eigen::Vector3d::Zero();   // midship on the waterline: where the hull slips least
	double water_speed_sigma_m_s = 0.05;  // of a longitudinal reading
	double water_lateral_sigma_m_s = 0;   // of the pseudo-measurement "no speed across the heading"; 0: none
	double water_gate_sigma = 5.0;
	double current_sigma_m_s = 1.0;       // initial, per horizontal axis

	// Timing.
	double delay_horizon_s = 0.4;      // the least the filter runs behind the newest IMU sample
	double delay_horizon_max_s = 3.0;  // the most: a measurement older than this is late
	double imu_less_tilt_sigma_rad = 0.035; // roll/pitch 1-sigma reported without an IMU or motion sensor

	// Roll and pitch from the ship's motion sensor (attitude_update.cpp).
	double attitude_sigma_rad = 0.0035;     // default per source; see attitude_sigma_by_source
	std::map<uint16_t, double> attitude_sigma_by_source;
	double attitude_gate_sigma = 5.0;
	double attitude_interval_s = 1.0;       // with an IMU: at most one reading fused per interval
	double attitude_correlation_s = 60.0;   // how long the sensor's error lasts
	double attitude_timeout_s = 0.5;        // without an IMU: how long a reading stands for roll and pitch
	CameraAidingParams camera;
};

// Deviation for a magnetic sensor heading: linear interpolation in a table
// sorted by heading, periodic over 360 degrees; 0 for an empty table.
double deviationFromTable(const std::vector<std::pair<double, double>> &table_rad, double heading_rad);

} // namespace bb::fusion
