# A second bundled voyage (make demo), placed in a real chart: NOAA ENC
# US5WA22M (Commencement Bay, Tacoma, WA; edition 40, update 4; IALA B), the
# cell tests/data/enc holds. The simulator takes its buoys, beacons, lights,
# coastline and shoreline constructions from the cell, and own ship sails the
# test route tests/data/routes/commencement-bay-inbound.rtz from waypoint 4
# ("Foss approach") at the middle of each leg's planned speed window; the box
# is given the same cell, and the route by the simulated ECDIS (RTE/WPL), so one chart drives the simulated camera
# and the overlay. An outbound AIS ship passes to port, a tug on AIS and
# radar and a skiff on radar only cross ahead, a SAR aircraft crosses at
# 300 m, one charted buoy also sends AIS type 21 and a virtual AIS aid marks
# a shoal. The cell's positions are NOAA's; the route is a test route, NOT
# FOR NAVIGATION. Sensors as the sample voyage (dissertation parameter set 1).
version: 1
name: commencement-bay
seed: 20261221
duration_s: 120
start_utc: "2026-06-01T20:00:00Z"
origin: [47.2815, -122.4380, 0.0]

own_ship:
  length_m: 180
  beam_m: 30
  draft_m: 10
  max_rate_of_turn_deg_s: 0.6
  rot_ramp_s: 6
  route_file: ../../tests/data/routes/commencement-bay-inbound.rtz
  route_from_id: 4
  motion:
    roll_deg: [{amplitude: 1.5, period_s: 11, phase_deg: 0}, {amplitude: 0.4, period_s: 7, phase_deg: 40}]
    pitch_deg: [{amplitude: 0.5, period_s: 8, phase_deg: 90}]
    heave_m: [{amplitude: 0.3, period_s: 9, phase_deg: 10}]
    yaw_deg: [{amplitude: 0.3, period_s: 15, phase_deg: 0}]

chart:
  path: ../../tests/data/enc/US5WA22M/US5WA22M.000
  radius_m: 5000
  land_height_m: 10
  ais:
    - {name: "Commencement Bay Shoal Lighted Buoy A", mmsi: 993672001}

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
  port: ais
  baud: 38400
radar:
  enabled: true
  port: radar
  baud: 4800
  interval_s: 2.5
  range_sigma_m: 10
  bearing_sigma_deg: 0.3
  tracks:
    - {target: SKIFF}
    - {target: TUG BRIX}

# The ECDIS sends the route (WPL, RTE) every 10 s and the leg (RMB) each
# second: the box, given no route file, follows the route it sends.
ecdis:
  enabled: true
  port: ecdis
  baud: 4800
  route_id: CB-INBOUND

# World frame: east/north of the origin (waypoint 4). Own ship steers 124 deg
# for waypoint 5, 1.1 km ahead.
targets:
  - name: MV RAINIER                 # outbound, passes 250 m to port
    mmsi: 367001234
    class: A
    callsign: WDA1234
    ship_type: 70
    length_m: 190
    beam_m: 32
    route:
      - {east_m: 1385, north_m: -633, speed_kn: 9}
      - {east_m: -690, north_m: 767, speed_kn: 9}
  - name: TUG BRIX                   # AIS and radar: one symbol
    mmsi: 367005678
    class: A
    callsign: WDB5678
    ship_type: 52
    length_m: 30
    beam_m: 10
    route:
      - {east_m: 1100, north_m: -1000, speed_kn: 6}
      - {east_m: 500, north_m: 100, speed_kn: 6}
  - name: SKIFF                      # no AIS: radar and camera only
    ais: false
    length_m: 7
    beam_m: 2.5
    ship_type: 37
    route:
      - {east_m: 450, north_m: -520, speed_kn: 4}
      - {east_m: 750, north_m: -150, speed_kn: 4}
  - name: RESCUE 6                   # crosses ahead, south to north
    kind: sar_aircraft
    mmsi: 111366006
    altitude_m: 300
    route:
      - {east_m: 1245, north_m: -2692, speed_kn: 90}
      - {east_m: 1245, north_m: 5000, speed_kn: 90}

aids:
  # A virtual AIS aid (nothing to see) on the shoal east of buoy A; the
  # chart's aids come from chart.path.
  - {name: "VIRTUAL SHOAL", category: isolated_danger, region: B, east_m: 700, north_m: -900, mmsi: 993672099, virtual: true}

visual:
  condition: clear
  visibility_m: 15000
  wave_height_m: 0.4
  wave_direction_deg: 160
  sun_elevation_deg: 55
  sun_azimuth_deg: 190
