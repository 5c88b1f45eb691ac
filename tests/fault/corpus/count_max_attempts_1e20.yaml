mesostructure:
  max_attempts: 100000000000000000000
