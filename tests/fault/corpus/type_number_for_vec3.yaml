specimen:
  size_mm: 100
