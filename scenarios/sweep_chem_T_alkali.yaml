# Chemistry only: ASR kinetics over a temperature x alkali grid, 33 x 61 = 2013 points,
# in seconds: `outputs: table` integrates every variant in this process (no folder per
# variant, no resume) into sweep.csv (final reaction degree and expansion estimate, Larive
# fit) and curves.csv.  The base is chem_ctp_38C.yaml on a 40 mm cube (a few dozen
# aggregates) with monthly output rows.  With a temperature swept, summary.json and
# arrhenius.csv give the apparent activation energies of tau_c and tau_l per alkali content.
#   lasr sweep scenarios/sweep_chem_T_alkali.yaml -o out/sweep_chem_T_alkali
base: chem_ctp_38C.yaml
outputs: table
set:
  specimen.size_mm: [40, 40, 40]
  time.output_interval_days: 30
grid:
  environment.temperature_C: [10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5, 30, 32.5, 35, 37.5, 40, 42.5, 45, 47.5, 50, 52.5, 55, 57.5, 60, 62.5, 65, 67.5, 70, 72.5, 75, 77.5, 80, 82.5, 85, 87.5, 90]
  asr.alkali_kg_m3: [2, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9, 4, 4.1, 4.2, 4.3, 4.4, 4.5, 4.6, 4.7, 4.8, 4.9, 5, 5.1, 5.2, 5.3, 5.4, 5.5, 5.6, 5.7, 5.8, 5.9, 6, 6.1, 6.2, 6.3, 6.4, 6.5, 6.6, 6.7, 6.8, 6.9, 7, 7.1, 7.2, 7.3, 7.4, 7.5, 7.6, 7.7, 7.8, 7.9, 8]
