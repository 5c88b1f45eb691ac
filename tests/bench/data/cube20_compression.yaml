# Benchmark scene (BENCHMARKS.md, "Pseudo-dynamic equilibrium"): unconfined compression of
# the FreeCAD/Chrono LDPM pre-processor's 20 mm cube (tests/data/ldpm-preprocessor/cube20:
# 340 nodes, 11 988 facets) with the Cusatis 2011 Part II section 3 parameters, sliding
# platens under displacement control, to half the peak.  The same mesh and parameters
# are run by Chrono's LDPM module for the side-by-side comparison.
physics:
  mechanics: ldpm
  chemistry: false
specimen:
  shape: prism
  size_mm: [20, 20, 20]
mesostructure:
  source: ../../data/ldpm-preprocessor/cube20/LDPMgeo000
  d_min_mm: 3
material:
  parameter_set: part2
boundary:
  platens: sliding
test:
  kind: compression
  strain_step: 1.0e-4
  max_strain: 1.0e-2
  stop_fraction: 0.5
  modulus_steps: 1
  max_cuts: 6
