specimen:
  shape: prism
specimen:
  size_mm: [100, 100, 100]
