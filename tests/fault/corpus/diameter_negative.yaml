specimen:
  shape: cylinder
  diameter_mm: -130
