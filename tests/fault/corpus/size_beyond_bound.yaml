specimen:
  size_mm: [100, 100, 1e6]
