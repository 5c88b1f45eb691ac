specimen:
  diameter_mm: &d 100
  height_mm: *d
