# Direct tension of a small concrete prism with the LDPM cracking law (Cusatis 2011,
# parameter set part2: facet tensile strength 4.03 MPa): glued rigid platens pull the top face
# (z+) away from the bottom one under displacement control, through the peak and the
# softening branch until the load has fallen to half of the peak.  series.csv: the
# load-displacement curve; summary.json: test.peak_load_N, test.strength_MPa,
# test.E_apparent_MPa (initial modulus with glued platens).  Run time: BENCHMARKS.md
# "Pseudo-dynamic equilibrium".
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
