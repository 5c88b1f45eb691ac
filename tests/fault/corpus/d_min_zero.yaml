mesostructure:
  d_min_mm: 0
