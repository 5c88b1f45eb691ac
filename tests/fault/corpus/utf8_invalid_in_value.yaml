specimen:
  shape: priÃsm
