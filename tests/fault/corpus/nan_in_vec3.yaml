specimen:
  size_mm: [100, .NaN, 100]
