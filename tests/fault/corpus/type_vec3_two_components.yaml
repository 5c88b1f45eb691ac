specimen:
  size_mm: [100, 100]
