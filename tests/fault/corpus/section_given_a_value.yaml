specimen: prism
