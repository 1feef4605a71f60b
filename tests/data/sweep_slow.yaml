# The tiny sweep with cases long enough (a few tenths of a second each) to
# interrupt one in the middle.
base: ../../scenes/sweeps/base_B_straight.yaml
set:
  sim.duration_s: 120
  sim.output_period_s: 1
seeds: 4
axes:
  - key: control.rudder_deg
    values: [-20, 20]
