specimen:
  shape: !!python/object:os.system prism
