# Multon & Toutlemonde (2006) restraint cylinders: diameter 130 mm, height 240 mm, sealed at
# 38 degC for 450 days with boosted alkali.  loading.axial_stress_MPa sets the sustained
# axial compression (0, 10 or 20 MPa in the experiments): `--set loading.axial_stress_MPa=10`;
# the passive steel rings of the experiments (3 or 5 mm): `--set loading.ring_thickness_mm=3`.
# With the elastic facet law the response superposes linearly; the reduction of axial
# expansion under load needs the cracking facet law.
physics:
  mechanics: elastic
  chemistry: true
specimen:
  shape: cylinder
  diameter_mm: 130
  height_mm: 240
mesostructure:
  d_min_mm: 8
  d_max_mm: 16
  fuller_exponent: 0.5
  cement_kg_m3: 410
  water_cement_ratio: 0.5
  air_fraction: 0.03
  seed: 1
time:
  end_days: 450
  output_interval_days: 10
environment:
  temperature_C: 38
  relative_humidity: 1
asr:
  alkali_kg_m3: 6
loading:
  axial_stress_MPa: 0
