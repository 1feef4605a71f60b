# Three sea states; the middle one (Hs 20 m at 3 rad/s, far beyond the
# model) diverges within seconds, the others run.
base: ../../scenes/sweeps/base_B_straight.yaml
set:
  sim.duration_s: 5
axes:
  - zip:
      sea.hs_m: [1.25, 20, 0.5]
      sea.peak_frequency_rad_s: [0.84, 3, 1]
