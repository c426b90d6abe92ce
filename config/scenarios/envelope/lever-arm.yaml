# A diagnosis, not a cell of the table: the ICM-42688-P on a straight line
# in calm water, with the GNSS antenna at different places relative to the
# IMU (docs/FUSION.md, 6a). `bridgebox envelope config/scenarios/envelope/lever-arm.yaml`
# On 2026-12-19 (4 seeds): roll outside 3 sigma 70 % with the antenna 60 m
# forward and 24 m up (the base), 0 % with it at the IMU, 0 % only above it,
# 0 % roll but 7.9 % heading only forward of it. The cause: the position
# taken from the first fix was not correlated with the attitude through the
# lever arm (alignment.cpp). Since 2026-12-20: 0 % on every axis in all four.
base: base.yaml
seeds: 4
cells:
  - name: lever-base
    what: "antenna 60 m forward, 24 m above the IMU"
    scenario:
      imu: {noise: icm42688p}
      own_ship:
        motion: {roll_deg: [], pitch_deg: [], heave_m: [], yaw_deg: []}
        route: [{east_m: 0, north_m: 0, speed_kn: 10}, {east_m: 3000, north_m: 0, speed_kn: 10}]
  - name: lever-none
    what: "antenna at the IMU"
    scenario:
      imu: {noise: icm42688p}
      own_ship:
        motion: {roll_deg: [], pitch_deg: [], heave_m: [], yaw_deg: []}
        route: [{east_m: 0, north_m: 0, speed_kn: 10}, {east_m: 3000, north_m: 0, speed_kn: 10}]
      gnss: {p_s_sa_m: [90, 0, 14]}
  - name: lever-up
    what: "antenna 24 m above the IMU"
    scenario:
      imu: {noise: icm42688p}
      own_ship:
        motion: {roll_deg: [], pitch_deg: [], heave_m: [], yaw_deg: []}
        route: [{east_m: 0, north_m: 0, speed_kn: 10}, {east_m: 3000, north_m: 0, speed_kn: 10}]
      gnss: {p_s_sa_m: [90, 0, 38]}
  - name: lever-forward
    what: "antenna 60 m forward of the IMU"
    scenario:
      imu: {noise: icm42688p}
      own_ship:
        motion: {roll_deg: [], pitch_deg: [], heave_m: [], yaw_deg: []}
        route: [{east_m: 0, north_m: 0, speed_kn: 10}, {east_m: 3000, north_m: 0, speed_kn: 10}]
      gnss: {p_s_sa_m: [150, 0, 14]}
