base: base_B_straight.yaml
axes:
  - key: control.rudder_deg
    range: [1, 1.0000000000001, 1e-15]
