# Base scene of the example sweeps: condition B of Li, Gu & Zhu (2025),
# Table 5 (Hs 1.25 m, peak frequency 0.84 rad/s, no current), head seas at
# heading 0, rudder amidships. The sweep files vary one key at a time.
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
  rudder_deg: 0
