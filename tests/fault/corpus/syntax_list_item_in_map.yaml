specimen:
  shape: prism
  - 100
