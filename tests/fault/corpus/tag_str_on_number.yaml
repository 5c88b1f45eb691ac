mesostructure:
  seed: !!str 5
