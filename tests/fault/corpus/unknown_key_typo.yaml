mesostructure:
  d_mni_mm: 4
