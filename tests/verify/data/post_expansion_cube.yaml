# A small coupled ASR cube with the LDPM cracking law, on the mesostructure of
# scenarios/compression_cube_ldpm.yaml (same specimen and mesostructure keys), for the
# post-expansion test (item 28, tests/verify/test_post_expansion_item28.py): free expansion
# at 38 degC, 5.25 kg/m3, into cracking; the compression scene then starts from its final
# state (initial_state.from_run).
physics: {mechanics: ldpm, chemistry: true}
specimen: {shape: prism, size_mm: [50, 50, 50]}
mesostructure: {d_min_mm: 6, d_max_mm: 10, seed: 1}
time: {end_days: 140, output_interval_days: 20}
environment: {temperature_C: 38}
asr: {alkali_kg_m3: 5.25}
output: {fields: false, plot: false}
