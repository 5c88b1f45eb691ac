# Mesostructure of a 100 mm concrete cube (lasr mesh); d 6-12 mm meshes in about a second.
specimen:
  shape: prism
  size_mm: [100, 100, 100]
mesostructure:
  d_min_mm: 6
  d_max_mm: 12
  fuller_exponent: 0.5
  cement_kg_m3: 300
  water_cement_ratio: 0.5
  air_fraction: 0.03
  seed: 1
