specimen:
  shape: prism: cylinder
