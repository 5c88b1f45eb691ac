specimen:
  shape: prism
# température élevée
mesostructure:
  seed: 2
