# Wave-direction sweep: heading kept at 0 deg by the PID controller while the
# waves come from every 30 deg around the compass, at the paper's two sea
# states (Hs 0.5 m, Tp 6.28 s and Hs 1.25 m, Tp 7.48 s; Li, Gu & Zhu 2025,
# Section 4), 2 seeds each: the speed against the heading relative to the
# waves, as a sailing polar.
#   glidesim sweep scenes/sweeps/wave_direction.yaml -o out/direction
#   glidesim plot out/direction --figure speed-polar -o direction.png
base: ../climate/base_heading_20.yaml
set:
  sim.duration_s: 300
  control.heading_target_deg: 0
seeds: 2
axes:
  - zip:
      sea.hs_m: [0.5, 1.25]
      sea.peak_period_s: [6.28, 7.48]
  - key: sea.direction_deg
    range: [0, 330, 30]
