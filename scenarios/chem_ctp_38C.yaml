# Chemistry only (no mesh): ASR kinetics of every aggregate of an ASTM C1293 concrete prism
# (75 x 75 x 285 mm, the mix and sizes of mesh_prism_c1293.yaml) under concrete-prism-test
# conditions: 38 degC over water (RH 1), alkali boosted to 1.25 % of 420 kg/m3 cement
# = 5.25 kg/m3 Na2Oeq, two years.  series.csv: reaction degree, imbibed water, mean dD/D and
# eps_free_est, an estimate of the free linear expansion (see models/README.md).
physics:
  mechanics: none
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
  end_days: 730
  output_interval_days: 7
environment:
  temperature_C: 38
  relative_humidity: 1
asr:
  alkali_kg_m3: 5.25
solver:
  cvode_rtol: 1.0e-6
