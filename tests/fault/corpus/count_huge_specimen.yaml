specimen:
  size_mm: [99999, 99999, 99999]
