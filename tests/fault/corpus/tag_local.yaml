specimen: !shape
  shape: prism
