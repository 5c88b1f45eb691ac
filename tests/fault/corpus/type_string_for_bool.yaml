output:
  plot: "yes"
