mesostructure:
  d_max_mm: "12"
