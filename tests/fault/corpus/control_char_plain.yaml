specimen:
  shape: prism
