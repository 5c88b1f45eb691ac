# Unconfined compression of a small concrete cube with the LDPM cracking law (Cusatis 2011,
# parameter set part2): sliding (frictionless) platens push the top face (z+) toward the
# bottom one under displacement control, through the peak and down the softening branch
# until the load has fallen to half of it (test.stop_fraction; or 0.5 % strain), on the
# default pseudo-dynamic equilibrium path (README "Equilibrium with the cracking law").
# series.csv: the load-displacement curve; summary.json: test.peak_load_N,
# test.strength_MPa (compressive strength), test.E_MPa (initial modulus, uniaxial stress),
# test.end_reason (softened).  Run time: BENCHMARKS.md "Pseudo-dynamic equilibrium".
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
  max_strain: 5.0e-3
  stop_fraction: 0.5
  modulus_steps: 1
  max_cuts: 4
