specimen.colour: red
