# ASTM C1293-like concrete prism test: 75 x 75 x 285 mm prism over water at 38 degC,
# alkali boosted to 1.25 % of 420 kg/m3 cement = 5.25 kg/m3 Na2Oeq, two years, free
# expansion (elastic facets).  The C1293 criterion is 0.04 % expansion at one year.
physics:
  mechanics: elastic
  chemistry: true
specimen:
  shape: prism
  size_mm: [75, 75, 285]
mesostructure:
  d_min_mm: 5
  d_max_mm: 12
  fuller_exponent: 0.5
  cement_kg_m3: 420
  water_cement_ratio: 0.45
  air_fraction: 0.03
  seed: 1
time:
  end_days: 730
  output_interval_days: 14
environment:
  temperature_C: 38
  relative_humidity: 1
asr:
  alkali_kg_m3: 5.25
