mesostructure:
  d_max_mm: "nan"
