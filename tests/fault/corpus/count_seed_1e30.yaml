mesostructure:
  seed: 1e30
