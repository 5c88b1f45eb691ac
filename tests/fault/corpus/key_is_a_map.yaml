{specimen: 1}: prism
