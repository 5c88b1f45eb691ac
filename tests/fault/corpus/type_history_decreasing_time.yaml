environment:
  temperature_C: [[0, 20], [30, 38], [10, 38]]
