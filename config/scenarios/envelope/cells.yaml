# The fusion filter's operating envelope (docs/FUSION.md, "The envelope").
# `make envelope` runs every cell with `seeds` noise realisations through
# the box's replay path and writes the table into docs/FUSION.md. A cell is
# the base scenario with the keys under `scenario:` changed (maps merge key
# by key; a list or a value replaces the base's). Run one cell by hand:
#   bridgebox envelope config/scenarios/envelope/cells.yaml --print-scenario roll10-12s > c.yaml
#   bridgebox sim c.yaml --out c.mcap --no-frames && bridgebox replay c.mcap --report r/
base: base.yaml
# 30: the receiver's error is correlated over 60 s, so 10 runs of 240 s hold
# about 40 independent samples of the down axis, and one seed whose receiver
# sat 2.8 sigma off for two minutes put every set-1 cell over the 1 % line
# (1.6 %); over 30 seeds the same filter shows 0.9 %.
seeds: 30
settle_s: 60

cells:
  # The base: the sample voyage's sensors, roll 2 deg.
  - name: base
    what: "set-1 IMU, GNSS 5 Hz 38400 Bd, THS 10 Hz; roll 2° 12 s"

  # Sea state: roll (with pitch and heave to match) at several periods.
  - name: roll08-16s
    what: "roll 0.8° 16 s, pitch 0.3°, heave 0.3 m"
    scenario:
      own_ship: {motion: {roll_deg: [{amplitude: 0.8, period_s: 16}], pitch_deg: [{amplitude: 0.3, period_s: 10, phase_deg: 60}],
                          heave_m: [{amplitude: 0.3, period_s: 11}]}}
  - name: roll3-10s
    what: "roll 3° 10 s, pitch 1°, heave 0.8 m"
    scenario:
      own_ship: {motion: {roll_deg: [{amplitude: 3, period_s: 10}], pitch_deg: [{amplitude: 1, period_s: 7, phase_deg: 60}],
                          heave_m: [{amplitude: 0.8, period_s: 8}]}}
  - name: roll6-8s
    what: "roll 6° 8 s, pitch 2°, heave 1.5 m"
    scenario:
      own_ship: {motion: {roll_deg: [{amplitude: 6, period_s: 8}], pitch_deg: [{amplitude: 2, period_s: 6, phase_deg: 60}],
                          heave_m: [{amplitude: 1.5, period_s: 7}]}}
  - name: roll10-6s
    what: "roll 10° 6 s, pitch 3°, heave 2 m"
    scenario:
      own_ship: {motion: {roll_deg: [{amplitude: 10, period_s: 6}], pitch_deg: [{amplitude: 3, period_s: 5, phase_deg: 60}],
                          heave_m: [{amplitude: 2, period_s: 6}]}}
  - name: roll10-16s
    what: "roll 10° 16 s, pitch 3°, heave 2 m"
    scenario:
      own_ship: {motion: {roll_deg: [{amplitude: 10, period_s: 16}], pitch_deg: [{amplitude: 3, period_s: 9, phase_deg: 60}],
                          heave_m: [{amplitude: 2, period_s: 10}]}}

  # IMU grade and mounting.
  - name: imu-set2
    what: "set-2 IMU"
    scenario: {imu: {noise: set2}}
  - name: imu-icm42688p
    what: "ICM-42688-P datasheet noise"
    scenario: {imu: {noise: icm42688p}}
  - name: ferry-rotated
    what: "ICM-42688-P rotated in the ship (z down, x to port), 150 ppm clock, roll 5° 8 s, 60 m lever arm"
    scenario:
      imu: {noise: icm42688p, chip_clock_ppm: 150, p_s_si_m: [90, 10, 8], R_s_imu: [[0, -1, 0], [-1, 0, 0], [0, 0, -1]]}
      own_ship: {motion: {roll_deg: [{amplitude: 5, period_s: 8}], pitch_deg: [{amplitude: 1.5, period_s: 6, phase_deg: 60}],
                          heave_m: [{amplitude: 1, period_s: 7}]}}
  - name: imu-tilted
    what: "set-2 IMU tilted 30° about x and 20° about z"
    scenario:
      imu: {noise: set2, R_s_imu: [[0.9397, -0.2962, 0.1710], [0.3420, 0.8138, -0.4698], [0, 0.5, 0.8660]]}
  - name: clock-plus200ppm
    what: "IMU chip clock +200 ppm"
    scenario: {imu: {chip_clock_ppm: 200}}
  - name: clock-minus200ppm
    what: "IMU chip clock -200 ppm"
    scenario: {imu: {chip_clock_ppm: -200}}

  # GNSS rate and line.
  - name: gnss-1hz-4800
    what: "GNSS 1 Hz on 4800 Bd, GGA+GST+RMC+VTG+ZDA"
    scenario: {gnss: {baud: 4800, rate_hz: 1, gst: true, zda: true, vtg: true}}
  - name: gnss-5hz-9600
    what: "GNSS 5 Hz on 9600 Bd, GGA+RMC"
    scenario: {gnss: {baud: 9600, rate_hz: 5, gst: false, zda: false, vtg: false}}
  - name: gnss-10hz-38400
    what: "GNSS 10 Hz on 38400 Bd, GGA+GST+RMC+VTG"
    scenario: {gnss: {baud: 38400, rate_hz: 10, gst: true, vtg: true}}

  # Heading sensors.
  - name: gyro-hdt-1hz
    what: "gyrocompass HDT 1 Hz, 0.5°"
    scenario: {heading: {sentence: hdt, rate_hz: 1, sigma_deg: 0.5}}
  - name: gyro-hdt-1hz-rot
    what: "gyrocompass HDT 1 Hz, 0.5°, with ROT (0.05°/s); set-2 IMU"
    scenario: {imu: {noise: set2}, heading: {sentence: hdt, rate_hz: 1, sigma_deg: 0.5, rot: true, rot_sigma_deg_s: 0.05}}
  - name: gyro-hdt-1hz-set2
    what: "the same without ROT"
    scenario: {imu: {noise: set2}, heading: {sentence: hdt, rate_hz: 1, sigma_deg: 0.5}}
  - name: magnetic-hdg-1hz
    what: "magnetic compass HDG 1 Hz, 1°, deviation 3°, variation -20°; set-2 IMU"
    scenario:
      imu: {noise: set2}
      heading: {sentence: hdg, talker: HC, rate_hz: 1, sigma_deg: 1.0, deviation_deg: 3, variation_deg: -20}

  # Turns.
  - name: turns-3dps
    what: "zigzag with turns at 3°/s"
    scenario:
      own_ship:
        max_rate_of_turn_deg_s: 3
        route:
          - {east_m: 0, north_m: 0, speed_kn: 10}
          - {east_m: 300, north_m: 0, speed_kn: 10}
          - {east_m: 500, north_m: 200, speed_kn: 10}
          - {east_m: 700, north_m: 0, speed_kn: 10}
          - {east_m: 900, north_m: 200, speed_kn: 10}
          - {east_m: 1100, north_m: 0, speed_kn: 10}
          - {east_m: 1300, north_m: 200, speed_kn: 10}
  - name: turns-03dps
    what: "slow turns at 0.3°/s"
    scenario: {own_ship: {max_rate_of_turn_deg_s: 0.3}}

  # Faults.
  - name: gnss-outage-90s
    what: "GNSS outage 90 s (60-150 s), set-2 IMU"
    outage_end_s: 150
    scenario: {imu: {noise: set2}, gnss: {outages: [{start_s: 60, duration_s: 90}]}}
  - name: gnss-outage-90s-log
    what: "the same outage with a speed log (VHW 1 Hz, 0.1 kn, 1 % scale error), current 1.5 kn across, leeway 1.5°"
    outage_end_s: 150
    scenario:
      imu: {noise: set2}
      gnss: {outages: [{start_s: 60, duration_s: 90}]}
      speed_log: {enabled: true, sigma_kn: 0.1, scale_error: 0.01, p_s_sl_m: [60, 0, 0]}
      water: {current_set_deg: 350, current_drift_kn: 1.5, leeway_deg: 1.5}
  - name: gnss-outage-180s
    what: "GNSS outage 180 s (50-230 s)"
    outage_end_s: 230
    scenario: {gnss: {outages: [{start_s: 50, duration_s: 180}]}}
  - name: gnss-jump
    what: "GNSS jumps 60 m east for 20 s at 100 s"
    scenario: {gnss: {jumps: [{start_s: 100, duration_s: 20, east_m: 60}]}}
  - name: gnss-drift-1mps
    what: "a spoofer walks the fix 1 m/s north (across the track) for 120 s at 60 s, velocity to match, built up over 20 s"
    scenario: {gnss: {drifts: [{start_s: 60, duration_s: 120, ramp_s: 20, north_m_s: 1.0}]}}
  - name: gnss-outage-300s-log
    what: "GNSS outage 300 s (30-330 s of a 360 s voyage), set-2 IMU, the speed log and water of gnss-outage-90s-log"
    outage_end_s: 330
    scenario:
      duration_s: 360
      imu: {noise: set2}
      gnss: {outages: [{start_s: 30, duration_s: 300}]}
      speed_log: {enabled: true, sigma_kn: 0.1, scale_error: 0.01, p_s_sl_m: [60, 0, 0]}
      water: {current_set_deg: 350, current_drift_kn: 1.5, leeway_deg: 1.5}
  - name: heading-frozen
    what: "heading frozen 30 s at 100 s (in the turn)"
    scenario: {heading: {freezes: [{start_s: 100, duration_s: 30}]}}
  - name: heading-dead
    what: "heading sends nothing for 60 s at 80 s"
    scenario: {heading: {outages: [{start_s: 80, duration_s: 60}]}}
  - name: imu-gaps
    what: "IMU gaps of 0.5 s at 90 s and 3 s at 150 s"
    scenario: {imu: {gaps: [{start_s: 90, duration_s: 0.5}, {start_s: 150, duration_s: 3}]}}

  # The ship's own motion sensor (MRU, INS, autopilot) instead of, or beside,
  # the box's IMU: roll 5° 8 s as the ferry's.
  - name: mru-pashr-no-imu
    what: "no IMU; MRU PASHR 25 Hz (0.01° white, 0.03° slow error) with heading, GNSS 5 Hz; roll 5° 8 s"
    scenario:
      imu: {enabled: false}
      heading: {enabled: false}
      mru: {enabled: true, sentence: pashr, heading: true, heading_sigma_deg: 0.1}
      own_ship: {motion: {roll_deg: [{amplitude: 5, period_s: 8}], pitch_deg: [{amplitude: 1.5, period_s: 6, phase_deg: 60}],
                          heave_m: [{amplitude: 1, period_s: 7}]}}
  - name: mru-xdr-no-imu
    what: "no IMU; autopilot XDR pitch/roll 10 Hz (0.1° white, 0.3° slow error) on 4800 Bd, THS 10 Hz; roll 5° 8 s"
    scenario:
      imu: {enabled: false}
      mru: {enabled: true, sentence: xdr, talker: AP, rate_hz: 10, baud: 4800, latency_ms: 50, sigma_deg: 0.1,
            bias_sigma_deg: 0.3}
      own_ship: {motion: {roll_deg: [{amplitude: 5, period_s: 8}], pitch_deg: [{amplitude: 1.5, period_s: 6, phase_deg: 60}],
                          heave_m: [{amplitude: 1, period_s: 7}]}}
  - name: mru-pashr-icm42688p
    what: "ICM-42688-P and the MRU PASHR of mru-pashr-no-imu (roll and pitch aid the IMU); roll 5° 8 s"
    scenario:
      imu: {noise: icm42688p}
      mru: {enabled: true, sentence: pashr}
      own_ship: {motion: {roll_deg: [{amplitude: 5, period_s: 8}], pitch_deg: [{amplitude: 1.5, period_s: 6, phase_deg: 60}],
                          heave_m: [{amplitude: 1, period_s: 7}]}}
