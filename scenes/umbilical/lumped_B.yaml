# The umbilical as a lumped-mass cable (docs/umbilical.md): the slack/snap case (condition B, Hs 1.25 m: slack and snap loads).
# Heading keeping at 20 deg as scenes/paper/heading_B.yaml, with the cable of
# docs/model.md 5 (20 segments, 0.3 kg/m, 15 mm, EA = k L = 3.5e6 N) in place
# of the paper's spring. Compare with the spring run of heading_B.yaml.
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

control:
  heading_target_deg: 20

vehicle:
  umbilical:
    model: lumped
    segments: 20
    mass_kg_m: 0.3
    diameter_m: 0.015
    damping_ratio: 1
    cd_normal: 1.2
    cd_tangential: 0.008
    ca_normal: 1.0

render:
  camera: umbilical
  width: 1280
  height: 720
  fps: 30
