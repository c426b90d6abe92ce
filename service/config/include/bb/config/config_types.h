// SPDX-License-Identifier: MIT
// The typed bridgebox configuration: plain structs, one per YAML mapping.
//
// Member names are the YAML key names, with the unit appended where the key
// itself does not carry one (`baud` -> baud_bd, `fps` -> fps_hz). Frames
// follow the Groves notation of service/core (R_s_c maps camera coordinates
// into the ship frame; p_s_sc_m is the position of c relative to s, resolved
// in s). The ship frame s is forward-left-up with its origin at the aft
// perpendicular, on the centreline, at the keel.
//
// Defaults: every constructor sets each member to the default declared in the
// key binder (service/config/bind_*.cpp), the single source of truth for keys,
// types, ranges, units and descriptions. The documented reference is
// config/README.md (`bridgebox config-schema`). A default-constructed Config
// is therefore the configuration of an empty `version: 1` file.
//
// Thread-safety: plain values; the loader hands out a complete Config and
// nobody mutates it afterwards (share it as `const Config &`).
#pragma once

#include <bb/config/enums.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bb {

// A 3x3 rotation matrix, row-major: m[3*row + col].
using Matrix3Rows = std::array<double, 9>;

// One NMEA 0183 input on a tty, or a regular file replayed as one.
struct SerialPortConfig {
	SerialPortConfig();
	std::string name;    // [a-z0-9_-]{1,32}; logs and recording topic /serial/<name>
	std::string device;  // tty path or regular file
	int baud_bd{};
	Parity parity{};
	int data_bits{};
	int stop_bits{};
	InputRole role{};
	int latency_ms{};    // subtracted from the receive time of each sentence
	double heading_sigma_deg{}; // noise of the heading this port carries; 0: fusion.heading.sigma_deg
	double attitude_sigma_deg{}; // of the roll and pitch it carries (PASHR, XDR, PHTRO); 0: fusion.attitude.sigma_deg
	RollPositive roll_positive{};
	PitchPositive pitch_positive{};
	HeavePositive heave_positive{};
	int max_sentence_length{};
	bool require_checksum{};
};

// One NMEA 0183 input received as UDP datagrams.
struct UdpInputConfig {
	UdpInputConfig();
	std::string name;
	std::string bind_address;
	int port{};
	InputRole role{};
	int latency_ms{};
};

struct ImuConfig {
	ImuConfig();
	bool enabled{};
	ImuChip chip{};
	int i2c_bus{};       // /dev/i2c-<i2c_bus>
	int address{};       // 7-bit I2C address
	int odr_hz{};
	int accel_range_g{};
	int gyro_range_dps{};
	int drdy_gpio_line{}; // -1: no data-ready interrupt, poll the FIFO
	int failed_after_ms{}; // bus errors for this long: the IMU is reported FAILED
};

// The three-colour LED calibration target; -1 means not fitted.
struct LedTargetConfig {
	LedTargetConfig();
	int blue_line{};
	int red_line{};
	int green_line{};
};

// GPIO lines on one gpiochip; -1 means not connected.
struct GpioConfig {
	GpioConfig();
	std::string chip;
	int pps_line{};
	int status_led_line{};
	LedTargetConfig led_target;
	int camera_trigger_line{};
};

struct CameraSensorConfig {
	CameraSensorConfig();
	CameraBackend backend{};
	std::string device;
	int width_px{};
	int height_px{};
	double fps_hz{};
	PixelFormat pixel_format{};
	FrameRecording record_format{};
	int record_jpeg_quality{};
};

struct SensorsConfig {
	SensorsConfig();
	std::vector<SerialPortConfig> serial;
	std::vector<UdpInputConfig> udp;
	ImuConfig imu;
	GpioConfig gpio;
	CameraSensorConfig camera;
};

