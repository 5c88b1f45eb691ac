mesostructure:
  d_max_mm: 1e400
