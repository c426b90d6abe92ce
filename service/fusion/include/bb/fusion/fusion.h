// SPDX-License-Identifier: MIT
// The INS/GNSS/heading filter: samples in, the camera's pose at any frame time
// out. It never reads a clock: time comes with the samples (t_meas_ns,
// CLOCK_MONOTONIC), so a replay runs it the same way every time, as fast as
// the CPU allows.
//
// Timing (delayed-state fusion, as PX4's EKF2): the filter state runs a fixed
// horizon (delay_horizon_s) behind the newest IMU sample. Measurements wait
// in a queue ordered by their time of validity and are fused when the
// filter reaches that time, so a GNSS fix that arrives 200 ms late is fused
// at the time it was true, not at its arrival. poseAt(t) predicts from the
// filter's state through the buffered IMU samples to t; for a t in the
// filter's past it interpolates the pose history (bb_pose), whose states
// keep the covariance of their own time.
//
// Without an IMU (or when it fails) the box still knows where it is and
// where it points in azimuth: position and velocity from GNSS, heading from
// the heading sensor, roll and pitch zero with a large sigma, and the
// status says so.
#pragma once

#include <bb/fusion/error_state.h>
#include <bb/fusion/motion_spread.h>
#include <bb/fusion/nav_state.h>
#include <bb/fusion/params.h>
#include <bb/pose/extrinsics.h>
#include <bb/pose/pose_estimate.h>
#include <bb/pose/pose_history.h>
#include <bb/sample.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <string>

namespace bb::fusion {

// The pose types live in the pose module (bb_pose), which the overlay
// reads without the filter; the filter's own names for them.
using pose::FusionMode;
using pose::FusionReason;
using pose::kReasonNoImu;
using pose::kReasonNoGnss;
using pose::kReasonGnssRejected;
using pose::kReasonGnssFrozen;
using pose::kReasonNoHeading;
using pose::kReasonHeadingRejected;
using pose::kReasonHeadingFrozen;
using pose::kReasonImuGap;
using pose::kReasonAligning;
using pose::kReasonGnssLate;
using pose::kReasonGnssSuspect;
using pose::modeName;
using pose::reasonsText;
using pose::PoseEstimate;

struct SensorCounters {
	uint64_t received = 0, fused = 0, rejected = 0, late = 0, invalid = 0, frozen = 0;
};

// A charted mark the camera sees (vision associated a detection with it):
// where the chart has it and where the camera saw it, as undistorted
// normalised image coordinates (x / z, y / z of the ray in camera axes),
// with the 1-sigma of each (radians of ray: the detector's pixel sigma over
// the focal length and the chart's position sigma over the range; the
// vertical one also the mark's height, which a chart knows worse).
struct CameraMark {
	uint64_t t_ns = 0;       // exposure midpoint of the frame
	uint32_t id = 0;         // the target's, for the counters and logs
	Eigen::Vector3d p_e_mark_m = Eigen::Vector3d::Zero();
	double x_n = 0, y_n = 0;
	double sigma_x_rad = 0, sigma_y_rad = 0;
};

// The sea horizon the camera sees: the local down in camera axes as roll =
// atan2(-d_x, d_y) and pitch = asin(d_z) (bb/vision/horizon.h), 1-sigma each.
struct CameraHorizon {
	uint64_t t_ns = 0;
	double roll_rad = 0, pitch_rad = 0;
	double sigma_roll_rad = 0, sigma_pitch_rad = 0;
};

struct FusionStatus {
	FusionMode mode = FusionMode::kInitialising;
	uint32_t reasons = kReasonAligning;
	SensorCounters imu, gnss, heading, water, rot, attitude, camera_marks, horizon;
	uint64_t imu_gaps = 0, gnss_resets = 0;
	uint64_t attitude_skipped = 0; // readings between two fused ones (fusion.attitude.interval_s)
	uint64_t gnss_suspect_events = 0; // fixes the inertial coast could not explain (gnss_consistency.cpp)
};

class Fusion
{
public:
	explicit Fusion(const FusionParams &p);

