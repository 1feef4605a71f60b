# Rudder-angle sweep: condition B (Hs 1.25 m, 0.84 rad/s; Table 5 of Li, Gu &
# Zhu 2025) with a constant rudder from -50 to +50 deg in 10 deg steps, 4
# seeds each: how the speed and the yaw rate trade off against the angle.
#   glidesim sweep scenes/sweeps/rudder_angle.yaml -o out/rudder
#   glidesim plot out/rudder --figure sweep-scatter --x control.rudder_deg -o rudder.png
base: base_B_straight.yaml
set:
  sim.duration_s: 200
seeds: 4
axes:
  - key: control.rudder_deg
    range: [-50, 50, 10]
