specimen: &s
  shape: prism
