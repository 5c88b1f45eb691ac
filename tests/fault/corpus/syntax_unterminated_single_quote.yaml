specimen:
  shape: 'prism
mesostructure:
  seed: 3
