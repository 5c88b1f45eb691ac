# The small coupled ASR scene of the regression tests (tests/regress/data/coupled_small.yaml:
# 60 x 60 x 120 mm prism, d 8-12 mm, 361 particles, 38 degC, 200 days) with output every
# 10 days, fields every second row and a checkpoint every fifth coupling step, for the
# checkpoint/restart tests.
physics:
  mechanics: elastic
  chemistry: true
specimen:
  shape: prism
  size_mm: [60, 60, 120]
mesostructure:
  d_min_mm: 8
  d_max_mm: 12
  cement_kg_m3: 420
  water_cement_ratio: 0.45
  seed: 7
time:
  end_days: 200
  output_interval_days: 10
environment:
  temperature_C: 38
asr:
  alkali_kg_m3: 5.25
output:
  fields: true
  field_every: 2
  plot: false
checkpoint:
  every_steps: 5
  every_minutes: 0
