# Uniaxial compression of a 100 mm cube with elastic facets (E0, alpha): sliding (frictionless)
# platens impose an axial strain of -1e-4; summary.json reports the macroscopic elastic.E_MPa
# and elastic.nu (affine estimate E0 (2 + 3 alpha)/(4 + alpha) = 0.647 E0, nu = 0.176).
physics:
  mechanics: elastic
  chemistry: false
specimen:
  shape: prism
  size_mm: [100, 100, 100]
mesostructure:
  d_min_mm: 8
  d_max_mm: 16
  seed: 1
material:
  E0_MPa: 43748
  alpha: 0.25
boundary:
  platens: sliding
loading:
  axial_strain: -1.0e-4
solver:
  linear: auto
