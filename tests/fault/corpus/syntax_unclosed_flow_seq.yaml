specimen:
  size_mm: [100, 100
mesostructure:
  d_max_mm: 12
