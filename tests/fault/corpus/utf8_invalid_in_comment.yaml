specimen:
  shape: prism # café
