# Unconfined compression of the small cube of scenarios/compression_cube_ldpm.yaml (50 mm,
# d 6-10 mm, seed 1, Cusatis 2011 part2, sliding platens), shortened for the regression test:
# the platen stops at 0.18 % strain, two steps past the peak (about 27.6 MPa at 0.16 %), so
# the run takes a sixth of the full test's time (the descending branch down to half the peak
# is what makes the full test slow).  Gold: tests/regress/gold/compression_cube_peak.csv and
# .json (test_mech_compression_gold.py); the equilibrium tolerance is set explicitly (its
# default).  About 6 s of CPU (the full test: about 37 s).
physics:
  mechanics: ldpm
  chemistry: false
specimen:
  shape: prism
  size_mm: [50, 50, 50]
mesostructure:
  d_min_mm: 6
  d_max_mm: 10
  seed: 1
material:
  parameter_set: part2
boundary:
  platens: sliding
test:
  kind: compression
  strain_step: 1.0e-4
  max_strain: 1.8e-3
  stop_fraction: 0.5
  modulus_steps: 1
  max_cuts: 4
solver:
  dynamic_rtol: 1.0e-5
output:
  fields: false
  plot: false
