specimen:
  shape: À¯prism
