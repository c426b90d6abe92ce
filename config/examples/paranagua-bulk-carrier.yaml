# bridgebox on a Supramax bulk carrier trading to Paranaguá, Brazil.
#
# Inputs: the bridge GNSS (4800 Bd), the AIS transponder's pilot port
# (38400 Bd) and the gyro compass repeater output (4800 Bd), on the UARTs
# that deploy/udev names /dev/bb-*; an ICM-42688-P IMU on i2c-1 with its
# data-ready interrupt on GPIO 24; the GNSS PPS on GPIO 18; a USB camera at
# 1920x1080. Lines as in docs/HARDWARE.md. Output on the HDMI monitor at the conning position; whole
# voyages are recorded.
#
# Frame s: x forward, y to port, z up; origin at the aft perpendicular, on
# the centreline, at the keel. Lever arms are from the ship's general
# arrangement drawing (wheelhouse deck at z = 33 m).
version: 1

sensors:
  serial:
    - name: gnss
      device: /dev/bb-gnss
      baud: 4800
      role: gnss
      latency_ms: 110
    - name: ais
      device: /dev/bb-ais
      baud: 38400
      role: ais
      latency_ms: 0          # AIS reports carry their own time stamps
      max_sentence_length: 82
    - name: gyro
      device: /dev/bb-compass
      baud: 4800
      role: heading
      latency_ms: 20         # HDT at 10 Hz from the gyro repeater box
  imu:
    enabled: true
    chip: icm42688p
    i2c_bus: 1
    address: 0x68
    odr_hz: 200
    accel_range_g: 4
    gyro_range_dps: 500
    drdy_gpio_line: 24
    failed_after_ms: 2000
  gpio:
    chip: gpiochip0
    pps_line: 18
    status_led_line: 23
    led_target:
      blue_line: 5
      red_line: 6
      green_line: 16
    camera_trigger_line: -1
  camera:
    backend: v4l2
    device: /dev/video0
    width_px: 1920
    height_px: 1080
    fps: 30
    pixel_format: mjpeg
    record_format: jpeg
    record_jpeg_quality: 85

installation:
  camera:
    image_size_px: [1920, 1080]
    # The intrinsics and mounting of the dissertation's camera (its simulated
    # camera is 1920x880 px); replace with this camera's calibration.
    intrinsics_px: [796.32, 748.41, 961.72, 438.60]
    distortion: [0, 0, 0, 0, 0]
    p_s_sc_m: [27.5, 0.0, 36.2]   # wheelhouse front, centreline
    R_s_c:                        # looking straight ahead: R^c_s transposed
      - [ 0,  0, 1]
      - [-1,  0, 0]
      - [ 0, -1, 0]
  imu:
    # Board mounted upside down under the console: chip x forward,
    # y to starboard, z down.
    R_s_imu:
      - [1,  0,  0]
      - [0, -1,  0]
      - [0,  0, -1]
    p_s_si_m: [26.8, 1.2, 33.9]
  gnss_antenna:
    p_s_sa_m: [24.0, -3.5, 42.6]  # monkey island, starboard side
  ship:
    length_m: 185.0
    beam_m: 32.26
    draft_m: 12.8

overlays:
  highlight: true
  zoom: false
  grid: false
  range_rings: true
  trajectory: true
  horizon: true
  heading_tape: true
  state_panel: true
  palette: day
  attitude_sigma_fade_deg: 1.0
  range_ring_spacing_m: 926     # half a nautical mile in the channel

outputs:
  display:
    backend: kms
    connector: HDMI-A-1
  nmea:
    enabled: false
  modbus:
    enabled: false
  recording:
    enabled: true
    directory: /var/lib/bridgebox/recordings
    compression: zstd
    chunk_duration_ms: 1000
    max_size_mb: 65536

# Illustrative marks of a channel approach in IALA region B; positions are
# examples, not for navigation.
charted_aids:
  - name: channel-1
    lat_deg: -25.5780
    lon_deg: -48.2650
    type: safe_water
    region: B
    height_m: 5.0
  - name: channel-3
    lat_deg: -25.5652
    lon_deg: -48.2891
    type: lateral_starboard
    region: B
    height_m: 4.0
  - name: channel-4
    lat_deg: -25.5619
    lon_deg: -48.2867
    type: lateral_port
    region: B
    height_m: 4.0
