# Multon & Toutlemonde cylinder (multon_cylinder.yaml) under 0, 5, 10 and 20 MPa sustained
# axial compression: the axial expansion falls with the stress and the lateral one grows
# (sweep.csv: final_eps_axial, final_eps_lateral; Larive fit of eps_axial).
#   lasr sweep scenarios/sweep_restraint.yaml -o out/sweep_restraint -j 2
base: multon_cylinder.yaml
grid:
  loading.axial_stress_MPa: [0, 5, 10, 20]
