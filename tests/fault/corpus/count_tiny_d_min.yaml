specimen:
  size_mm: [100, 100, 100]
mesostructure:
  d_min_mm: 0.01
