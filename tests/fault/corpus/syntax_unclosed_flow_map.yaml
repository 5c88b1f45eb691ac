specimen: {shape: prism
