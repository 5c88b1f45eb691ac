mesostructure:
  d_max_mm: .inf
