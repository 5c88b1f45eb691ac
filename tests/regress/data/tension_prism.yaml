# Direct tension of a small concrete prism with the LDPM cracking law: a copy of
# scenarios/tension_prism_ldpm.yaml (40 x 40 x 80 mm, d 6-10 mm, seed 3, Cusatis 2011 part2,
# glued platens, displacement control through the peak until the load has fallen to half of
# it), kept here so that the regression gold does not move when the shipped scene is edited.
# Gold: tests/regress/gold/tension_prism.csv and .json (test_mech_tension_gold.py); the
# equilibrium tolerance is set explicitly (its default).  About 0.5 s of CPU.
physics:
  mechanics: ldpm
  chemistry: false
specimen:
  shape: prism
  size_mm: [40, 40, 80]
mesostructure:
  d_min_mm: 6
  d_max_mm: 10
  seed: 3
material:
  parameter_set: part2
boundary:
  platens: fixed
test:
  kind: tension
  strain_step: 2.0e-5
  max_strain: 2.0e-3
  stop_fraction: 0.5
solver:
  dynamic_rtol: 1.0e-5
output:
  fields: false
  plot: false
