mesostructure:
  seed: 1.5