	void addImu(const bb_imu_sample &s);
	void addGnss(const bb_gnss_fix &f);
	void addHeading(const bb_heading &h);
	// Speed through water from a speed log (VHW), with the water current.
	void addWaterSpeed(const bb_water_speed &w);
	// Rate of turn (ROT) from a gyrocompass: the heading's rate.
	void addRateOfTurn(const bb_rate_of_turn &r);
	// Roll and pitch from the ship's motion sensor (MRU, INS): aiding with
	// an IMU, the tilt itself without one.
	void addAttitude(const bb_attitude &a);
	// What the camera sees (camera_update.cpp): only with camera aiding
	// (FusionParams::camera.enabled), else counted as invalid.
	void addCameraMark(const CameraMark &m);
	void addHorizon(const CameraHorizon &h);
	// The camera's mounting as the filter has it now, and its 1-sigma per
	// ship axis (rad).
	const Eigen::Matrix3d &mountR_s_c() const { return x_.R_s_c; }
	Eigen::Vector3d mountSigma_rad() const;
	// Let time pass without an IMU sample (IMU-less boxes, timeouts): the
	// caller's notion of "now" from any sample it received.
	void advanceTo(uint64_t t_ns);

	PoseEstimate poseAt(uint64_t t_ns) const;
	// The filter's states with the covariance of their time, as it pushed
	// them after each step (the past poseAt() interpolates).
	const pose::PoseHistory &poseHistory() const { return history_; }
	// The installation with the camera as the filter mounts it now (the
	// installation's R_s_c until the camera aids; NavState::R_s_c).
	pose::Extrinsics extrinsics() const
	{
		pose::Extrinsics k = extrinsics_;
		k.R_s_c = x_.R_s_c;
		return k;
	}
	const FusionStatus &status() const { return status_; }
	const FusionParams &params() const { return p_; }

	// The filter's own state at its (delayed) time, for tests and reports.
	const NavState &state() const { return x_; }
	// The water current's estimate (north, east, m/s) at that time.
	const Eigen::Vector2d &current() const { return current_ne_m_s_; }
	const Covariance &covariance() const { return kf_.P; }
	bool aligned() const { return aligned_; }

private:
	// One implementation file per concern (service/fusion/):
	//   fusion.cpp         the samples in: validity, counters, routing
	//   delay_queue.cpp    the delayed filter clock and the measurement queue
	//   alignment.cpp      starting the filter, and restarting its position
	//   gnss_update.cpp    GNSS position and velocity updates
	//   heading_update.cpp true and magnetic headings, their update
	//   water_update.cpp   speed through water and the current
	//   attitude_update.cpp roll and pitch from a motion sensor
	//   camera_update.cpp  charted marks and the horizon the camera sees, the mounting
	//   gnss_consistency.cpp the fixes against free-inertial coasts (spoofing)
	//   imu_less.cpp       the estimate without an IMU
	//   pose.cpp           poseAt(): the history, or the prediction ahead
	//   status.cpp         mode and reasons
	struct Pending {
		enum Kind { kGnss, kHeading, kWater, kRot, kAttitude, kMark, kHorizon } kind;
		bb_gnss_fix gnss;
		bb_heading heading;
		bb_water_speed water;
		bb_rate_of_turn rot;
		bb_attitude attitude;
		CameraMark mark;
		CameraHorizon horizon;
	};

