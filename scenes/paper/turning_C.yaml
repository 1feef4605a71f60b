# Turning motion, condition C of Li, Gu & Zhu (2025), Table 5:
#   Hs 1.25 m, peak frequency 0.84 rad/s, current 0.1 m/s toward 0 deg
#   (the paper's "following" current "aligned with the wave direction"; here it runs
#   along the wave axis but against the waves, see docs/model.md, wave direction).
# Rudder +20 deg for 100 s, then -50 deg (the paper's Eq. 44 schedule).
# Reproduces the condition-C curves of Figures 13-17 and row C of Table 6
# (mean and standard deviation of u, v and yaw rate per rudder phase).
sim:
  duration_s: 200
  dt_s: 0.01
  seed: 1
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 1.25
  peak_frequency_rad_s: 0.84
  gamma: 3.3
  direction_deg: 180            # waves travel toward south: head seas at heading 0 (docs/model.md)
  components: 128

current:
  speed_m_s: 0.1
  direction_deg: 0
  profile: power_law

control:
  schedule: [[0, 20], [100, -50]]

render:
  camera: top
  width: 1280
  height: 720
  fps: 30
