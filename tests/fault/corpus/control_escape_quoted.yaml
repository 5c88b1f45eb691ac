specimen:
  shape: "pr\e[31mism\nnext"
