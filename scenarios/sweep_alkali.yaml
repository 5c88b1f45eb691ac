# The default coupled free expansion (free_expansion_38C.yaml) at alkali contents from
# 2 to 8 kg/m3 Na2Oeq: the pessimum-free rise of the asymptotic expansion with alkali.
#   lasr sweep scenarios/sweep_alkali.yaml -o out/sweep_alkali -j 2
base: free_expansion_38C.yaml
grid:
  asr.alkali_kg_m3: [2, 3.5, 5, 6.5, 8]
