# Elastic cylinder (80 x 120 mm, d 8-12) with no gel and a uniform imposed eigenstrain:
# the restraining-ring verification scene of tests/verify/test_coupled_physics.py.
physics: {mechanics: elastic, chemistry: true}
specimen: {shape: cylinder, diameter_mm: 80, height_mm: 120}
mesostructure: {d_min_mm: 8, d_max_mm: 12, cement_kg_m3: 420, water_cement_ratio: 0.45, seed: 3}
time: {end_days: 10, output_interval_days: 10}
asr: {alkali_kg_m3: 0}
loading: {imposed_eigenstrain: 0.001}
output: {fields: false, plot: false}
