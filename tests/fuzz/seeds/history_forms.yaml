# Seed: every history form (table, sinusoid, constant) and a cylinder.
specimen:
  shape: cylinder
  diameter_mm: 75
  height_mm: 150
environment:
  temperature_C: [[0, 20], [28, 38], [365.5, 38]]
  relative_humidity: {mean: 0.8, amplitude: 0.1, period_days: 365, phase_days: 30}
time:
  end_days: 400
  output_interval_days: 10
