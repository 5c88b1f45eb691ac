# Mesostructure of an ASTM C1293 concrete prism, 75 x 75 x 285 mm (lasr mesh).
specimen:
  shape: prism
  size_mm: [75, 75, 285]
mesostructure:
  d_min_mm: 6
  d_max_mm: 12
  fuller_exponent: 0.5
  cement_kg_m3: 420
  water_cement_ratio: 0.45
  air_fraction: 0.03
  seed: 1
