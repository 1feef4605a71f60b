# The sea states of the Yangjiang sea area (Guangdong), 2021-2022, as Li, Gu
# & Zhu (2025, J. Mar. Sci. Eng. 13, 2272) give them: Table 4, the joint
# distribution of significant wave height and wave period (percent of the
# time), as a scatter diagram, and Table 3, the monthly frequency of each
# Hs grade, as monthly weights. 18 bins x 8 seeds x 600 s:
#   glidesim sweep scenes/climate/yangjiang_2021_2022.yaml -o out/yangjiang
# writes results.csv and climate.json (expected speed over the year, the
# probability of a slow sea state, slack and snap loads, by month too).
#
# Choices the tables leave open (docs/sweeps.md, "The shipped climate"):
# - Table 4's T is read as the JONSWAP peak period (sea.peak_period_s);
#   the paper says only "wave period".
# - Open-ended classes are closed: Hs > 4.0 m as [4.0, 5.0] m, T > 8 s as
#   [8, 10] s. Each bin runs at its centre.
# - Blank cells of Table 4 (grade 4 and 5 at T 2-4 s) are bins of weight 0
#   and are left out. The table sums to 99.92 %; weights are normalised.
# - Table 3: months follow the paper's columns; its grade-3 March cell is
#   blank (read as 0; the grade-3 months then sum to 6.51 %, not the 6.71 %
#   of its annual column). For grades 4 and 5 the text of the paper we have
#   does not place its few entries in months, so they are not in the
#   monthly weights: a month's expectation is over grades 1-3 (98.95 % of
#   the year).
base: base_heading_20.yaml
set:
  sim.duration_s: 600
seed: 2021
seeds: 8
scatter:
  hs_key: sea.hs_m
  period_key: sea.peak_period_s
  speed_threshold_m_s: 0.2
  bins:
    # grade 1, Hs 0.1-0.5 m
    - {hs_m: [0.1, 0.5], period_s: [2, 4], weight: 7.12}
    - {hs_m: [0.1, 0.5], period_s: [4, 6], weight: 9.08}
    - {hs_m: [0.1, 0.5], period_s: [6, 8], weight: 1.59}
    - {hs_m: [0.1, 0.5], period_s: [8, 10], weight: 0.27}
    # grade 2, Hs 0.5-1.25 m
    - {hs_m: [0.5, 1.25], period_s: [2, 4], weight: 6.17}
    - {hs_m: [0.5, 1.25], period_s: [4, 6], weight: 46.66}
    - {hs_m: [0.5, 1.25], period_s: [6, 8], weight: 20.58}
    - {hs_m: [0.5, 1.25], period_s: [8, 10], weight: 0.77}
    # grade 3, Hs 1.25-2.5 m
    - {hs_m: [1.25, 2.5], period_s: [2, 4], weight: 0.01}
    - {hs_m: [1.25, 2.5], period_s: [4, 6], weight: 1.29}
    - {hs_m: [1.25, 2.5], period_s: [6, 8], weight: 4.51}
    - {hs_m: [1.25, 2.5], period_s: [8, 10], weight: 0.90}
    # grade 4, Hs 2.5-4.0 m
    - {hs_m: [2.5, 4.0], period_s: [4, 6], weight: 0.04}
    - {hs_m: [2.5, 4.0], period_s: [6, 8], weight: 0.45}
    - {hs_m: [2.5, 4.0], period_s: [8, 10], weight: 0.29}
    # grades 5-9, Hs > 4.0 m
    - {hs_m: [4.0, 5.0], period_s: [4, 6], weight: 0.01}
    - {hs_m: [4.0, 5.0], period_s: [6, 8], weight: 0.04}
    - {hs_m: [4.0, 5.0], period_s: [8, 10], weight: 0.14}
  months:
    # Table 3, percent of the two years, per Hs grade 1, 2, 3
    hs_bands_m: [[0.1, 0.5], [0.5, 1.25], [1.25, 2.5]]
    january: [0.40, 9.07, 0.03]
    february: [0.18, 7.84, 0.56]
    march: [2.05, 7.44, 0]
    april: [2.94, 6.04, 0.19]
    may: [0.94, 8.53, 0.01]
    june: [0.79, 1.70, 0.50]
    july: [3.46, 4.84, 0.68]
    august: [3.23, 3.71, 0.93]
    september: [2.57, 2.91, 0.03]
    october: [0.62, 6.26, 1.64]
    november: [0.66, 8.32, 0.20]
    december: [0.25, 7.49, 1.74]
