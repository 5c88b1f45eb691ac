specimen.shape: cylinder
specimen: {shape: prism}
