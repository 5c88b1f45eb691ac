mesostructure:
  max_attempts: 1000000000
