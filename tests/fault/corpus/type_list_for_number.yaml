mesostructure:
  d_max_mm: [1, 2]