	// delay_queue.cpp
	void queueImu(const bb_imu_sample &s);
	void queueMeasurement(uint64_t t_ns, const Pending &pd, SensorCounters &c);
	void dropUnbridgeable();
	void noteDelay(uint64_t t_meas_ns);
	void processImu(const bb_imu_sample &s);
	void fuseDue(uint64_t t_ns);
	// alignment.cpp
	bool tryAlign(const bb_imu_sample &s);
	void resetToGnss(const bb_gnss_fix &f, const Eigen::Vector3d &disagreement_n_m);
	// gnss_update.cpp, heading_update.cpp
	void fuseGnss(const bb_gnss_fix &f);
	// The gyro rate around t_ns and the readings it is the mean of (0: none
	// near, an IMU gap).
	Eigen::Vector3d rateAround(uint64_t t_ns, int *n) const;
	// The variance per axis of the gyros' white noise left in such a mean
	// of n readings (rad^2/s^2): what a lever arm or a rate model adds to R.
	double meanRateVariance(int n) const;
	void fuseHeading(const bb_heading &h);
	double headingSigma(const bb_heading &h) const;
	void fuseWaterSpeed(const bb_water_speed &w);
	void fuseRateOfTurn(const bb_rate_of_turn &r);
	// attitude_update.cpp
	void fuseAttitude(const bb_attitude &a);
	// camera_update.cpp
	void fuseCameraMark(const CameraMark &m);
	void fuseHorizon(const CameraHorizon &h);
	double attitudeSigma(const bb_attitude &a, double sensor_sigma_rad) const;
	bool trueHeading(const bb_heading &h, double *psi_rad) const;
	// gnss_consistency.cpp
	struct Coast {
		NavState x;
		ErrorStateFilter kf;
		GravityModel gravity;
		Eigen::Vector3d gnss_err_e_m = Eigen::Vector3d::Zero();
		uint64_t t0_ns = 0, last_ns = 0;
	};
	void stepCoasts(const Eigen::Vector3d &accel, const Eigen::Vector3d &gyro, uint64_t t_ns, bool gap);
	// The normalised squared distance of a fix from a state (a coast's, or
	// the filter's own while GNSS is suspect) with its covariance, and its
	// degrees of freedom (4 with velocity, 2 without).
	double fixNis(const NavState &x, const Covariance &P, const Eigen::Vector3d &gnss_err_e_m,
		      const bb_gnss_fix &f, const Eigen::Vector3d &rate, int *dof) const;
	// False when the fix is not to be fused: it parts from the inertial
	// motion (the filter then takes the coast's state), or GNSS is suspect.
	bool gnssConsistent(const bb_gnss_fix &f);
	// imu_less.cpp
	void imuLessGnss(const bb_gnss_fix &f);
	void imuLessHeading(const bb_heading &h);
	PoseEstimate imuLessPose(uint64_t t_ns) const;
	void imuLessAttitude(const bb_attitude &a);
	// Roll or pitch at t_ns from the motion sensor's recent readings, with
	// its 1-sigma; false when it has none young enough.
	bool imuLessTilt(int axis, uint64_t t_ns, double *angle_rad, double *sigma_rad) const;
	// pose.cpp
	static pose::PoseSample sampleOf(const NavState &s, const Covariance &P, const pose::PoseCovariance &P_prior);
	void pushHistory(const pose::PoseCovariance &P_prior);
	// status.cpp
	void updateStatus(uint64_t t_ns);
	double headingTimeout() const;

	FusionParams p_;
	Eigen::Matrix3d R_i_s_;  // ship axes into chip axes
	pose::Extrinsics extrinsics_; // IMU and camera in the ship frame (the camera's mounting: x_.R_s_c)
	Eigen::Vector3d l_i_sa_; // antenna lever arm from the IMU, chip axes
	FusionStatus status_;

	// Filter state at time x_.t_ns (delayed horizon).
	bool aligned_ = false;
	NavState x_;
	ErrorStateFilter kf_;
	Eigen::Vector3d gnss_err_e_m_ = Eigen::Vector3d::Zero();
	Eigen::Vector2d current_ne_m_s_ = Eigen::Vector2d::Zero();
	Eigen::Vector3d l_i_sl_ = Eigen::Vector3d::Zero(); // speed log lever arm from the IMU, chip axes
	Eigen::Vector3d l_i_sR_ = Eigen::Vector3d::Zero(); // midship waterline from the IMU, chip axes
	GravityModel gravity_;
	Eigen::Vector3d last_accel_ = Eigen::Vector3d::Zero(), last_gyro_ = Eigen::Vector3d::Zero();
	double imu_period_s_ = 0.005; // of the last step without a gap: the per-sample gyro noise
	MotionSpread motion_;         // what a gap's interpolated readings may miss
	// The last few gyro readings up to x_.t_ns (time, rate), for the rate
	// around a measurement's time (rateAround).
	std::deque<std::pair<uint64_t, Eigen::Vector3d>> recent_gyro_;

