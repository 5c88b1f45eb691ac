# The default coupled free expansion (free_expansion_38C.yaml) at 23, 38, 60 and 80 degC:
# expansion curves, Larive fits and the Arrhenius check (summary.json, arrhenius.csv:
# apparent activation energies of tau_c and tau_l from ln tau against 1/T).
#   lasr sweep scenarios/sweep_temperature.yaml -o out/sweep_temperature -j 2
base: free_expansion_38C.yaml
grid:
  environment.temperature_C: [23, 38, 60, 80]
