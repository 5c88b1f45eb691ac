# Verification: a free 75x75x150 mm prism with the uniform normal eigenstrain 1e-3 on every
# facet and only the six rigid-body modes removed.  Exact answer: u = e (x - x_anchor),
# theta = 0, every traction zero, eps_axial = eps_lateral = 1e-3, eps_vol = 3e-3.
physics:
  mechanics: elastic
  chemistry: false
specimen:
  shape: prism
  size_mm: [75, 75, 150]
mesostructure:
  d_min_mm: 6
  d_max_mm: 12
  seed: 1
material:
  E0_MPa: 43748
  alpha: 0.25
boundary:
  platens: none
loading:
  imposed_eigenstrain: 1.0e-3
solver:
  linear: auto
