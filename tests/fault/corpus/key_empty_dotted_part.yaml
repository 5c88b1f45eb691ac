specimen..shape: prism
