# Golden case "slack_umbilical": side camera, rough sea (Hs 2 m); at 1.5 and 2.0 s the umbilical is slack (drawn bowed, dashed)
# Small frames, two of them, so the baseline stays small and the check fast.
# Remake the baseline only on purpose: glidesim golden --update slack_umbilical
sim:
  duration_s: 3
  dt_s: 0.01
  seed: 3
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 2.0
  peak_frequency_rad_s: 0.84
  gamma: 3.3
  direction_deg: 0
  components: 128

control:
  rudder_deg: 0

render:
  camera: side
  width: 192
  height: 108
  fps: 2
  start_s: 1.5
  end_s: 2.0
