# Golden case "underwater": underwater camera looking up at the glider, moderate sea
# Small frames, two of them, so the baseline stays small and the check fast.
# Remake the baseline only on purpose: glidesim golden --update underwater
sim:
  duration_s: 9
  dt_s: 0.01
  seed: 3
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 1.25
  peak_frequency_rad_s: 0.84
  gamma: 3.3
  direction_deg: 0
  components: 128

control:
  rudder_deg: 0

render:
  camera: underwater
  width: 192
  height: 108
  fps: 2
  start_s: 8.0
  end_s: 8.5
