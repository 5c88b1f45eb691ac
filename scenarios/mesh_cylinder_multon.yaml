# Mesostructure of Multon & Toutlemonde's restraint cylinder, diameter 130 mm, height 240 mm.
specimen:
  shape: cylinder
  diameter_mm: 130
  height_mm: 240
mesostructure:
  d_min_mm: 8
  d_max_mm: 16
  fuller_exponent: 0.5
  cement_kg_m3: 410
  water_cement_ratio: 0.5
  air_fraction: 0.03
  seed: 1
