specimen:
	shape: prism
