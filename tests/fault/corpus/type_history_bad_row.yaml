environment:
  temperature_C: [[0, 20], [30]]
