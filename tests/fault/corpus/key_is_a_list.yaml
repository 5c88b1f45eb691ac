[specimen, shape]: prism