// Camera intrinsics (OpenCV model) and mounting.
struct CameraInstallation {
	CameraInstallation();
	std::array<int, 2> image_size_px{};       // width, height the intrinsics belong to
	std::array<double, 4> intrinsics_px{};    // fx, fy, cx, cy
	std::array<double, 5> distortion{};       // k1, k2, p1, p2, k3
	std::array<double, 3> p_s_sc_m{};         // optical centre in s
	Matrix3Rows R_s_c{};                      // camera (x right, y down, z forward) into s
};

struct ImuInstallation {
	ImuInstallation();
	Matrix3Rows R_s_imu{};                    // IMU chip axes into s
	std::array<double, 3> p_s_si_m{};
};

struct GnssAntennaInstallation {
	GnssAntennaInstallation();
	std::array<double, 3> p_s_sa_m{};
};

struct SpeedLogInstallation {
	SpeedLogInstallation();
	std::array<double, 3> p_s_sl_m{};
};

struct ShipConfig {
	ShipConfig();
	double length_m{};
	double beam_m{};
	double draft_m{};
};

struct InstallationConfig {
	InstallationConfig();
	CameraInstallation camera;
	ImuInstallation imu;
	GnssAntennaInstallation gnss_antenna;
	SpeedLogInstallation speed_log;
	ShipConfig ship;
};

struct OverlaysConfig {
	OverlaysConfig();
	bool highlight{};
	bool zoom{};
	bool grid{};
	bool range_rings{};
	bool trajectory{};
	bool horizon{};
	bool heading_tape{};
	bool state_panel{};
	Palette palette{};
	double attitude_sigma_fade_deg{};
	double range_ring_spacing_m{};
	int range_ring_count{};
	double bearing_half_angle_deg{};
	int bearing_sections{};
	double grid_ahead_m{};
	std::array<double, 2> grid_cell_m{};
	std::array<int, 2> grid_n{};
	double trajectory_duration_s{};
	double zoom_below_px{};
	double zoom_factor{};
	int zoom_max{};
	double font_px{};
	double ais_max_range_m{};
	double cpa_caution_m{};
	double tcpa_caution_s{};
	double safety_text_expiry_s{};
	int safety_text_lines{};
	double chart_range_m{};
	double danger_clearance_m{};
};

struct DisplayOutput {
	DisplayOutput();
	DisplayBackend backend{};
	std::string connector; // "" = the first connected connector
};

struct UdpTarget {
	UdpTarget();
	std::string address;
	int port{};
};

// NMEA 0183 sentences sent by bridgebox (its own heading/attitude).
struct NmeaOutput {
	NmeaOutput();
	bool enabled{};
	std::string device;           // "" = no serial output
	int baud_bd{};
	std::optional<UdpTarget> udp; // absent = no UDP output
};

struct ModbusOutput {
	ModbusOutput();
	bool enabled{};
	std::string listen_address;
	int port{};
};

struct RecordingOutput {
	RecordingOutput();
	bool enabled{};
	std::string directory;
	Compression compression{};
	int chunk_duration_ms{};
	int64_t max_size_mb{};
};

struct OutputsConfig {
	OutputsConfig();
	DisplayOutput display;
	NmeaOutput nmea;
	ModbusOutput modbus;
	RecordingOutput recording;
};

// The INS/GNSS/heading filter (service/fusion, docs/FUSION.md).
struct FusionImuNoise {
	FusionImuNoise();
	double accel_white_m_s2_rthz{};
	double gyro_white_rad_s_rthz{};
	double accel_bias_rw_m_s2_rts{};
	double gyro_bias_rw_rad_s_rts{};
	double accel_bias_sigma_m_s2{};
	double gyro_bias_sigma_rad_s{};
	int timeout_ms{};
};

struct FusionGnss {
	FusionGnss();
	double uere_m{};
	double velocity_sigma_m_s{};
	double error_sigma_m{};
	double error_vertical_sigma_m{};
	double error_correlation_s{};
	double gate_sigma{};
	double timeout_s{};
	double reset_after_s{};
	double freeze_s{};
	bool accept_dead_reckoning{};
	double consistency_window_s{};
	double consistency_threshold{};
	double consistency_recover_s{};
	double consistency_hold_max_s{};
};

