specimen:
  shape: prism
colour: red
