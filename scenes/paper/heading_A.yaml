# Heading keeping with the PID controller, condition A of Li, Gu & Zhu
# (2025), Table 5:
#   Hs 0.5 m, peak frequency 1.0 rad/s, no current.
# Target heading 20 deg for 200 s. Reproduces the condition-A curves of
# Figures 18-19 and row A of Table 7 (heading MAE of SF and SG, rudder MV).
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
  heading_target_deg: 20

render:
  camera: follow
  width: 1280
  height: 720
  fps: 30
