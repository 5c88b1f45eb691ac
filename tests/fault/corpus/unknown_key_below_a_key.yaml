specimen:
  shape.kind: prism
