# Seed: dotted keys, flow maps, exponents, booleans, a kelvin history.
specimen.shape: prism
specimen.size_mm: [40, 40, 1.6e2]
mesostructure: {d_min_mm: 4, d_max_mm: 8, seed: 42, fuller_exponent: 0.45}
environment.temperature_K: 311.15
output.plot: false
physics: {mechanics: none, chemistry: true}
