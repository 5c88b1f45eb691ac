specimen:
  size_mm: [100, 0, 100]
