// SPDX-License-Identifier: MIT
// Keys of `fusion`: the filter's noise model, gates, time-outs and timing.
// Defaults are for the ICM-42688-P (datasheet noise densities) and a
// single-frequency GNSS receiver; PX4's EKF2 defaults for the gates.
#include "bind.h"

namespace bb::cfg {

void bindFusionImuNoise(Binder &b, FusionImuNoise &c)
{
	b.key("accel_white_m_s2_rthz", c.accel_white_m_s2_rthz).def(6.9e-4).range(1e-7, 1).unit("m/s^2/rtHz")
		.doc("Accelerometer white noise as a root-PSD (ICM-42688-P: 70 ug/rtHz = 6.9e-4).");
	b.key("gyro_white_rad_s_rthz", c.gyro_white_rad_s_rthz).def(4.9e-5).range(1e-8, 0.1).unit("rad/s/rtHz")
		.doc("Gyro white noise as a root-PSD (ICM-42688-P: 0.0028 deg/s/rtHz = 4.9e-5).");
	b.key("accel_bias_rw_m_s2_rts", c.accel_bias_rw_m_s2_rts).def(1e-4).range(0, 1).unit("m/s^2/rts")
		.doc("Accelerometer bias random walk (root-PSD of the bias rate).");
	b.key("gyro_bias_rw_rad_s_rts", c.gyro_bias_rw_rad_s_rts).def(1e-5).range(0, 0.1).unit("rad/s/rts")
		.doc("Gyro bias random walk (root-PSD of the bias rate).");
	b.key("accel_bias_sigma_m_s2", c.accel_bias_sigma_m_s2).def(0.05).range(0, 10).unit("m/s^2")
		.doc("1-sigma of the accelerometer turn-on bias (initial uncertainty).");
	b.key("gyro_bias_sigma_rad_s", c.gyro_bias_sigma_rad_s).def(0.005).range(0, 1).unit("rad/s")
		.doc("1-sigma of the gyro turn-on bias (initial uncertainty).");
	b.key("timeout_ms", c.timeout_ms).def(500).range(20, 10000).unit("ms")
		.doc("No IMU sample for this long: the IMU is lost, the box falls back to GNSS and heading only and "
		     "aligns again when samples return.");
}

void bindFusionGnss(Binder &b, FusionGnss &c)
{
	b.key("uere_m", c.uere_m).def(3.0).range(0.01, 100).unit("m")
		.doc("User equivalent range error: horizontal 1-sigma = HDOP * uere_m when the receiver sends no GST.");
	b.key("velocity_sigma_m_s", c.velocity_sigma_m_s).def(0.1).range(0.001, 10).unit("m/s")
		.doc("1-sigma of the velocity over ground (north, east) from RMC/VTG.");
	b.key("error_sigma_m", c.error_sigma_m).def(2.0).range(0, 100).unit("m")
		.doc("1-sigma of the slowly varying part of the receiver's position error, modelled as a state; the "
		     "rest of the reported sigma is taken as white noise. Per horizontal axis.");
	b.key("error_vertical_sigma_m", c.error_vertical_sigma_m).def(3.0).range(0, 200).unit("m")
		.doc("The same for the vertical error.");
	b.key("error_correlation_s", c.error_correlation_s).def(60).range(1, 3600).unit("s")
		.doc("Correlation time of that error (first-order Gauss-Markov).");
	b.key("gate_sigma", c.gate_sigma).def(5.0).range(1, 100)
		.doc("Innovation gate: a fix further than this many standard deviations from the prediction is "
		     "rejected and counted (PX4 EKF2_GPS_P_GATE: 5).");
	b.key("timeout_s", c.timeout_s).def(3.0).range(0.2, 600).unit("s").doc("No fix fused for this long: NO GNSS.");
	b.key("reset_after_s", c.reset_after_s).def(10.0).range(1, 600).unit("s")
		.doc("Fixes rejected for this long: the receiver is believed and the position reset to it.");
	b.key("freeze_s", c.freeze_s).def(3.0).range(0.5, 600).unit("s")
		.doc("The same position repeated this long while moving: GNSS FROZEN, the fixes are rejected.");
	b.key("accept_dead_reckoning", c.accept_dead_reckoning).def(false)
		.doc("Fuse fixes of quality 6 (dead reckoning) and 7 (manual).");
	b.key("consistency_window_s", c.consistency_window_s).def(30).range(0, 600).unit("s")
		.doc("Spoofing and slow receiver faults: each fix is also tested against the inertial motion alone "
		     "over the last half to whole of this window (free-inertial coasts of the filter); 0 turns the "
		     "check off.");
	b.key("consistency_threshold", c.consistency_threshold).def(30).range(5, 1000)
		.doc("Normalised squared distance (4 degrees of freedom: horizontal position and velocity) of a fix "
		     "from the coast above which GNSS is SUSPECT: the filter takes the coast's state and fuses no "
		     "fix until they agree again. 30: a false alarm once in 200,000 fixes of a consistent filter.");
	b.key("consistency_recover_s", c.consistency_recover_s).def(10).range(0, 600).unit("s")
		.doc("Suspect GNSS is fused again after its fixes have agreed with the inertial solution ("
		     "each inside its 99.9 % region) for this long.");
	b.key("consistency_hold_max_s", c.consistency_hold_max_s).def(300).range(1, 86400).unit("s")
		.doc("Suspect for this long, the receiver is believed after all (an offset it keeps): the position is "
		     "reset to it, with the disagreement in its covariance.");
}

void bindDeviationEntry(Binder &b, DeviationEntry &c)
{
	b.key("heading_deg", c.heading_deg).required().range(0, 360).unit("deg").doc("Compass (sensor) heading.");
	b.key("deviation_deg", c.deviation_deg).required().range(-90, 90).unit("deg")
		.doc("Deviation at that heading, east positive (true = sensor + deviation + variation).");
}

void bindFusionHeading(Binder &b, FusionHeading &c)
{
	b.key("sigma_deg", c.sigma_deg).def(0.5).range(0.001, 30).unit("deg")
		.doc("1-sigma of a heading reading, for ports without their own heading_sigma_deg.");
	b.key("gate_sigma", c.gate_sigma).def(3.0).range(1, 100)
		.doc("Innovation gate in standard deviations (PX4 EKF2_HDG_GATE: 2.6).");
	b.key("timeout_s", c.timeout_s).def(1.0).range(0.2, 600).unit("s")
		.doc("No heading fused for this long (or for 2.5 of the sensor's own intervals, if longer): "
		     "HEADING LOST.");
	b.key("freeze_s", c.freeze_s).def(2.0).range(0.2, 600).unit("s")
		.doc("The same reading repeated this long while the gyros say the ship turned: HEADING FROZEN.");
	b.key("magnetic_variation_deg", c.magnetic_variation_deg).def(0).range(-180, 180).unit("deg")
		.doc("Variation for magnetic headings (HDG, HDM) when neither their sentence nor the GNSS receiver's "
		     "RMC carries one; east positive.");
	b.list("deviation_table", c.deviation_table, bindDeviationEntry).maxItems(360)
		.doc("Magnetic compass deviation card, interpolated linearly; used when HDG carries no deviation.");
	b.key("rot_sigma_deg_s", c.rot_sigma_deg_s).def(0.2).range(0.001, 10).unit("deg/s")
		.doc("1-sigma of a rate of turn (ROT, from a gyrocompass or rate-of-turn indicator), its lag in a "
		     "changing turn included; gated with gate_sigma.");
}

void bindFusionWater(Binder &b, FusionWater &c)
{
	b.key("speed_sigma_m_s", c.speed_sigma_m_s).def(0.05).range(0.001, 5).unit("m/s")
		.doc("1-sigma of a speed log's speed through water (VHW), after its calibration: a Doppler or EM log "
		     "0.05-0.1 (0.1-0.2 kn).");
	b.key("lateral_sigma_m_s", c.lateral_sigma_m_s).def(0).range(0, 5).unit("m/s")
		.doc("With each speed log reading, also fuse the ship's speed through water across its heading as "
		     "zero with this 1-sigma (leeway and the drift of a turn: 0.2-0.5); 0 turns it off.");
	b.key("gate_sigma", c.gate_sigma).def(5.0).range(1, 100)
		.doc("Innovation gate of the speed log in standard deviations.");
	b.key("current_sigma_m_s", c.current_sigma_m_s).def(1.0).range(0.01, 10).unit("m/s")
		.doc("Initial 1-sigma of the water current, per horizontal axis (GNSS and the log estimate it).");
	b.key("current_rw_m_s_rts", c.current_rw_m_s_rts).def(0.005).range(0, 1).unit("m/s/rts")
		.doc("Random walk of the current (0.005: 0.3 m/s in an hour, a tidal stream's change).");
}

void bindFusionAttitude(Binder &b, FusionAttitude &c)
{
	b.key("sigma_deg", c.sigma_deg).def(0.2).range(0.001, 10).unit("deg")
		.doc("1-sigma of a motion sensor's roll and pitch (PASHR, XDR, PHTRO) for ports without their own "
		     "attitude_sigma_deg: its error, which is slow (the sensor is a filter itself), plus its timing "
		     "error times the roll rate.");
	b.key("gate_sigma", c.gate_sigma).def(5.0).range(1, 100)
		.doc("Innovation gate of roll and pitch in standard deviations.");
	b.key("interval_s", c.interval_s).def(1.0).range(0, 60).unit("s")
		.doc("With an IMU, fuse at most one roll/pitch reading per interval: a motion sensor's errors are "
		     "correlated over seconds, and fusing each of its 25 readings a second as independent would "
		     "make the filter believe it 25 times too much.");
	b.key("correlation_s", c.correlation_s).def(60).range(0, 3600).unit("s")
		.doc("How long the motion sensor's error lasts (its own levelling's time constant: 30-120 s for an MRU "
		     "or INS). Each fused reading counts as correlation_s / interval_s readings' worth less, so that "
		     "the filter does not average away an error that does not average; 0: its errors are white.");
	b.key("timeout_s", c.timeout_s).def(0.5).range(0.02, 10).unit("s")
		.doc("Without an IMU, roll and pitch come from the motion sensor while its last reading is younger than "
		     "this; older, they are zero with imu_less_tilt_sigma_deg.");
}

void bindFusionCamera(Binder &b, FusionCamera &c)
{
	b.key("enabled", c.enabled).def(false)
		.doc("Let what the camera sees update the filter: the sea horizon's roll and pitch and the rays to "
		     "charted marks that vision associated (needs `vision.enabled`). The camera's mounting becomes "
		     "three more states, estimated on line from mount_sigma_deg.");
	b.key("mount_sigma_deg", c.mount_sigma_deg).def(2.0).range(0.01, 20).unit("deg")
		.doc("1-sigma per axis of the installation's camera mounting (installation.camera.R_s_c) as "
		     "calibrated: the filter moves the mounting within this.");
	b.key("mount_rw_deg_rth", c.mount_rw_deg_rth).def(0.01).range(0, 10).unit("deg/rth")
		.doc("Random walk of the mounting per square root of an hour (a bracket that settles, a window "
		     "frame that warms).");
	b.key("gate_sigma", c.gate_sigma).def(4.0).range(1, 100)
		.doc("Innovation gate of the camera's measurements in standard deviations (per component).");
	b.key("mark_interval_s", c.mark_interval_s).def(0.5).range(0, 60).unit("s")
		.doc("Fuse the marks of at most one frame per interval: a detector's error lasts several frames "
		     "(the same blur, the same wave on the buoy), and fusing each frame as independent would make "
		     "the filter believe the camera too much.");
	b.key("horizon_interval_s", c.horizon_interval_s).def(0.5).range(0, 60).unit("s")
		.doc("The same for the horizon (a swell's slope lasts seconds).");
}

void bindFusion(Binder &b, FusionConfig &c)
{
	b.key("delay_horizon_ms", c.delay_horizon_ms).def(400).range(0, 5000).unit("ms")
		.doc("The least the filter runs behind the newest IMU sample, so that late measurements are fused "
		     "at their time of validity. The horizon grows by itself to the largest delay of the last 60 s "
		     "(a 1 Hz GNSS epoch on a 4800 Bd line arrives 0.7 s after its time), up to delay_horizon_max_ms.");
	b.key("delay_horizon_max_ms", c.delay_horizon_max_ms).def(3000).range(0, 10000).unit("ms")
		.doc("The most the horizon grows to: a measurement that arrives later than this after its time of "
		     "validity is counted late and not fused (GNSS LATE), and the pose history keeps this plus 2 s.");
	b.key("imu_less_tilt_sigma_deg", c.imu_less_tilt_sigma_deg).def(2.0).range(0, 45).unit("deg")
		.doc("Roll/pitch 1-sigma reported without an IMU or a motion sensor (roll and pitch are then taken as zero).");
	b.section("imu", c.imu, bindFusionImuNoise).doc("IMU noise model.");
	b.section("gnss", c.gnss, bindFusionGnss).doc("GNSS measurements.");
	b.section("heading", c.heading, bindFusionHeading).doc("Heading measurements.");
	b.section("water", c.water, bindFusionWater).doc("Speed through water (VHW) and the water current.");
	b.section("attitude", c.attitude, bindFusionAttitude)
		.doc("Roll and pitch from the ship's motion sensor (MRU, INS, autopilot): PASHR, XDR, PHTRO.");
	b.section("camera", c.camera, bindFusionCamera)
		.doc("The camera as a sensor: the horizon and charted marks update attitude, position and the camera's "
		     "mounting (docs/FUSION.md).");
}

} // namespace bb::cfg
