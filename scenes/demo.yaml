# Quick-start scene: the wave glider in condition B of Li, Gu & Zhu (2025),
# Table 5 (Hs 1.25 m, peak frequency 0.84 rad/s, no current),
# turning one way, then harder the other way: rudder +20 deg, then -50 deg
# from t = 30 s. A 60 s version of scenes/paper/turning_B.yaml, rendered to
# an MP4 with a PNG every second (`make demo`, `glidesim render scenes/demo.yaml`).
sim:
  duration_s: 60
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

control:
  schedule: [[0, 20], [30, -50]]

render:
  width: 1280
  height: 720
  fps: 30
  camera: follow
  video: true
  png_every: 30
