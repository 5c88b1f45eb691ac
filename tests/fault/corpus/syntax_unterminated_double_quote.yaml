specimen:
  shape: "prism
