specimen: {shape: prism, shape: cylinder}
