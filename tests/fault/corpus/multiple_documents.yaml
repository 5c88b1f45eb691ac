specimen:
  shape: prism
---
specimen:
  shape: cylinder
