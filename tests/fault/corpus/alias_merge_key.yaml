base: &b {shape: prism}
specimen:
  <<: *b
