specimen:
  shape: cylinder
  diameter_mm: 3000
  height_mm: 6000
