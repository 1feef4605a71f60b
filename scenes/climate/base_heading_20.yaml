# Base scene of the Yangjiang climate sweep: the paper's heading-keeping
# task (PID to a 20 deg heading, waves travelling south so that heading 0
# meets them head on; Li, Gu & Zhu 2025, Section 4.2) with the sea state left
# to the sweep: sea.hs_m and sea.peak_period_s come from the scatter bins.
sim:
  duration_s: 600
  dt_s: 0.01
  seed: 1
  output_period_s: 0.5

sea:
  spectrum: jonswap
  hs_m: 0.875
  peak_period_s: 5
  gamma: 3.3
  direction_deg: 180
  components: 128

control:
  heading_target_deg: 20
