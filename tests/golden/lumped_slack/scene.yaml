# Golden case "lumped_slack": the lumped-mass umbilical (20 segments) in condition B (Hs 1.25 m,
# peak 0.84 rad/s); at 29.1 and 29.6 s the float end is slack (tension 0 at the float) while the
# cable's own weight keeps the segments below taut: the top segment dashed in the slack style, the
# rest low-tension purple and curved, from the umbilical camera.
# Remake the baseline only on purpose: glidesim golden --update lumped_slack
sim:
  duration_s: 30.5
  dt_s: 0.01
  seed: 2
  output_period_s: 0.1

sea:
  spectrum: jonswap
  hs_m: 1.25
  peak_frequency_rad_s: 0.84
  gamma: 3.3
  direction_deg: 0
  components: 128

vehicle:
  umbilical:
    model: lumped
    segments: 20

control:
  rudder_deg: 0

render:
  camera: umbilical
  width: 320
  height: 180
  fps: 2
  start_s: 29.1
  end_s: 29.6