struct DeviationEntry {
	DeviationEntry();
	double heading_deg{};
	double deviation_deg{};
};

struct FusionHeading {
	FusionHeading();
	double sigma_deg{};
	double gate_sigma{};
	double timeout_s{};
	double freeze_s{};
	double magnetic_variation_deg{};
	std::vector<DeviationEntry> deviation_table;
	double rot_sigma_deg_s{};
};

struct FusionWater {
	FusionWater();
	double speed_sigma_m_s{};
	double lateral_sigma_m_s{};
	double gate_sigma{};
	double current_sigma_m_s{};
	double current_rw_m_s_rts{};
};

struct FusionAttitude {
	FusionAttitude();
	double sigma_deg{};
	double gate_sigma{};
	double interval_s{};
	double correlation_s{};
	double timeout_s{};
};

// The camera as a sensor of the filter (docs/FUSION.md, "The camera as a
// sensor"): what vision associated updates attitude, position and the
// camera's mounting.
struct FusionCamera {
	FusionCamera();
	bool enabled{};
	double mount_sigma_deg{};
	double mount_rw_deg_rth{};
	double gate_sigma{};
	double mark_interval_s{};
	double horizon_interval_s{};
};

struct FusionConfig {
	FusionConfig();
	int delay_horizon_ms{};
	int delay_horizon_max_ms{};
	double imu_less_tilt_sigma_deg{};
	FusionImuNoise imu;
	FusionGnss gnss;
	FusionHeading heading;
	FusionWater water;
	FusionAttitude attitude;
	FusionCamera camera;
};

// A charted aid to navigation (buoy, beacon) drawn by the overlays.
// One sector of a sectored light (S-57 LIGHTS with SECTR1/SECTR2): from the
// chart only, never from the YAML (docs/CHART.md, "Light characters").
struct ChartedLightSector {
	// The sector's limits as charted: true bearings of the light as seen
	// from seaward; the sector runs clockwise from sectr1_deg to sectr2_deg.
	double sectr1_deg = 0;
	double sectr2_deg = 0;
	std::string colour;        // light colour letters, "W", "R", "G" (bb::chart::lightColourText)
	std::string character;     // this sector's light, "Fl W 5s"; "" when not charted
	double range_nmi = -1;     // VALNMR; < 0 when not charted
};

struct ChartedAid {
	ChartedAid();
	std::string name;
	double lat_deg{}; // WGS-84
	double lon_deg{};
	AidType type{};
	IalaRegion region{};
	double height_m{}; // focal height above the waterline
	// The light's character as charted ("Fl(2) R 6s", bb/core/light_character.h
	// reads it); "" unlit or not known.
	std::string light;
	// A sectored light's sectors (from the chart; empty for an all-round light).
	std::vector<ChartedLightSector> light_sectors;
};

// One S-57 ENC chart to load (docs/CHART.md): a base cell (.000, its
// updates beside it) or an exchange set's CATALOG.031.
struct ChartSource {
	ChartSource();
	std::string path; // as written; relative paths are from the config file's folder (resolveConfigPath())
};

// Vision on the camera's frames (docs/VISION.md): the horizon and the marks,
// associated with the charted aids; what it finds snaps the symbols and,
// with fusion.camera, updates the filter.
struct VisionConfig {
	VisionConfig();
	bool enabled{};
	int every_n_frames{};
	bool snap_symbols{};
	double mark_position_sigma_m{};
	double mark_height_sigma_m{};
	double gate_sigma{};
};

struct Config {
	Config();
	int version{};
	SensorsConfig sensors;
	InstallationConfig installation;
	FusionConfig fusion;
	OverlaysConfig overlays;
	VisionConfig vision;
	OutputsConfig outputs;
	std::vector<ChartedAid> charted_aids;
	// The planned route (RTZ or GPX), as written: relative to the
	// configuration file's directory unless absolute; "" = no route.
	std::string route;
	std::vector<ChartSource> charts;
};

} // namespace bb
