specimen: ]
