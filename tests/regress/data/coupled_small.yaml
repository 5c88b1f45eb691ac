# A small coupled ASR scene for the regression and physics tests: a 60 x 60 x 120 mm
# prism, d 8-12 mm (about 400 particles), 38 degC, 5.25 kg/m3, 200 days.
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
  output_interval_days: 20
environment:
  temperature_C: 38
asr:
  alkali_kg_m3: 5.25
output:
  fields: true
  field_every: 1
  plot: false
