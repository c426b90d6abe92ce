# The base of the fusion envelope (cells.yaml changes a few keys of it per
# cell): the sample voyage's ship, channel and sensors (dissertation
# parameter set 1: IMU set 1, GNSS 1 m at 5 Hz on 38400 Bd, heading 1 deg
# THS at 10 Hz), four minutes at 10 kn through the buoyed channel and on
# along a second turn. No other ships: the envelope measures the filter.
version: 1
name: envelope-base
seed: 20261213
duration_s: 240
start_utc: "2026-06-01T13:30:00Z"
origin: [-25.5200, -48.4300, 0.0]

own_ship:
  length_m: 180
  beam_m: 30
  draft_m: 10
  max_rate_of_turn_deg_s: 0.6
  rot_ramp_s: 6
  route:
    - {east_m: 0, north_m: 0, speed_kn: 10}
    - {east_m: 420, north_m: 0, speed_kn: 10}
    - {east_m: 1100, north_m: 390, speed_kn: 10}
    - {east_m: 1700, north_m: 600, speed_kn: 10}
    - {east_m: 2400, north_m: 450, speed_kn: 10}
  motion:
    roll_deg: [{amplitude: 2.0, period_s: 12, phase_deg: 0}, {amplitude: 0.5, period_s: 7, phase_deg: 40}]
    pitch_deg: [{amplitude: 0.6, period_s: 8, phase_deg: 90}]
    heave_m: [{amplitude: 0.4, period_s: 9, phase_deg: 10}]
    yaw_deg: [{amplitude: 0.3, period_s: 15, phase_deg: 0}]

cameras:
  - name: main
    image_size_px: [1280, 720]
    fps_hz: 15
    intrinsics_px: [1000, 1000, 640, 360]
    distortion: [-0.05, 0.01, 0, 0, 0]
    p_s_sc_m: [170, 0, 30]            # near the bow, 20 m above the waterline
    R_s_c: [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    jpeg_quality: 85

imu:
  noise: set1
  odr_hz: 200
  p_s_si_m: [90, 0, 14]
gnss:
  port: gnss
  baud: 38400
  rate_hz: 5
  horizontal_sigma_m: 1.0
  vertical_sigma_m: 2.0
  p_s_sa_m: [150, 0, 38]
heading:
  port: heading
  baud: 4800
  sentence: ths
  talker: HE
  rate_hz: 10
  sigma_deg: 1.0
ais:
  enabled: false

aids:
  # Region B: red cones to starboard (south of the first leg), green cans to port.
  - {name: "CANAL 1", category: starboard, region: B, east_m: 250, north_m: -95, height_m: 3.5, diameter_m: 2.0, light: "Fl R 3s"}
  - {name: "CANAL 2", category: port, region: B, east_m: 250, north_m: 95, height_m: 3.0, diameter_m: 2.0, light: "Fl G 3s", mmsi: 997101002}
  - {name: "CANAL 3", category: starboard, region: B, east_m: 560, north_m: -70, height_m: 3.5, diameter_m: 2.0, light: "Fl(2) R 6s"}
  - {name: "CANAL 4", category: port, region: B, east_m: 470, north_m: 120, height_m: 3.0, diameter_m: 2.0, light: "Fl(2) G 6s"}
  - {name: "CANAL 5", category: starboard, region: B, east_m: 880, north_m: 170, height_m: 3.5, diameter_m: 2.0, light: "Q R", mmsi: 997101005}
  - {name: "CANAL 6", category: port, region: B, east_m: 760, north_m: 360, height_m: 3.0, diameter_m: 2.0, light: "Q G"}
  - {name: "CANAL 7", category: starboard, region: B, east_m: 1200, north_m: 260, height_m: 3.5, diameter_m: 2.0, light: "Fl R 5s"}
  - {name: "CANAL 8", category: port, region: B, east_m: 1060, north_m: 520, height_m: 3.0, diameter_m: 2.0, light: "Fl G 5s"}
  - {name: "LAJE NORTE", category: north, region: B, east_m: 1500, north_m: 720, height_m: 5.0, diameter_m: 2.4, light: "VQ W"}
  - {name: "VIRTUAL WRECK", category: isolated_danger, region: B, east_m: 1400, north_m: 150, mmsi: 997101099, virtual: true}

shores:
  - height_m: 25
    points:
      - {east_m: 300, north_m: 1400}
      - {east_m: 1200, north_m: 1500}
      - {east_m: 2400, north_m: 1300}
      - {east_m: 3200, north_m: 900}

visual:
  condition: clear
  visibility_m: 15000
  wave_height_m: 0.6
  wave_direction_deg: 230
  sun_elevation_deg: 35
  sun_azimuth_deg: 320
