mesostructure:
  d_min_mm: -.inf
