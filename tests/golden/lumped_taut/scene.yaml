# Golden case "lumped_taut": the lumped-mass umbilical (20 segments) in condition A (Hs 0.5 m,
# peak 1.0 rad/s), taut all along at 8.0 and 8.5 s, seen from the umbilical camera: a smooth tube
# through the simulated nodes, each segment coloured by its own tension.
# Remake the baseline only on purpose: glidesim golden --update lumped_taut
sim:
  duration_s: 9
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
  start_s: 8.0
  end_s: 8.5
