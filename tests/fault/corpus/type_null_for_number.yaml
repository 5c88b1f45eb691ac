mesostructure:
  d_max_mm:
