# A sweep small enough for the tests: 2 rudder angles x 4 seeds, 3 s each.
base: ../../scenes/sweeps/base_B_straight.yaml
set:
  sim.duration_s: 3
seeds: 4
axes:
  - key: control.rudder_deg
    values: [-20, 20]
