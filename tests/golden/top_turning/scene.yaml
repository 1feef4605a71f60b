# Golden case "top_turning": top camera, calm sea, rudder +20 deg (the turning track is drawn)
# Small frames, two of them, so the baseline stays small and the check fast.
# Remake the baseline only on purpose: glidesim golden --update top_turning
sim:
  duration_s: 7
  dt_s: 0.01
  seed: 3
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 0.5
  peak_frequency_rad_s: 1.0
  gamma: 3.3
  direction_deg: 0
  components: 128

control:
  rudder_deg: 20

render:
  camera: top
  width: 192
  height: 108
  fps: 2
  start_s: 6.0
  end_s: 6.5
