mesostructure:
  fuller_exponent: nan
