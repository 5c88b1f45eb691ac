%YAML 1.1
--- # Seed: a directive, a document marker, quoted text and comments.
specimen:
  shape: 'prism'       # single-quoted enum
  size_mm:
    - 100
    - 100
    - 100
mesostructure:
  source: "data/cube\u0032\u0030"  # escapes in a double-quoted string
...
