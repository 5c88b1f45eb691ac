specimen:
  shape: prism
 size_mm: [100, 100, 100]
