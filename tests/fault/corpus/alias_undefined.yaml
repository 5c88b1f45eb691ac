specimen:
  shape: *nope