	std::deque<bb_imu_sample> imu_queue_;       // newer than x_.t_ns
	std::multimap<uint64_t, Pending> pending_;  // by time of validity
	pose::PoseHistory history_;                 // filter states with their covariance
	uint64_t newest_imu_ns_ = 0;
	uint64_t newest_ns_ = 0;
	// The delay horizon: the largest delay of a measurement behind the
	// newest IMU sample over the last 60 s, within the configured bounds
	// (a sliding-window maximum: delays in decreasing order).
	double horizon_s_ = 0;
	std::deque<std::pair<uint64_t, double>> delays_; // (arrival, delay s)
	uint64_t last_gnss_late_ns_ = 0;

	// Alignment.
	Eigen::Vector3d align_accel_sum_ = Eigen::Vector3d::Zero();
	uint64_t align_first_ns_ = 0;
	int align_n_ = 0;
	bool have_fix_ = false, have_heading_ = false;
	bb_gnss_fix last_fix_{};
	double gnss_variation_rad_ = NAN; // from the last RMC that had one
	uint64_t last_heading_rx_ns_ = 0;
	double heading_interval_s_ = 0.1;  // mean interval of the heading sensor
	bb_heading last_heading_{};

	// Integrity bookkeeping.
	uint64_t last_gnss_fused_ns_ = 0, last_heading_fused_ns_ = 0, last_imu_gap_ns_ = 0;
	uint64_t gnss_rejected_since_ns_ = 0, heading_rejected_since_ns_ = 0;
	uint64_t gnss_same_since_ns_ = 0, heading_same_since_ns_ = 0;
	double gnss_same_lat_ = 0, gnss_same_lon_ = 0, heading_same_rad_ = -1;
	double heading_at_same_start_rad_ = 0;
	int heading_same_count_ = 0; // readings equal to heading_same_rad_ after the first
	// The heading turned by the gyros alone since alignment (no updates in
	// it): what the ship did while a sensor repeats itself.
	double yaw_by_gyro_rad_ = 0;
	bool gnss_frozen_ = false, heading_frozen_ = false;

	// IMU-less estimate.
	bool imu_less_ = false;
	bool il_have_pos_ = false, il_have_heading_ = false;
	uint64_t il_pos_t_ns_ = 0, il_heading_t_ns_ = 0;
	Eigen::Vector3d il_p_e_ea_m_ = Eigen::Vector3d::Zero(), il_v_e_m_s_ = Eigen::Vector3d::Zero();
	double il_heading_rad_ = 0, il_rot_rad_s_ = 0, il_sigma_pos_m_ = 10, il_sigma_down_m_ = 15,
	       il_sigma_heading_rad_ = 0.1;
	// The motion sensor's last readings per axis (0 roll, 1 pitch): time,
	// angle, 1-sigma; the newest last.
	struct TiltReading {
		uint64_t t_ns;
		double angle_rad, sigma_rad;
	};
	std::deque<TiltReading> il_tilt_[2];
	uint64_t last_attitude_queued_ns_ = 0;
	uint64_t last_mark_frame_ns_ = 0, last_horizon_ns_ = 0;
	bool aligned_once_ = false; // the mounting's estimate is kept from then on
	std::deque<Coast> coasts_;               // oldest first
	uint64_t gnss_suspect_since_ns_ = 0, gnss_agree_since_ns_ = 0;
};

} // namespace bb::fusion
