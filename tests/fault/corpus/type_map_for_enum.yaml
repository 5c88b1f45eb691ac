specimen:
  shape: {kind: prism}
