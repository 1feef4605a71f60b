# Straight-line (longitudinal) motion, condition A of Li, Gu & Zhu (2025):
#   Hs 0.5 m, peak frequency 1.0 rad/s, no current (the sea of Wen's
#   study that the paper validates against).
# Rudder 0 for 200 s. Reproduces Figures 7 and 8 (vertical-plane motion and
# forward speed of SF and SG; the paper's mean longitudinal speed is 0.161 m/s
# over the first 100 s, against 0.17 m/s in Wen's work).
sim:
  duration_s: 200
  dt_s: 0.01
  seed: 1
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 0.5
  peak_frequency_rad_s: 1.0
  gamma: 3.3
  direction_deg: 180            # waves travel toward south: head seas at heading 0 (docs/model.md)
  components: 128

control:
  rudder_deg: 0

render:
  camera: side
  width: 1280
  height: 720
  fps: 30
