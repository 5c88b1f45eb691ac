# The default main job: coupled ASR free expansion of a concrete prism at 38 degC.
# An ASTM C1293-size prism (75 x 75 x 285 mm, d 6-12 mm: about 2 000 particles) stored over
# water (RH 1) with 5.25 kg/m3 Na2Oeq alkali, elastic facets, only the rigid-body modes
# removed; one year.  series.csv gives the axial, lateral and volumetric ASR expansion.
physics:
  mechanics: elastic
  chemistry: true
specimen:
  shape: prism
  size_mm: [75, 75, 285]
mesostructure:
  d_min_mm: 6
  d_max_mm: 12
  fuller_exponent: 0.5
  cement_kg_m3: 420
  water_cement_ratio: 0.45
  air_fraction: 0.03
  seed: 1
time:
  end_days: 365
  output_interval_days: 7
environment:
  temperature_C: 38
  relative_humidity: 1
asr:
  alkali_kg_m3: 5.25
loading:
  axial_stress_MPa: 0
solver:
  linear: auto
