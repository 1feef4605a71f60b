# Seed-scatter study: the paper's condition-B turning run (Table 5 and 6;
# rudder +20 deg then -50 deg) with 32 wave realisations, to see how far a
# single 200 s run's statistics are from their mean (docs/validation.md
# compares with the paper over 8 seeds).
#   glidesim sweep scenes/sweeps/seed_scatter.yaml -o out/seeds
#   glidesim plot out/seeds --figure sweep-scatter --x seed --y hs_realised_m -o hs.png
base: ../paper/turning_B.yaml
seed: 7
seeds: 32
